// `swarmmap list profiles|worlds|algorithms|experiments`: the names other commands take, one per
// line on stdout, so that they can be found without reading the source. Profiles and worlds are
// the shipped files (profiles/*.yaml, worlds/*.yaml and worlds/*.wbt, found like any data file:
// core/data_path.hpp); algorithms are plan's and scen's --algo; experiments are study thesis's
// --only names.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "planning/planner.hpp"
#include "runner/thesis_study.hpp"

namespace swarmmap::cli {
namespace {

const std::vector<std::string> kWhat = {"profiles", "worlds", "algorithms", "experiments"};

// File stems (or names, with_ext) under the data folder `dir` with one of `exts`, sorted.
std::vector<std::string> files_in(const std::string& dir, const std::vector<std::string>& exts,
                                  bool with_ext) {
  std::vector<std::string> out;
  const auto root = find_data_path(dir);
  if (!root)
    throw Error("list: no " + dir +
                "/ folder found (looked in the current directory, "
                "its parents and beside the executable)");
  for (const auto& e : std::filesystem::directory_iterator(*root)) {
    if (!e.is_regular_file()) continue;
    const auto ext = e.path().extension().string();
    if (std::find(exts.begin(), exts.end(), ext) == exts.end()) continue;
    out.push_back(with_ext ? e.path().filename().string() : e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

int run_list(const std::string& what) {
  std::vector<std::string> names;
  if (what == "profiles") {
    names = files_in("profiles", {".yaml"}, false);
  } else if (what == "worlds") {
    for (const auto& n : files_in("worlds", {".yaml", ".wbt", ".world"}, true))
      names.push_back("worlds/" + n);
  } else if (what == "algorithms") {
    names = planning::algorithm_names();
  } else if (what == "experiments") {
    for (const auto& e : runner::thesis_experiments()) names.push_back(e.scenario);
  } else {
    std::string valid;
    for (const auto& w : kWhat) valid += (valid.empty() ? "" : ", ") + w;
    throw Error(fmt::format("list: unknown list {} (lists: {}){}", quote_text(what), valid,
                            did_you_mean(what, kWhat)));
  }
  for (const auto& n : names) fmt::print("{}\n", n);
  return 0;
}

const CommandRegistration reg{
    {"list", "List the names other commands take: profiles, worlds, algorithms, experiments", 400,
     [](CLI::App& app) -> CommandRunner {
       auto what = std::make_shared<std::string>();
       app.add_option("WHAT", *what, "profiles|worlds|algorithms|experiments")->required();
       return [what] { return run_list(*what); };
     }}};

}  // namespace
}  // namespace swarmmap::cli
