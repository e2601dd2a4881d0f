// `swarmmap scen FILE.map.scen [--algo A] [--json FILE]`: every problem of a Moving AI scenario
// file against its map, scored against the optimal lengths (planning/scenario_run.hpp).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "planner_options.hpp"
#include "planning/scenario_run.hpp"
#include "progress.hpp"
#include "world/movingai_map.hpp"

namespace swarmmap::cli {
namespace {

struct ScenOptions {
  std::string file;
  std::string algo = "astar";
  std::string json;
  std::uint64_t seed = 1;
  int every = 1;
  bool quiet = false;
  planning::ScenarioPlannerParams params;
};

std::string lines_text(const std::vector<int>& lines) {
  std::string t;
  for (int l : lines) t += fmt::format(" {}", l);
  return t;
}

// JSON has no infinity: an infinite max_abs_error (some problem failed) is null.
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

int run_scen(const ScenOptions& o) {
  const auto algorithm = planning::parse_algorithm(o.algo);
  if (!algorithm) throw Error("--algo: " + planning::unknown_algorithm_message(o.algo));
  if (o.every < 1) throw Error("--every: must be >= 1");
  const auto all = world::read_movingai_scen(o.file);
  std::vector<world::MovingAiProblem> problems;
  for (std::size_t i = 0; i < all.size(); i += static_cast<std::size_t>(o.every))
    problems.push_back(all[i]);
  const auto dir = std::filesystem::path(o.file).parent_path();
  // Problems grouped by map, in file order of first appearance.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const world::MovingAiProblem*>> by_map;
  for (const auto& p : problems) {
    if (!by_map.count(p.map)) order.push_back(p.map);
    by_map[p.map].push_back(&p);
  }
  planning::ScenarioSummary total;
  std::vector<double> medians;
  planning::ScenarioPlannerParams params = o.params;
  params.aco.seed = o.seed;
  params.pso.seed = o.seed;
  ProgressBar bar("scen", o.quiet);
  std::size_t done_before = 0;
  for (const auto& name : order) {
    auto path = dir / name;
    if (!std::filesystem::exists(path)) path = dir / std::filesystem::path(name).filename();
    const auto& list = by_map[name];
    if (!std::filesystem::exists(path))
      throw Error(o.file, list.front()->line, "map file '" + name + "' not found beside the .scen");
    const Grid<std::uint8_t> grid = world::read_movingai_grid(path.string());
    std::vector<planning::ScenarioProblem> sp;
    for (const auto* p : list) {
      if (p->map_width != grid.width() || p->map_height != grid.height())
        throw Error(o.file, p->line,
                    fmt::format("map size {}x{} differs from {}'s {}x{}", p->map_width,
                                p->map_height, name, grid.width(), grid.height()));
      sp.push_back({{p->start_x, p->start_y}, {p->goal_x, p->goal_y}, p->optimal_length, p->line});
    }
    const planning::GridMap map(grid, 1.0);
    const auto s = planning::run_scenarios(
        map, sp, *algorithm, o.file, params, [&](std::size_t done, std::size_t) {
          bar.update(double(done_before + done) / double(problems.size()),
                     fmt::format("{}/{} problems", done_before + done, problems.size()));
        });
    done_before += s.problems;
    planning::merge_summary(total, s);
    // One map per file in practice; with several, report the problem-weighted median of medians.
    medians.insert(medians.end(), s.problems, s.median_query_us);
  }
  if (!medians.empty()) {
    std::nth_element(medians.begin(), medians.begin() + medians.size() / 2, medians.end());
    total.median_query_us = medians[medians.size() / 2];
  }
  bar.finish();
  const double rate = total.total_s > 0 ? total.expansions / total.total_s : 0.0;
  const bool any_angle =
      *algorithm == planning::Algorithm::ThetaStar || *algorithm == planning::Algorithm::Pso;
  fmt::print("scen {} algo {}\n", o.file, o.algo);
  fmt::print("problems {}\nmismatches {}\nfailures {}\n", total.problems, total.mismatches,
             total.failures);
  for (const auto& [status, f] : total.failures_by_status)
    fmt::print("failures_{} {} lines{}\n", status, f.count, lines_text(f.lines));
  fmt::print("length_errors {}\n", total.length_errors);
  if (!total.length_error_lines.empty())
    fmt::print("length_error_lines{}\n", lines_text(total.length_error_lines));
  fmt::print("max_abs_error {}\nmax_abs_error_solved {:.6g}\n",
             std::isfinite(total.max_abs_error) ? fmt::format("{:.6g}", total.max_abs_error)
                                                : fmt::format("inf ({} failures)", total.failures),
             total.max_abs_error_solved);
  if (any_angle) fmt::print("shorter_than_optimum_max {:.6g}\n", total.shorter_than_optimum_max);
  const double ratio_mean =
      total.length_over_optimal_count > 0
          ? total.length_over_optimal_sum / double(total.length_over_optimal_count)
          : 0.0;
  fmt::print("length_over_optimal_mean {:.4f}\nlength_over_optimal_max {:.4f}\n", ratio_mean,
             total.length_over_optimal_max);
  fmt::print("median_query_us {:.2f}\ntotal_s {:.4f}\nexpansions {}\nexpansions_per_s {:.4g}\n",
             total.median_query_us, total.total_s, total.expansions, rate);
  if (!total.mismatch_lines.empty())
    fmt::print("mismatch_lines{}\n", lines_text(total.mismatch_lines));
  if (!o.json.empty()) {
    nlohmann::json j;
    j["scen"] = o.file;
    j["algo"] = o.algo;
    j["problems"] = total.problems;
    j["mismatches"] = total.mismatches;
    j["failures"] = total.failures;
    j["failures_by_status"] = nlohmann::json::object();
    for (const auto& [status, f] : total.failures_by_status)
      j["failures_by_status"][status] = {{"count", f.count}, {"lines", f.lines}};
    j["length_errors"] = total.length_errors;
    j["length_error_lines"] = total.length_error_lines;
    j["max_abs_error"] = finite_or_null(total.max_abs_error);
    j["max_abs_error_solved"] = total.max_abs_error_solved;
    if (any_angle) j["shorter_than_optimum_max"] = total.shorter_than_optimum_max;
    j["length_over_optimal_mean"] = ratio_mean;
    j["length_over_optimal_max"] = total.length_over_optimal_max;
    j["median_query_us"] = total.median_query_us;
    j["total_s"] = total.total_s;
    j["expansions"] = total.expansions;
    j["expansions_per_s"] = rate;
    j["mismatch_lines"] = total.mismatch_lines;
    write_file_atomic(o.json, j.dump(2) + "\n");
  }
  return 0;
}

const CommandRegistration reg{
    {"scen", "Run a Moving AI scenario file (.map.scen) and score it against the optimal lengths",
     310, [](CLI::App& app) -> CommandRunner {
       auto o = std::make_shared<ScenOptions>();
       app.add_option("FILE", o->file, "Moving AI .scen file (its map beside it)")->required();
       app.add_option("--algo", o->algo, "dijkstra|astar|jps|thetastar|aco|pso")
           ->capture_default_str();
       app.add_option("--json", o->json, "write the summary as JSON to this file");
       app.add_option("--seed", o->seed, "seed for aco and pso")->capture_default_str();
       app.add_option("--every", o->every, "run only every N-th problem (a sample)")
           ->capture_default_str();
       app.add_flag("--quiet", o->quiet, "no progress bar (drawn only when stderr is a terminal)");
       add_stochastic_planner_options(app, o->params.aco, o->params.pso);
       return [o] { return run_scen(*o); };
     }}};

}  // namespace
}  // namespace swarmmap::cli
