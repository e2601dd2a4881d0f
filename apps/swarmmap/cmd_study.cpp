// `swarmmap study thesis|controllers`: experiment matrices run in parallel with a progress bar,
// written as study.md and study.csv.
#include <fmt/format.h>

#include <memory>

#include "command_registry.hpp"
#include "runner/controller_study.hpp"
#include "runner/thesis_study.hpp"

namespace swarmmap::cli {
namespace {

struct StudyArgs {
  std::string out;
  int jobs = 0;
  bool quiet = false;
  std::string profile = "thesis-webots";
  std::vector<std::string> sets, only;
};

int study_thesis(const StudyArgs& a) {
  runner::StudyOptions opt;
  if (!a.out.empty()) opt.out_dir = a.out;
  opt.jobs = a.jobs;
  opt.overrides = a.sets;
  opt.only = a.only;
  opt.progress = !a.quiet;
  const runner::StudyResult r = runner::run_thesis_study(opt);
  double sim = 0;
  for (const auto& row : r.rows) sim += row.sim_time_s;
  fmt::print("study thesis: {} experiments, {:.0f} simulated minutes in {:.1f} s\n{}\n{}\n",
             r.rows.size(), sim / 60, r.wall_time_s, r.markdown_path, r.csv_path);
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

const CommandRegistration reg{
    {"study", "Run an experiment matrix in parallel (thesis, controllers)", 20,
     [](CLI::App& app) -> CommandRunner {
       app.require_subcommand(1);
       auto args = std::make_shared<StudyArgs>();
       CLI::App* thesis = app.add_subcommand(
           "thesis", "The twelve single-robot experiments of the thesis (chapter 9)");
       thesis->add_option("--out", args->out, "Output directory (default runs/study-thesis)");
       thesis->add_option("--jobs", args->jobs, "Parallel runs (default: the core count)")
           ->check(CLI::Range(1, 256));
       thesis->add_option("--set", args->sets,
                          "Override a key in every scenario: KEY=VALUE (repeatable)");
       thesis->add_option("--only", args->only,
                          "Run only these experiments (names as in study.csv)");
       thesis->add_flag("--quiet", args->quiet, "No progress bar");
       CLI::App* ctl = app.add_subcommand(
           "controllers", "Every controller on the same planned routes of maps 1 and 3");
       ctl->add_option("--out", args->out, "Output directory (default runs/study-controllers)");
       ctl->add_option("--jobs", args->jobs, "Parallel runs (default: the core count)")
           ->check(CLI::Range(1, 256));
       ctl->add_option("--robot", args->profile, "Robot profile (default thesis-webots)");
       ctl->add_flag("--quiet", args->quiet, "No progress bar");
       return [args, thesis, ctl]() -> int {
         if (thesis->parsed()) return study_thesis(*args);
         if (ctl->parsed()) return study_controllers(*args);
         return 2;
       };
     }}};

}  // namespace
}  // namespace swarmmap::cli
