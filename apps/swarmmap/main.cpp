// swarmmap: the command-line interface. Exit status: 0 success, 2 bad input (one line naming
// the file, line and what is wrong), 74 an output that could not be written (one line naming
// the file and the system's reason; core/io_error.hpp), 1 internal failure.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>

#include "command_registry.hpp"
#include "core/error.hpp"
#include "core/io_error.hpp"

namespace swarmmap::cli {
std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace swarmmap::cli

int main(int argc, char** argv) {
  using namespace swarmmap;
  CLI::App app{
      "swarmmap: explore, map, plan and follow with teams of small differential-drive robots"};
  app.set_version_flag("--version", std::string("swarmmap ") + SWARMMAP_VERSION);
  app.require_subcommand(1);

  auto& commands = cli::command_registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  std::map<CLI::App*, cli::CommandRunner> runners;
  try {
    for (auto& c : commands) {
      CLI::App* sub = app.add_subcommand(c.name, c.description);
      runners[sub] = c.setup(*sub);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmmap: internal error while setting up commands: %s\n", e.what());
    return 1;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "swarmmap: error: %s\n", e.what());
    std::fprintf(stderr, "Run 'swarmmap --help' (or 'swarmmap COMMAND --help') for usage.\n");
    return 2;
  }

  try {
    for (auto* sub : app.get_subcommands()) return runners.at(sub)();
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "swarmmap: error: %s\n", e.what());
    return 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "swarmmap: I/O error: %s\n", e.what());
    return kIoErrorExitStatus;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmmap: internal error: %s\n", e.what());
    return 1;
  }
}
