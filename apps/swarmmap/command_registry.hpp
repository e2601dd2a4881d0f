// Subcommands register themselves: each cmd_*.cpp defines a static CommandRegistration, so a new
// command is one new file and main.cpp never changes. A command's setup adds its options to the
// CLI11 subcommand and returns the function that runs it (returning the exit status).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace swarmmap::cli {

using CommandRunner = std::function<int()>;

struct Command {
  std::string name;
  std::string description;
  int order = 100;  ///< position in --help
  std::function<CommandRunner(CLI::App&)> setup;
};

std::vector<Command>& command_registry();

struct CommandRegistration {
  explicit CommandRegistration(Command c) { command_registry().push_back(std::move(c)); }
};

}  // namespace swarmmap::cli
