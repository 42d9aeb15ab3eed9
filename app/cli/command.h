#pragma once
// A vigil-cli subcommand: it declares its options on its CLI11 sub-app, then runs. run()
// returns the exit code; InputError/OutputError escaping it become exit 2 with a one-line
// reason, anything else exit 1 (see main.cpp).

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vigil::cli {

class Command {
 public:
  virtual ~Command() = default;
  virtual const char* name() const = 0;
  virtual const char* description() const = 0;
  virtual void define(CLI::App& app) = 0;
  virtual int run() = 0;
};

// Every registered command, sorted by name (the order `vigil-cli --help` lists them).
std::vector<std::unique_ptr<Command>> allCommands();

// Registers a command at start-up. In a command's .cpp file:
//   static const vigil::cli::CommandRegistration kRegistered(makeMyCommand);
using CommandFactory = std::unique_ptr<Command> (*)();
struct CommandRegistration {
  explicit CommandRegistration(CommandFactory factory);
};

// Prints one JSON object on stdout, followed by a newline.
void printJson(const nlohmann::json& object);

// Milliseconds since `start` (steady clock), for the "ms" fields.
double millisecondsSince(long long startNanoseconds);
long long nowNanoseconds();

}  // namespace vigil::cli
