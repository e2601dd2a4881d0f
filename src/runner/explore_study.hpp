// `swarmmap study explore` (issue 10 section 7): explorers (the thesis's prototype 2, frontier)
// x robot profiles (thesis-webots, pololu-3pi-plus, pololu-3pi-plus-lidar, each with its
// realistic motion model on) x worlds (thesis maps 1-5, Stage's cave.png and simple_rooms.png)
// x seeds, every run mapped on the occupancy grid and scored against the truth. Runs in
// parallel; the outputs (study.md, study.csv, summary.csv, coverage.csv,
// plots/coverage_<world>.png) are the same for any number of jobs. docs/study-explore.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/pose2.hpp"

namespace swarmmap::runner {

/// A world of the study: a swarmmap world file, or a Stage bitmap with its size.
struct ExploreStudyWorld {
  std::string name;  ///< "thesis-map1", "cave", "simple_rooms"
  std::string path;  ///< resolved file
  bool bitmap = false;
  double width_m = 0.0, height_m = 0.0;  ///< bitmaps: the Stage floorplan size
  std::string start_name;                ///< a start of the world ("section1"), or
  std::optional<Pose2> start_pose;       ///< an explicit start (bitmaps)
  std::string source;                    ///< where the size and start come from (study.md)
};

/// The worlds of the study, in order (thesis maps 1-5, then cave and simple_rooms), their files
/// looked up from the data folders; stage_dir "" = ../shared/datasets/stage found the same way.
/// A world whose file is missing is an Error only when it is wanted (`only` empty = all).
/// bitmap_sizes: "NAME=WxH" (m) for a bitmap world, over its stated size (Error when malformed or
/// naming no bitmap world). A bitmap with no size (simple_rooms, unless given) keeps width 0.
std::vector<ExploreStudyWorld> explore_study_worlds(const std::vector<std::string>& only,
                                                    const std::string& stage_dir,
                                                    const std::vector<std::string>& bitmap_sizes);

/// One run of the grid.
struct ExploreStudyCase {
  std::string explorer;  ///< "thesis-p2" or "frontier"
  std::string profile;   ///< "thesis-webots", "pololu-3pi-plus", "pololu-3pi-plus-lidar"
  std::string world;     ///< ExploreStudyWorld::name
  int seed = 1;
  double time_limit_s = 0.0;
};

struct ExploreStudyRun {
  ExploreStudyCase c;
  std::string estimator;               ///< what the robot estimated its pose with (study.md)
  std::optional<double> t50_s, t90_s;  ///< first coverage sample at or above 50 % / 90 %
  double explored_fraction = 0.0;      ///< at the end
  double map_accuracy = 0.0;
  long long false_free_cells = 0;
  long long false_occupied_cells = 0;
  double occupied_precision = 0.0, occupied_recall = 0.0;
  long long collisions = 0;  ///< collision episodes (docs/metrics.md)
  double ate_rmse_m = 0.0;
  double position_error_m_max = 0.0;
  double distance_m = 0.0;
  double sim_time_s = 0.0;  ///< the run ends at the time limit or when exploration ended
  std::string end_reason, end_detail;
  std::vector<std::pair<double, double>> coverage;  ///< (t_s, explored_fraction) samples
  double wall_time_s = 0.0;                         ///< not in study.md/csv (not deterministic)
};

struct ExploreStudyOptions {
  std::string out_dir = "runs/study-explore";
  int jobs = 0;  ///< 0 = the core count
  bool progress = true;
  /// The full grid: every world (Stage's too) and 3 seeds. Off: the default set, thesis maps 1-5
  /// and 1 seed (docs/study-explore.md). `worlds` and `seeds` override either.
  bool full = false;
  int seeds = 0;                                         ///< 0 = 3 with full, else 1 (seeds 1..N)
  std::vector<std::string> worlds, profiles, explorers;  ///< empty = all
  double time_limit_lidar_s = 300.0;      ///< pololu-3pi-plus-lidar (issue 10's lidar target)
  double time_limit_ranging_s = 600.0;    ///< ToF ring and thesis lasers (the ToF target)
  std::vector<std::string> overrides;     ///< --set applied to every run, after the study's own
  bool keep_runs = false;                 ///< write each run's directory under out_dir/runs/
  std::string stage_dir;                  ///< "" = ../shared/datasets/stage from the data folders
  std::vector<std::string> bitmap_sizes;  ///< "simple_rooms=12x9": a Stage bitmap's size (m)
};

struct ExploreStudyResult {
  std::vector<ExploreStudyRun> runs;  ///< in grid order (world, profile, explorer, seed)
  std::vector<ExploreStudyWorld> worlds;
  ExploreStudyOptions options;
  double wall_time_s = 0.0;
  int jobs = 1;
  std::string markdown_path, csv_path, summary_path, coverage_path;
  std::vector<std::string> plot_paths;
};

/// The explorers and profiles of the grid, in order.
const std::vector<std::string>& explore_study_explorers();
const std::vector<std::string>& explore_study_profiles();

/// The cases the options select, in grid order. Error on an unknown name or a bad number.
std::vector<ExploreStudyCase> explore_study_cases(const ExploreStudyOptions& options,
                                                  const std::vector<ExploreStudyWorld>& worlds);

/// Runs the study and writes its files into out_dir (each atomically, study.md last, after
/// every run succeeded). Errors (a missing world, a bad override) stop it before any run.
ExploreStudyResult run_explore_study(const ExploreStudyOptions& options);

std::string explore_study_markdown(const ExploreStudyResult& result);
std::string explore_study_csv(const ExploreStudyResult& result);
std::string explore_study_summary_csv(const ExploreStudyResult& result);
std::string explore_study_coverage_csv(const ExploreStudyResult& result);

}  // namespace swarmmap::runner
