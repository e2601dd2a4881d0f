// `swarmmap run SCENARIO [--out DIR] [--seed N] [--duration S] [--set KEY=VALUE ...]`: runs one
// scenario (docs/scenarios.md) and writes its run directory (src/runner/run.hpp); prints a short
// summary and the directory on stdout.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "command_registry.hpp"
#include "runner/run.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  long long seed = -1;
  double duration_s = -1;
  std::vector<std::string> sets;
  bool quiet = false;
};

int run_command(const RunArgs& a) {
  std::vector<std::string> overrides = a.sets;
  if (a.seed >= 0) overrides.push_back(fmt::format("seed={}", a.seed));
  if (a.duration_s >= 0) overrides.push_back(fmt::format("duration_s={}", a.duration_s));
  const runner::Scenario s = runner::load_scenario(a.scenario, overrides);
  const std::string out = a.out.empty() ? (std::filesystem::path("runs") / s.name).string() : a.out;
  runner::RunOptions opt;
  opt.out_dir = out;
  if (!a.quiet) opt.progress = [](double f) { std::fprintf(stderr, "\r%5.1f %%", 100.0 * f); };
  const runner::RunResult r = runner::run_scenario(s, opt);
  if (!a.quiet) std::fprintf(stderr, "\r100.0 %%\n");
  const auto& m = r.metrics;
  fmt::print("{}: {:.0f} s simulated in {:.2f} s ({:.0f}x real time)\n", s.name, m.sim_time_s,
             m.wall_time_s, m.real_time_factor);
  for (const auto& rb : m.robots) {
    std::vector<std::string> list;
    for (const auto& e : rb.sections_entered) list.push_back(e.section);
    const std::string secs = fmt::format("{}", fmt::join(list, " "));
    fmt::print(
        "  {}: {:.2f} m, {} nodes, {} collisions, sections [{}], thesis error max {:.3f} %, "
        "position error max {:.3f} m, ATE {:.3f} m\n",
        rb.name, rb.distance_m, rb.nodes, rb.collisions, secs, rb.thesis_error_pct_max,
        rb.position_error_m_max, rb.ate_rmse_m);
    if (const auto& nav = rb.navigation) {
      if (nav->goal_reached)
        fmt::print(
            "      goal reached in {:.1f} s: route {:.2f} m, driven {:.2f} m, tracking RMSE "
            "{:.3f} m, {} replans, {} collisions following\n",
            nav->time_to_goal_s.value_or(0.0), nav->route_length_m, nav->driven_length_m,
            nav->tracking_rmse_m, nav->replans, nav->collisions_following);
      else
        fmt::print("      goal NOT reached: {} ({:.2f} m from its centre, {} replans)\n",
                   nav->end_reason, nav->final_goal_distance_m, nav->replans);
    }
  }
  fmt::print("{}\n", out);
  return 0;
}

const CommandRegistration reg{
    {"run", "Run a scenario and write its run directory", 10, [](CLI::App& app) -> CommandRunner {
       auto args = std::make_shared<RunArgs>();
       app.add_option("scenario", args->scenario, "Scenario YAML file")->required();
       app.add_option("--out", args->out, "Run directory (default runs/NAME)");
       app.add_option("--seed", args->seed, "Run seed (overrides the scenario's)")
           ->check(CLI::NonNegativeNumber);
       app.add_option("--duration", args->duration_s, "Simulated duration in s")
           ->check(CLI::NonNegativeNumber);
       app.add_option("--set", args->sets, "Override a scenario key: KEY=VALUE (repeatable)");
       app.add_flag("--quiet", args->quiet, "No progress on stderr");
       return [args] { return run_command(*args); };
     }}};

}  // namespace
}  // namespace swarmmap::cli
