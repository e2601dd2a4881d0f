// swarmmap: the command-line interface. Exit status: 0 success, 2 bad input (one line naming
// the file, line and what is wrong), 74 an output that could not be written (one line naming
// the file and the system's reason; core/io_error.hpp), 1 internal failure. Every message is
// printed as one line with control characters escaped (core/text.hpp), the usage hint on that
// same line.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>

#include "command_registry.hpp"
#include "core/error.hpp"
#include "core/io_error.hpp"
#include "core/text.hpp"

namespace swarmmap::cli {
std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace swarmmap::cli

namespace {

// The names of a command's subcommands, in --help order.
std::vector<std::string> subcommand_names(CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::App* s : app->get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(s->get_name());
  return names;
}

// Walks the command words of argv (before the first option) down the tree of commands: a word
// that names no subcommand of a command that has some is an Error listing them, with "did you
// mean". CLI11 would call it an unexpected argument or say "a subcommand is required" although
// one was given.
void check_command_words(CLI::App& app, int argc, char** argv) {
  CLI::App* at = &app;
  std::string path;  // the command words so far ("study")
  const auto hint = [&] { return fmt::format("(run 'swarmmap{} --help' for usage)", path); };
  for (int i = 1; i <= argc; ++i) {
    const std::vector<std::string> names = subcommand_names(at);
    if (names.empty()) return;
    const std::string list = fmt::format("{}", fmt::join(names, ", "));
    if (i == argc) {
      if (at == &app) return;  // bare `swarmmap`: CLI11's own message and --help
      throw swarmmap::Error(
          fmt::format("{}: a subcommand is required ({}) {}", path.substr(1), list, hint()));
    }
    const std::string word = argv[i];
    if (!word.empty() && word[0] == '-') return;
    CLI::App* next = nullptr;
    for (CLI::App* s : at->get_subcommands([](const CLI::App*) { return true; }))
      if (s->check_name(word)) next = s;
    if (!next)
      throw swarmmap::Error(fmt::format(
          "{}unknown command {} (commands: {}){} {}", path.empty() ? "" : path.substr(1) + ": ",
          swarmmap::quote_text(word), list, swarmmap::did_you_mean(word, names), hint()));
    at = next;
    path += " " + word;
  }
}

// "swarmmap plan" for the deepest command CLI11 had started parsing, for the usage hint.
std::string command_path(CLI::App& app) {
  std::string path = "swarmmap";
  CLI::App* at = &app;
  for (;;) {
    const auto parsed = at->get_subcommands();
    if (parsed.empty()) return path;
    at = parsed.front();
    path += " " + at->get_name();
  }
}

}  // namespace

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
  // One example per command, at the end of its --help.
  const std::map<std::string, std::string> examples = {
      {"run", "swarmmap run scenarios/thesis/p1-laser-s1-5min.yaml --out runs/p1"},
      {"serve", "swarmmap serve runs/p1"},
      {"study", "swarmmap study controllers --robot pololu-3pi-plus"},
      {"probe", "swarmmap probe worlds/thesis-map1.yaml --pose 0.5,0.5,0"},
      {"world", "swarmmap world worlds/thesis-map1.yaml --png map1.png"},
      {"plan", "swarmmap plan worlds/thesis-map1.yaml --from 0.5,0.5 --to 3,3 --json p.json"},
      {"scen", "swarmmap scen ../shared/datasets/movingai/arena.map.scen --algo jps"},
      {"version", "swarmmap version"},
      {"list", "swarmmap list profiles"},
  };
  std::map<CLI::App*, cli::CommandRunner> runners;
  try {
    for (auto& c : commands) {
      CLI::App* sub = app.add_subcommand(c.name, c.description);
      runners[sub] = c.setup(*sub);
      // A command that wrote its own example (replay) keeps it.
      if (auto e = examples.find(c.name); e != examples.end() && sub->get_footer().empty())
        sub->footer("\nExample:\n  " + e->second);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmmap: internal error while setting up commands: %s\n", e.what());
    return 1;
  }

  try {
    check_command_words(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "swarmmap: error: %s (run '%s --help' for usage)\n",
                 one_line(e.what()).c_str(), command_path(app).c_str());
    return 2;
  } catch (const Error& e) {  // from check_command_words, its hint included
    std::fprintf(stderr, "swarmmap: error: %s\n", one_line(e.what()).c_str());
    return 2;
  }

  try {
    for (auto* sub : app.get_subcommands()) return runners.at(sub)();
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "swarmmap: error: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "swarmmap: I/O error: %s\n", e.what());
    return kIoErrorExitStatus;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmmap: internal error: %s\n", one_line(e.what()).c_str());
    return 1;
  }
}
