#include "command.h"

#include <algorithm>
#include <chrono>
#include <iostream>

namespace vigil::cli {

namespace {
std::vector<CommandFactory>& registry() {
  static std::vector<CommandFactory> factories;
  return factories;
}
}  // namespace

CommandRegistration::CommandRegistration(CommandFactory factory) {
  registry().push_back(factory);
}

std::vector<std::unique_ptr<Command>> allCommands() {
  std::vector<std::unique_ptr<Command>> commands;
  for (CommandFactory make : registry()) commands.push_back(make());
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return std::string(a->name()) < b->name(); });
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
