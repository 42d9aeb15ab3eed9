#include "command.h"

#include <chrono>
#include <iostream>

namespace vigil::cli {

std::unique_ptr<Command> makeRenderCommand();

std::vector<std::unique_ptr<Command>> allCommands() {
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(makeRenderCommand());
  return commands;
}

void printJson(const nlohmann::json& object) { std::cout << object.dump() << std::endl; }

long long nowNanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double millisecondsSince(long long startNanoseconds) {
  return (nowNanoseconds() - startNanoseconds) / 1e6;
}

}  // namespace vigil::cli
