// vigil-cli: the engine's headless face. A table of subcommands (command.cpp); each parses
// its options, calls the engine and prints JSON. Exit codes: 0 success, 2 bad input (one
// line on stderr), 1 internal error.

#include <opencv2/core/utility.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <iostream>

#include "command.h"
#include "vigil/core/error.h"
#include "vigil/core/progress.h"
#include "vigil/core/version.h"

namespace {

int badInput(const std::string& message) {
  std::string line = message;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  while (!line.empty() && line.back() == ' ') line.pop_back();
  std::cerr << "vigil-cli: " << line << std::endl;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(cv::getNumberOfCPUs());
  // OpenCV's own warnings (backends probing a camera) would break the one-line error rule;
  // every failure that matters reaches the user through our own message.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  CLI::App app{"Vigil headless commands: render, and the engine's analyses.\n"
               "Each command prints one JSON object with --json; exit 0 ok, 2 bad input, "
               "1 internal error.",
               "vigil-cli"};
  app.set_version_flag("--version", std::string("vigil-cli ") + vigil::versionString());
  app.require_subcommand(1);
  app.failure_message(CLI::FailureMessage::simple);

  auto commands = vigil::cli::allCommands();
  std::vector<CLI::App*> subs;
  for (auto& command : commands) {
    CLI::App* sub = app.add_subcommand(command->name(), command->description());
    command->define(*sub);
    subs.push_back(sub);
  }

  // An unknown command is bad input even with --help after it (which CLI11 would answer).
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const auto& command : commands) known = known || argv[1] == std::string(command->name());
    if (!known) return badInput(std::string("unknown command \"") + argv[1] + "\" (see --help)");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return badInput(e.what());
  }

  for (size_t i = 0; i < commands.size(); ++i) {
    if (!subs[i]->parsed()) continue;
    try {
      return commands[i]->run();
    } catch (const vigil::InputError& e) {
      return badInput(e.what());
    } catch (const vigil::OutputError& e) {
      return badInput(e.what());
    } catch (const vigil::Cancelled& e) {
      std::cerr << "vigil-cli: " << e.what() << std::endl;
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "vigil-cli: internal error: " << e.what() << std::endl;
      return 1;
    }
  }
  return badInput("no command given (see --help)");
}
