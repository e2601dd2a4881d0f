// `swarmmap study thesis|controllers|explore|slam|team`: experiment matrices run in parallel with a
// progress bar, written as study.md and study.csv.
#include <fmt/format.h>

#include <memory>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "runner/controller_study.hpp"
#include "runner/estimator_study.hpp"
#include "runner/explore_study.hpp"
#include "runner/team_study.hpp"
#include "runner/thesis_study.hpp"

namespace swarmmap::cli {
namespace {

struct StudyArgs {
  std::string out;
  int jobs = 0;
  int starts = 24;
  bool quiet = false;
  bool viewer = false;
  std::string profile = "thesis-webots";
  std::vector<std::string> sets, only, readings;
};

int study_thesis(const StudyArgs& a) {
  runner::StudyOptions opt;
  if (!a.out.empty()) opt.out_dir = a.out;
  opt.jobs = a.jobs;
  opt.overrides = a.sets;
  opt.only = a.only;
  opt.readings = a.readings;
  opt.starts = a.starts;
  opt.progress = !a.quiet;
  opt.viewer = a.viewer;
  const runner::StudyResult r = runner::run_thesis_study(opt);
  double sim = 0;
  std::size_t runs = r.rows.size();
  for (const auto& row : r.rows) sim += row.sim_time_s;
  for (const auto& d : r.distributions)
    for (const auto& run : d.runs) {
      sim += run.sim_time_s;
      ++runs;
    }
  fmt::print("study thesis: {} runs, {:.0f} simulated minutes in {:.1f} s\n{}\n{}\n{}", runs,
             sim / 60, r.wall_time_s, r.markdown_path, r.csv_path,
             r.starts_csv_path.empty() ? "" : r.starts_csv_path + "\n");
  return 0;
}

int study_controllers(const StudyArgs& a) {
  runner::ControllerStudyOptions opt;
  if (!a.out.empty()) opt.out_dir = a.out;
  opt.jobs = a.jobs;
  opt.progress = !a.quiet;
  opt.profile = a.profile;
  const auto r = runner::run_controller_study(opt);
  fmt::print("study controllers: {} trials in {:.1f} s\n{}\n{}\n", r.trials.size(), r.wall_time_s,
             r.markdown_path, r.csv_path);
  return 0;
}

// The summary line of a study whose runs have sim_time_s, and its two files.
template <class Result>
int print_study(const char* name, const Result& r) {
  double sim = 0;
  for (const auto& run : r.runs) sim += run.sim_time_s;
  fmt::print("study {}: {} runs, {:.0f} simulated minutes in {:.1f} s with {} jobs\n{}\n{}\n", name,
             r.runs.size(), sim / 60, r.wall_time_s, r.jobs, r.markdown_path, r.csv_path);
  return 0;
}

int study_explore(const runner::ExploreStudyOptions& o) {
  return print_study("explore", runner::run_explore_study(o));
}

int study_slam(const runner::EstimatorStudyOptions& o) {
  const runner::EstimatorStudyResult r = runner::run_estimator_study(o);
  double sim = 0;
  int ran = 0;
  for (const auto& run : r.runs) {
    sim += run.sim_time_s;
    ran += run.ran;
  }
  fmt::print(
      "study slam: {} runs ({} not run), {:.0f} simulated minutes in {:.1f} s with {} "
      "jobs\n{}\n{}\n",
      ran, r.runs.size() - ran, sim / 60, r.wall_time_s, r.jobs, r.markdown_path, r.csv_path);
  return 0;
}

int study_team(const runner::TeamStudyOptions& o) {
  return print_study("team", runner::run_team_study(o));
}

// `study team`'s options (docs/study-team.md).
CLI::App* add_study_team(CLI::App& app, runner::TeamStudyOptions& o) {
  CLI::App* s = app.add_subcommand(
      "team",
      "DSCT teams of N robots exploring together (merged-map T50/T90, overlap, bytes, accuracy, "
      "collisions), lossless and with the master killed, 30 % loss or a robot dead");
  s->add_option("--out", o.out_dir, "output directory (default runs/study-team)");
  s->add_option("--jobs", o.jobs, "parallel runs (default: the core count)")
      ->check(integer_in(1, 256));
  s->add_flag("--full", o.full,
              "the whole grid: thesis-map1, thesis-map3, cave; N = 1, 2, 3, 5, 8; 3 seeds; "
              "failures at N = 3 and 5 (default: thesis-map1, N = 1, 3, 5, 1 seed, failures at "
              "N = 3)");
  s->add_option("--seeds", o.seeds, "seeds 1..N (default 1, or 3 with --full)")
      ->check(integer_in(1, 1000));
  s->add_option("--worlds", o.worlds, "only these worlds: thesis-map1, thesis-map3, cave")
      ->delimiter(',');
  s->add_option("--robots", o.robots, "team sizes (default 1,3,5; --full 1,2,3,5,8)")
      ->delimiter(',')
      ->check(integer_in(1, 64));
  s->add_option("--failure-robots", o.failure_robots,
                "team sizes that get the failure variants (default 3; --full 3,5)")
      ->delimiter(',')
      ->check(integer_in(2, 64));
  s->add_option("--variants", o.variants,
                "only these variants: lossless, master_killed, loss30, robot_dead")
      ->delimiter(',');
  s->add_option("--time-limit", o.time_limit_s,
                "simulated seconds of exploring per run (default: thesis maps 420, cave 900)")
      ->check(number_in(1e-3, 1e6));
  s->add_option("--fail-at", o.fail_at_s,
                "when the master is killed or the robot dies (s; default: thesis maps 25, cave "
                "120)")
      ->check(number_in(1e-3, 1e6));
  s->add_option("--stage-dir", o.stage_dir,
                "folder of cave.png (default ../shared/datasets/stage)");
  s->add_option("--set", o.overrides,
                "override a key in every run's scenario: KEY=VALUE (repeatable)");
  s->add_flag("--keep-runs", o.keep_runs,
              "write every run's directory (metrics, plots, report) under OUT/runs/");
  return s;
}

// `study slam`'s options (its own function: the explore subcommand's are long enough).
CLI::App* add_study_slam(CLI::App& app, runner::EstimatorStudyOptions& o) {
  CLI::App* s = app.add_subcommand(
      "slam",
      "The pose estimators side by side (odometry, EKF, EKF + scan-to-map, every other "
      "registered kind) x profiles x seeds on frontier exploration, scored on ATE, RPE and the "
      "map");
  s->add_option("--out", o.out_dir, "output directory (default runs/study-slam)");
  s->add_option("--jobs", o.jobs, "parallel runs (default: the core count)")
      ->check(integer_in(1, 256));
  s->add_option("--seeds", o.seeds, "seeds 1..N (default 1)")->check(integer_in(1, 1000));
  s->add_option("--estimators", o.estimators,
                "only these estimators: odometry, ekf, ekf+scan_to_map, or a registered kind")
      ->delimiter(',');
  s->add_option("--profiles", o.profiles,
                "only these profiles: pololu-3pi-plus, pololu-3pi-plus-lidar")
      ->delimiter(',');
  s->add_option("--worlds", o.worlds, "worlds: thesis-map1..thesis-map5 (default thesis-map1)")
      ->delimiter(',');
  s->add_option("--time-limit", o.time_limit_s, "simulated seconds of exploring (default 600)")
      ->check(number_in(1e-3, 1e6));
  s->add_option("--set", o.overrides,
                "override a key in every run's scenario: KEY=VALUE (repeatable)");
  return s;
}

const CommandRegistration reg{
    {"study", "Run an experiment matrix in parallel (thesis, controllers, explore, slam, team)", 20,
     [](CLI::App& app) -> CommandRunner {
       app.require_subcommand(1);
       auto args = std::make_shared<StudyArgs>();
       CLI::App* thesis = app.add_subcommand(
           "thesis", "The twelve single-robot experiments of the thesis (chapter 9)");
       thesis->add_option("--out", args->out, "output directory (default runs/study-thesis)");
       thesis->add_option("--jobs", args->jobs, "parallel runs (default: the core count)")
           ->check(integer_in(1, 256));
       thesis->add_option("--set", args->sets,
                          "override a key in every scenario: KEY=VALUE (repeatable)");
       thesis->add_option("--only", args->only,
                          "run only these experiments (names as in study.csv; ROW--starts for "
                          "a section-6 row over sampled starts, starts for all six)");
       thesis
           ->add_option("--starts", args->starts,
                        "starts sampled per ROW--starts distribution (default 24)")
           ->check(integer_in(1, 10000));
       thesis->add_option("--readings", args->readings,
                          "run only these named readings beside the literal one (e.g. friction)");
       thesis->add_flag("--viewer", args->viewer,
                        "also write each run's viewer.jsonl (for swarmmap serve; off by default)");
       thesis->add_flag("--quiet", args->quiet, "no progress bar");
       CLI::App* ctl = app.add_subcommand(
           "controllers", "Every controller on the same planned routes of maps 1 and 3");
       ctl->add_option("--out", args->out, "output directory (default runs/study-controllers)");
       ctl->add_option("--jobs", args->jobs, "parallel runs (default: the core count)")
           ->check(integer_in(1, 256));
       ctl->add_option("--robot", args->profile, "robot profile (default thesis-webots)");
       ctl->add_flag("--quiet", args->quiet, "no progress bar");
       auto ex = std::make_shared<runner::ExploreStudyOptions>();
       CLI::App* exp = app.add_subcommand(
           "explore",
           "Thesis explorer against frontier exploration: explorers x profiles x worlds x seeds, "
           "mapped on occupancy grids and scored against the truth");
       exp->add_option("--out", ex->out_dir, "output directory (default runs/study-explore)");
       exp->add_option("--jobs", ex->jobs, "parallel runs (default: the core count)")
           ->check(integer_in(1, 256));
       exp->add_flag("--full", ex->full,
                     "the full grid: every world (Stage's too) and 3 seeds (default: thesis maps "
                     "1-5, 1 seed)");
       exp->add_option("--seeds", ex->seeds, "seeds 1..N (default 1, or 3 with --full)")
           ->check(integer_in(1, 1000));
       exp->add_option("--worlds", ex->worlds,
                       "only these worlds: thesis-map1..thesis-map5, cave, simple_rooms")
           ->delimiter(',');
       exp->add_option("--profiles", ex->profiles,
                       "only these profiles: thesis-webots, pololu-3pi-plus, pololu-3pi-plus-lidar")
           ->delimiter(',');
       exp->add_option("--explorers", ex->explorers, "only these explorers: thesis-p2, frontier")
           ->delimiter(',');
       exp->add_option("--time-limit-lidar", ex->time_limit_lidar_s,
                       "simulated seconds per lidar run (default 300)")
           ->check(number_in(1e-3, 1e6));
       exp->add_option("--time-limit-ranging", ex->time_limit_ranging_s,
                       "simulated seconds per ToF-ring or thesis-laser run (default 600)")
           ->check(number_in(1e-3, 1e6));
       exp->add_option("--bitmap-size", ex->bitmap_sizes,
                       "A Stage bitmap's size, NAME=WxH in m (simple_rooms has none stated; "
                       "repeatable)");
       exp->add_option(
           "--stage-dir", ex->stage_dir,
           "folder of cave.png and simple_rooms.png (default ../shared/datasets/stage)");
       exp->add_option("--set", ex->overrides,
                       "override a key in every run's scenario: KEY=VALUE (repeatable)");
       exp->add_flag("--keep-runs", ex->keep_runs,
                     "write every run's directory (metrics, plots, report) under OUT/runs/");
       exp->add_flag("--quiet", args->quiet, "no progress bar");
       auto sl = std::make_shared<runner::EstimatorStudyOptions>();
       CLI::App* slam = add_study_slam(app, *sl);
       slam->add_flag("--quiet", args->quiet, "no progress bar");
       auto tm = std::make_shared<runner::TeamStudyOptions>();
       CLI::App* team = add_study_team(app, *tm);
       team->add_flag("--quiet", args->quiet, "no progress bar");
       return [args, thesis, ctl, exp, ex, slam, sl, team, tm]() -> int {
         if (thesis->parsed()) return study_thesis(*args);
         if (ctl->parsed()) return study_controllers(*args);
         if (exp->parsed()) {
           ex->progress = !args->quiet;
           return study_explore(*ex);
         }
         if (slam->parsed()) {
           sl->progress = !args->quiet;
           return study_slam(*sl);
         }
         if (team->parsed()) {
           tm->progress = !args->quiet;
           return study_team(*tm);
         }
         return 2;
       };
     }}};

}  // namespace
}  // namespace swarmmap::cli
