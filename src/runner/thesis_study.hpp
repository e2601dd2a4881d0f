// `swarmmap study thesis`: the twelve single-robot experiments of the thesis's chapter 9 (the
// results table of FACTS.md section 5), run in parallel, each row's figures beside the
// thesis's, and a generated summary of where they agree and where they differ.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "eval/run_metrics.hpp"
#include "runner/thesis_study_starts.hpp"

namespace swarmmap::runner {

/// One row of the thesis's results table.
struct ThesisExperiment {
  std::string scenario;  ///< file stem under scenarios/thesis/
  int prototype = 2;
  std::string sensor;     ///< "laser" or "sonar"
  int start_section = 1;  ///< 1 or 6
  int minutes = 60;
  int thesis_sections = 0;            ///< sections entered
  std::string thesis_sections_text;   ///< as the thesis states them
  double thesis_error_bound_pct = 0;  ///< the bound of the max accumulated error
  bool thesis_error_above = false;    ///< true: "> bound" (collisions); false: "< bound"
  bool thesis_collisions = false;     ///< collisions the thesis reports (seen in Webots)
  std::string thesis_note;
  std::vector<std::string> thesis_section_set;  ///< the sections the thesis names, in its order
  std::string seed_lines;  ///< where in the seed text the figures are ("l.955")
};

/// A reading of the text other than the literal one, as --set overrides of a row's scenario.
struct ThesisVariant {
  std::string name;     ///< "literal" for the scenario as it is
  std::string meaning;  ///< one line for study.md
  std::vector<std::string> overrides;
};

/// The readings run for a row: "literal" first, then the named alternatives that apply to it
/// (prototype 1: ring-60, dead-end-70cm, mixed-30; sonar rows: hcsr04; every row: 32ms).
std::vector<ThesisVariant> thesis_variants(const ThesisExperiment& e);

/// The table of FACTS.md section 5, in its order.
const std::vector<ThesisExperiment>& thesis_experiments();

struct StudyRow {
  ThesisExperiment experiment;
  std::string variant = "literal";  ///< a name of thesis_variants()
  eval::RobotMetrics ours;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  std::string run_dir;
};

struct StudyOptions {
  std::string out_dir = "runs/study-thesis";
  int jobs = 0;                        ///< 0 = the core count
  std::vector<std::string> overrides;  ///< --set applied to every scenario (e.g. seed=3)
  bool progress = true;
  /// Only these experiments (scenario stems), distributions over starts ("<row>--starts" for a
  /// section-6 row, "starts" for all six); empty = all twelve rows, no distribution.
  std::vector<std::string> only;
  /// Starts sampled per distribution (sample_starts(), seed starts_seed).
  int starts = 24;
  std::uint64_t starts_seed = 1;
  /// Run the named alternatives of every row beside the literal reading.
  bool variants = true;
  /// Only these named alternatives beside the literal reading (empty = all of them).
  std::vector<std::string> readings;
  /// Write each run's viewer.jsonl (for `swarmmap serve`); off by default: a study's results
  /// do not need it and it was half of the default set's output bytes (docs/study-thesis.md).
  bool viewer = false;
};

/// A section-6 row run from every start of a sample of section6_start_box(), literal reading,
/// metrics only (no run directory).
struct StartDistribution {
  ThesisExperiment experiment;
  StartBox box;
  std::uint64_t seed = 1;
  std::vector<StartRun> runs;  ///< in sample order
};

/// The distributions that exist: "<row>--starts" for every row starting in section 6.
std::vector<std::string> thesis_distribution_names();

struct StudyResult {
  std::vector<StudyRow> rows;
  std::vector<StartDistribution> distributions;
  double wall_time_s = 0.0;
  std::string markdown_path, csv_path;
  std::string starts_csv_path;  ///< starts.csv, when a distribution ran
};

/// Runs the study and writes study.md and study.csv into out_dir (each row's run directory under
/// out_dir/<scenario>/; the distributions' runs write none, starts.csv lists them). Errors (a
/// scenario missing or broken) are swarmmap::Error.
StudyResult run_thesis_study(const StudyOptions& options);

/// The summary paragraph, generated from the rows (laser vs sonar, collisions, differences).
std::string thesis_study_summary(const std::vector<StudyRow>& rows);
/// Same conclusion as the thesis: the same set of sections entered and collisions seen or not
/// (the thesis reports collisions it saw); "" when so, else what differs.
std::string thesis_difference(const ThesisExperiment& e, const eval::RobotMetrics& ours);
std::string thesis_study_markdown(const StudyResult& result);
std::string thesis_study_csv(const StudyResult& result);
/// One line per start run: distribution, sample, start pose, sections, contacts, error, match.
std::string thesis_starts_csv(const StudyResult& result);
/// The study.md section of the distributions (empty when none ran).
std::string thesis_starts_markdown(const StudyResult& result);

}  // namespace swarmmap::runner
