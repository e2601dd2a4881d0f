#include "runner/explore_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <tuple>

#include "core/angle.hpp"
#include "core/atomic_file.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "eval/parallel_jobs.hpp"
#include "report/coverage_plot.hpp"
#include "runner/run.hpp"
#include "runner/scenario.hpp"
#include "runner/study_stats.hpp"
#include "world/load_world.hpp"

namespace swarmmap::runner {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const char* kLidarProfile = "pololu-3pi-plus-lidar";

std::string find_or_throw(const std::string& relative, const std::string& what) {
  const auto p = find_data_path(relative);
  if (!p)
    throw Error(fmt::format(
        "study explore: {} ({}) not found in the current directory, beside the executable or in "
        "their parents",
        what, relative));
  return fs::absolute(*p).lexically_normal().string();
}

bool wanted(const std::vector<std::string>& only, const std::string& name) {
  return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
}

// The scenario a case starts from: the frontier explorer on the 3pi+ profiles uses the frontier
// scenarios as they ship (so the study measures the explorer's shipped settings), the others the
// study's own files in scenarios/study-explore/.
std::string template_of(const ExploreStudyCase& c) {
  if (c.explorer == "thesis-p2") return "scenarios/study-explore/thesis-p2.yaml";
  if (c.profile == "thesis-webots") return "scenarios/study-explore/frontier-thesis-webots.yaml";
  if (c.profile == kLidarProfile) return "scenarios/explore-frontier-lidar-map1.yaml";
  return "scenarios/explore-frontier-tof-map1.yaml";
}

std::string fmt_pose(const Pose2& p) {
  return fmt::format("[{}, {}, {}]", p.x(), p.y(), p.yaw);
}

// The study's own settings of a case, applied before the user's --set.
std::vector<std::string> case_overrides(const ExploreStudyCase& c, const ExploreStudyWorld& w,
                                        bool keep_runs) {
  std::vector<std::string> o;
  o.push_back("world=" + w.path);
  if (w.bitmap)
    o.push_back(
        fmt::format("world_bitmap={{size_m: [{}, {}], boundary: true}}", w.width_m, w.height_m));
  o.push_back("robots.0.profile=" + c.profile);
  o.push_back("robots.0.start=" + (w.start_pose ? fmt_pose(*w.start_pose) : w.start_name));
  o.push_back("robots.0.motion_model.enabled=true");
  o.push_back(fmt::format("seed={}", c.seed));
  // The run lasts a second past the explore phase, so that the phase's own end (its explorer's
  // reason, or time_up when its time runs out) is what ends the run (stop_when_done).
  o.push_back(fmt::format("duration_s={}", c.time_limit_s + 1.0));
  o.push_back(
      fmt::format("behaviour.mission=[{{phase: explore, duration_s: {}}}]", c.time_limit_s));
  // The EKF: odometry with the gyro where the profile has one, and the compass.
  o.push_back("behaviour.estimation={kind: ekf}");
  o.push_back("behaviour.mapping.kind=occupancy_grid");
  if (!keep_runs)
    o.push_back(
        "outputs={workspace: false, maps: false, node_series: false, plots: false, report: "
        "false}");
  return o;
}

std::string estimator_text(const Scenario& s) {
  const RobotDescription& d = s.robots.front().loaded.description;
  std::string what = "odometry";
  if (d.gyro.present) what += " + gyro";
  if (d.compass.present) what += " + compass";
  return s.behaviour.estimation.kind == "ekf" ? "EKF (" + what + ")" : s.behaviour.estimation.kind;
}

std::string case_label(const ExploreStudyCase& c) {
  return fmt::format("{}_{}_{}_s{}", c.world, c.profile, c.explorer, c.seed);
}

// Relative cost of a run (for the order runs start in: longest first, so the cores finish
// together; the outputs do not depend on it).
double case_cost(const ExploreStudyCase& c, const ExploreStudyWorld& w) {
  const double area = w.bitmap ? w.width_m * w.height_m / 25.0 : 1.0;
  const double steps = c.profile == "thesis-webots" ? 3.3 : 1.0;  // 3 ms against 10 ms steps
  const double lidar = c.profile == kLidarProfile ? 4.0 : 1.0;
  return c.time_limit_s * (steps + lidar) * (c.explorer == "frontier" ? std::sqrt(area) : 1.0);
}

std::string opt_s(const std::optional<double>& t) {
  return t ? fmt::format("{:.1f}", *t) : std::string();
}
std::string time_text(double t) {
  return std::isfinite(t) ? fmt::format("{:.0f}", t) : std::string("not reached");
}

struct Group {
  std::string explorer, profile, world;
  std::vector<const ExploreStudyRun*> runs;
  double t50 = kInf, t90 = kInf, explored = 0, accuracy = 0, false_free = 0, collisions = 0,
         ate = 0, limit = 0;
  int reached90 = 0;
  std::string ends;  ///< "explored 2, time_up 1"
};

std::vector<Group> groups_of(const ExploreStudyResult& r) {
  std::vector<Group> out = groups_in_order<Group>(
      r.runs,
      [](const ExploreStudyRun& x) { return std::tuple(x.c.explorer, x.c.profile, x.c.world); },
      [](Group& g, const ExploreStudyRun& x) {
        g.explorer = x.c.explorer;
        g.profile = x.c.profile;
        g.world = x.c.world;
      });
  for (Group& g : out) {
    std::vector<double> t50, t90, ex, acc, ff, col, ate;
    std::map<std::string, int> ends;
    for (const ExploreStudyRun* run : g.runs) {
      t50.push_back(run->t50_s.value_or(kInf));
      t90.push_back(run->t90_s.value_or(kInf));
      g.reached90 += run->t90_s.has_value();
      ex.push_back(run->explored_fraction);
      acc.push_back(run->map_accuracy);
      ff.push_back(static_cast<double>(run->false_free_cells));
      col.push_back(static_cast<double>(run->collisions));
      ate.push_back(run->ate_rmse_m);
      ++ends[run->end_reason];
      g.limit = run->c.time_limit_s;
    }
    g.t50 = censored_median(t50);
    g.t90 = censored_median(t90);
    g.explored = censored_median(ex);
    g.accuracy = censored_median(acc);
    g.false_free = censored_median(ff);
    g.collisions = censored_median(col);
    g.ate = censored_median(ate);
    for (const auto& [k, n] : ends)
      g.ends += (g.ends.empty() ? "" : ", ") + fmt::format("{} {}", k, n);
  }
  return out;
}

const Group* find_group(const std::vector<Group>& gs, const std::string& explorer,
                        const std::string& profile, const std::string& world) {
  for (const Group& g : gs)
    if (g.explorer == explorer && g.profile == profile && g.world == world) return &g;
  return nullptr;
}

// Frontier's speed-up to 90 % against the thesis explorer's, for one world and profile.
struct Ratio {
  std::string text;  ///< "3.4", "> 3.8" (thesis never reached 90 %: a lower bound), "-"
  bool met = false;  ///< frontier at least 2x faster (also when only a lower bound shows it)
  /// Only a lower bound below 2: the thesis explorer did not reach 90 % within its limit, so
  /// the ratio may still be 2 or more; neither met nor shown to be missed.
  bool unknown = false;
  bool known = false;
  std::string verdict() const { return met ? "met" : unknown ? "not shown" : "not met"; }
};

Ratio ratio_of(const Group* thesis, const Group* frontier) {
  Ratio r;
  if (!thesis || !frontier) return r;
  if (!std::isfinite(frontier->t90)) {
    r.text = "frontier did not reach 90 %";
    r.known = true;
    return r;
  }
  r.known = true;
  if (std::isfinite(thesis->t90)) {
    const double q = thesis->t90 / frontier->t90;
    r.text = fmt::format("{:.2f}", q);
    r.met = q >= 2.0;
  } else {
    // The thesis explorer's median run did not reach 90 % within its limit: it would need more.
    const double q = thesis->limit / frontier->t90;
    r.text = fmt::format("> {:.2f}", q);
    r.met = q >= 2.0;
    r.unknown = !r.met;
  }
  return r;
}

// A legend entry short enough for the plot's legend column: "frontier 3pi+ lidar".
std::string curve_name(const std::string& explorer, const std::string& profile) {
  const char* e = explorer == "thesis-p2" ? "thesis" : "frontier";
  const char* p = profile == "thesis-webots" ? "webots"
                  : profile == kLidarProfile ? "3pi+ lidar"
                                             : "3pi+";
  return fmt::format("{} {}", e, p);
}

std::string plot_name(const std::string& world) {
  return "plots/coverage_" + world + ".png";
}

}  // namespace

const std::vector<std::string>& explore_study_explorers() {
  static const std::vector<std::string> v{"thesis-p2", "frontier"};
  return v;
}

const std::vector<std::string>& explore_study_profiles() {
  static const std::vector<std::string> v{"thesis-webots", "pololu-3pi-plus", kLidarProfile};
  return v;
}

std::vector<ExploreStudyWorld> explore_study_worlds(const std::vector<std::string>& only,
                                                    const std::string& stage_dir,
                                                    const std::vector<std::string>& bitmap_sizes) {
  std::vector<ExploreStudyWorld> all;
  for (int m = 1; m <= 5; ++m) {
    ExploreStudyWorld w;
    w.name = fmt::format("thesis-map{}", m);
    w.start_name = "section1";
    w.source = fmt::format("worlds/{}.yaml, start section1", w.name);
    all.push_back(w);
  }
  // Stage's cave at the size the dataset README states (16 m x 16 m; Stage's simple.world has
  // `size [16 16]` too); the start is the first robot of Stage's worlds/simple.world. The picture
  // has no dark border, so, as Stage's floorplan `boundary 1` does, a wall closes it.
  ExploreStudyWorld cave;
  cave.name = "cave";
  cave.bitmap = true;
  cave.width_m = 16.0;
  cave.height_m = 16.0;
  cave.start_pose = Pose2(-6.675, -5.85, deg2rad(45.0));
  cave.source =
      "../shared/datasets/stage/cave.png, 16 m x 16 m (../shared/datasets/README.md), closed by "
      "a boundary wall; start (-6.675, -5.85, 45 deg), robot1 of Stage's worlds/simple.world";
  all.push_back(cave);
  // simple_rooms.png: the dataset README states no size, so none is assumed here; the study
  // needs it given (--bitmap-size simple_rooms=WxH). Its start: the corridor at (-2, 0).
  ExploreStudyWorld rooms;
  rooms.name = "simple_rooms";
  rooms.bitmap = true;
  rooms.start_pose = Pose2(-2.0, 0.0, 0.0);
  rooms.source =
      "../shared/datasets/stage/simple_rooms.png: ../shared/datasets/README.md states no size; "
      "a Stage world that loads it says `size [12.000 9.000 0.800]` (400 x 300 pixels at 33.33 "
      "pixels per metre) and puts its robot at [-2 0 0 0]: give --bitmap-size simple_rooms=12x9";
  all.push_back(rooms);

  for (const std::string& b : bitmap_sizes) {
    const auto eq = b.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error(fmt::format("study explore: --bitmap-size '{}': expected NAME=WxH", b));
    const std::string name = b.substr(0, eq);
    auto it = std::find_if(all.begin(), all.end(),
                           [&](const auto& w) { return w.bitmap && w.name == name; });
    if (it == all.end())
      throw Error(fmt::format(
          "study explore: --bitmap-size '{}': no bitmap world named '{}' (cave, simple_rooms)", b,
          name));
    try {
      world::parse_size(b.substr(eq + 1), it->width_m, it->height_m);
    } catch (const Error& e) {
      throw Error(fmt::format("study explore: --bitmap-size '{}': {}", b, e.message()));
    }
    it->source = fmt::format("../shared/datasets/stage/{}.png, {:g} m x {:g} m (--bitmap-size)",
                             it->name, it->width_m, it->height_m) +
                 (it->name == "cave" ? ", closed by a boundary wall" : "") +
                 fmt::format("; start ({:g}, {:g}, {:g} deg)", it->start_pose->x(),
                             it->start_pose->y(), rad2deg(it->start_pose->yaw));
  }
  std::vector<std::string> world_names;
  for (const auto& w : all) world_names.push_back(w.name);
  for (const auto& o : only)
    if (std::none_of(all.begin(), all.end(), [&](const auto& w) { return w.name == o; }))
      throw Error(
          fmt::format("study explore: no world named {} (worlds: thesis-map1 .. "
                      "thesis-map5, cave, simple_rooms){}",
                      quote_text(o), did_you_mean(o, world_names)));
  std::vector<ExploreStudyWorld> out;
  for (ExploreStudyWorld w : all) {
    if (!wanted(only, w.name)) continue;
    if (w.bitmap) {
      const std::string file = w.name + ".png";
      if (stage_dir.empty()) {
        w.path = find_or_throw("../shared/datasets/stage/" + file, "the Stage bitmap " + file);
      } else {
        w.path = (fs::path(stage_dir) / file).string();
        if (!fs::exists(w.path))
          throw Error(w.path, 0, "study explore: the Stage bitmap does not exist (--stage-dir)");
      }
    } else {
      w.path = find_or_throw("worlds/" + w.name + ".yaml", "the world " + w.name);
    }
    out.push_back(w);
  }
  return out;
}

std::vector<ExploreStudyCase> explore_study_cases(const ExploreStudyOptions& opt,
                                                  const std::vector<ExploreStudyWorld>& worlds) {
  for (const auto& e : opt.explorers)
    if (!wanted(explore_study_explorers(), e))
      throw Error(fmt::format("study explore: no explorer named {} (thesis-p2, frontier){}",
                              quote_text(e), did_you_mean(e, explore_study_explorers())));
  for (const auto& p : opt.profiles)
    if (!wanted(explore_study_profiles(), p))
      throw Error(
          fmt::format("study explore: no profile named {} (thesis-webots, pololu-3pi-plus, {}){}",
                      quote_text(p), kLidarProfile, did_you_mean(p, explore_study_profiles())));
  if (opt.seeds < 0 || opt.seeds > 1000)
    throw Error(fmt::format("study explore: --seeds {} must be in [1, 1000]", opt.seeds));
  for (double t : {opt.time_limit_lidar_s, opt.time_limit_ranging_s})
    if (!(t > 0) || t > 1e6)
      throw Error(fmt::format("study explore: a time limit of {} s must be in (0, 1e6]", t));
  const int seeds = opt.seeds > 0 ? opt.seeds : (opt.full ? 3 : 1);
  std::vector<ExploreStudyCase> out;
  for (const ExploreStudyWorld& w : worlds)
    for (const std::string& p : explore_study_profiles()) {
      if (!wanted(opt.profiles, p)) continue;
      for (const std::string& e : explore_study_explorers()) {
        if (!wanted(opt.explorers, e)) continue;
        for (int s = 1; s <= seeds; ++s)
          out.push_back({e, p, w.name, s,
                         p == kLidarProfile ? opt.time_limit_lidar_s : opt.time_limit_ranging_s});
      }
    }
  return out;
}

ExploreStudyResult run_explore_study(const ExploreStudyOptions& opt) {
  ExploreStudyResult res;
  res.options = opt;
  // The default set: the thesis maps (the 16 m cave alone costs about as much CPU as they do;
  // docs/study-explore.md). --full: every world whose size is known; a bitmap without one
  // (simple_rooms unless --bitmap-size gives it) is left out with a note in study.md: its size
  // is not assumed.
  std::vector<std::string> only = opt.worlds;
  if (only.empty() && !opt.full)
    for (int m = 1; m <= 5; ++m) only.push_back(fmt::format("thesis-map{}", m));
  res.worlds = explore_study_worlds(only, opt.stage_dir, opt.bitmap_sizes);
  std::vector<ExploreStudyWorld> runnable;
  for (const ExploreStudyWorld& w : res.worlds) {
    if (!w.bitmap || (w.width_m > 0 && w.height_m > 0))
      runnable.push_back(w);
    else if (!opt.worlds.empty())  // asked for by name: say what is missing
      throw Error(fmt::format("study explore: world '{}' has no size: {}", w.name, w.source));
  }
  const auto cases = explore_study_cases(opt, runnable);
  if (cases.empty()) throw Error("study explore: the options select no run");
  const auto world_of = [&](const std::string& name) -> const ExploreStudyWorld& {
    return *std::find_if(runnable.begin(), runnable.end(),
                         [&](const auto& w) { return w.name == name; });
  };

  // Every scenario read first, so a bad override or a missing file stops the study before
  // anything runs.
  std::vector<Scenario> scenarios;
  scenarios.reserve(cases.size());
  for (const ExploreStudyCase& c : cases) {
    std::vector<std::string> o = case_overrides(c, world_of(c.world), opt.keep_runs);
    o.insert(o.end(), opt.overrides.begin(), opt.overrides.end());
    Scenario s = load_scenario(find_or_throw(template_of(c), "the study's scenario"), o);
    s.name = case_label(c);
    scenarios.push_back(std::move(s));
  }

  fs::create_directories(opt.out_dir);
  res.runs.resize(cases.size());
  res.jobs = study_jobs(opt.jobs);
  const std::vector<int> order = costliest_first(
      cases.size(), [&](int i) { return case_cost(cases[i], world_of(cases[i].world)); });
  const auto t0 = std::chrono::steady_clock::now();
  eval::run_parallel(
      static_cast<int>(cases.size()), res.jobs,
      [&](int k) {
        const int i = order[k];
        ExploreStudyRun& run = res.runs[i];
        run.c = cases[i];
        run.estimator = estimator_text(scenarios[i]);
        RunOptions ro;
        ro.stop_when_done = true;
        if (opt.keep_runs)
          ro.out_dir = (fs::path(opt.out_dir) / "runs" / case_label(cases[i])).string();
        const RunResult r = run_scenario(scenarios[i], ro);
        if (r.metrics.robots.empty() || r.maps.empty())
          throw Error(scenarios[i].path, 0, "study explore: the run has no occupancy-grid robot");
        const eval::RobotMetrics& m = r.metrics.robots.front();
        const RobotMapResult& map = r.maps.front();
        run.t50_s = map.coverage.t50_s();
        run.t90_s = map.coverage.t90_s();
        run.explored_fraction = map.score.explored_fraction;
        run.map_accuracy = map.score.map_accuracy;
        run.false_free_cells = map.score.false_free_cells;
        run.false_occupied_cells = map.score.false_occupied_cells;
        run.occupied_precision = map.score.occupied_precision;
        run.occupied_recall = map.score.occupied_recall;
        run.collisions = m.collisions;
        run.ate_rmse_m = m.ate_rmse_m;
        run.position_error_m_max = m.position_error_m_max;
        run.distance_m = m.distance_m;
        run.sim_time_s = r.metrics.sim_time_s;
        run.end_reason = map.end_reason;
        run.end_detail = map.end_detail;
        for (const eval::CoverageRow& row : map.coverage.rows())
          run.coverage.emplace_back(row.t_s, row.explored_fraction);
        run.wall_time_s = r.metrics.wall_time_s;
      },
      [&](int k) { return case_label(cases[order[k]]); },
      opt.progress ? std::function<void(const eval::JobProgress&)>(eval::print_progress_bar)
                   : nullptr);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Coverage plots: per world, one curve per explorer x profile, the median over seeds of the
  // explored fraction on a 1 s lattice.
  fs::create_directories(fs::path(opt.out_dir) / "plots");
  for (const ExploreStudyWorld& w : runnable) {
    std::vector<report::CoverageCurve> curves;
    for (const Group& g : groups_of(res)) {
      if (g.world != w.name) continue;
      std::vector<const std::vector<std::pair<double, double>>*> covs;
      for (const auto* run : g.runs) covs.push_back(&run->coverage);
      const auto pts = median_curve(covs);
      curves.push_back(report::coverage_curve(curve_name(g.explorer, g.profile), pts));
    }
    if (curves.empty()) continue;
    const std::string path = (fs::path(opt.out_dir) / plot_name(w.name)).string();
    const std::size_t seeds = groups_of(res).front().runs.size();
    report::plot_coverage(curves,
                          fmt::format("explored fraction, {} (median of {} seed{})", w.name, seeds,
                                      seeds == 1 ? "" : "s"),
                          path);
    res.plot_paths.push_back(path);
  }

  res.csv_path = (fs::path(opt.out_dir) / "study.csv").string();
  res.summary_path = (fs::path(opt.out_dir) / "summary.csv").string();
  res.coverage_path = (fs::path(opt.out_dir) / "coverage.csv").string();
  res.markdown_path = (fs::path(opt.out_dir) / "study.md").string();
  write_file_atomic((fs::path(opt.out_dir) / "timing.csv").string(),
                    timing_csv(res.jobs, res.wall_time_s, res.runs,
                               [](const ExploreStudyRun& x) { return case_label(x.c); }));
  write_file_atomic(res.coverage_path, explore_study_coverage_csv(res));
  write_file_atomic(res.summary_path, explore_study_summary_csv(res));
  write_file_atomic(res.csv_path, explore_study_csv(res));
  write_file_atomic(res.markdown_path, explore_study_markdown(res));
  return res;
}

std::string explore_study_csv(const ExploreStudyResult& r) {
  std::string c =
      "explorer,profile,world,seed,time_limit_s,estimator,t50_s,t90_s,explored_fraction,"
      "map_accuracy,false_free_cells,false_occupied_cells,occupied_precision,occupied_recall,"
      "collisions,ate_rmse_m,position_error_m_max,distance_m,sim_time_s,end_reason,end_detail\n";
  for (const ExploreStudyRun& x : r.runs)
    c += fmt::format(
        "{},{},{},{},{:g},{},{},{},{:.4f},{:.4f},{},{},{:.4f},{:.4f},{},{:.4f},{:.4f},{:.2f},{:.2f}"
        ","
        "{},{}\n",
        x.c.explorer, x.c.profile, x.c.world, x.c.seed, x.c.time_limit_s, csv_quote(x.estimator),
        opt_s(x.t50_s), opt_s(x.t90_s), x.explored_fraction, x.map_accuracy, x.false_free_cells,
        x.false_occupied_cells, x.occupied_precision, x.occupied_recall, x.collisions, x.ate_rmse_m,
        x.position_error_m_max, x.distance_m, x.sim_time_s, x.end_reason, csv_quote(x.end_detail));
  return c;
}

std::string explore_study_summary_csv(const ExploreStudyResult& r) {
  std::string c =
      "explorer,profile,world,runs,time_limit_s,median_t50_s,median_t90_s,runs_reaching_90,"
      "median_explored_fraction,median_map_accuracy,median_false_free_cells,median_collisions,"
      "median_ate_rmse_m,end_reasons\n";
  const auto cell = [](double t) { return std::isfinite(t) ? fmt::format("{:.1f}", t) : ""; };
  for (const Group& g : groups_of(r))
    c += fmt::format("{},{},{},{},{:g},{},{},{},{:.4f},{:.4f},{:g},{:g},{:.4f},{}\n", g.explorer,
                     g.profile, g.world, g.runs.size(), g.limit, cell(g.t50), cell(g.t90),
                     g.reached90, g.explored, g.accuracy, g.false_free, g.collisions, g.ate,
                     csv_quote(g.ends));
  return c;
}

std::string explore_study_coverage_csv(const ExploreStudyResult& r) {
  std::string c = "explorer,profile,world,seed,t_s,explored_fraction\n";
  for (const ExploreStudyRun& x : r.runs)
    for (const auto& [t, f] : x.coverage)
      c += fmt::format("{},{},{},{},{:.3f},{:.4f}\n", x.c.explorer, x.c.profile, x.c.world,
                       x.c.seed, t, f);
  return c;
}

std::string explore_study_markdown(const ExploreStudyResult& r) {
  const auto groups = groups_of(r);
  std::string m = "# Exploration study: thesis explorer against frontier exploration\n\n";
  double sim = 0;
  for (const auto& x : r.runs) sim += x.sim_time_s;
  int seeds = 0;
  for (const auto& x : r.runs) seeds = std::max(seeds, x.c.seed);
  m += fmt::format(
      "{} runs ({} seed{} each), {:.0f} simulated minutes. `swarmmap study explore{}`; the wall "
      "time is printed by the command, not written here, so that these files are the same for "
      "any --jobs.\n\n",
      r.runs.size(), seeds, seeds == 1 ? "" : "s", sim / 60, r.options.full ? " --full" : "");
  m += "Every run explores alone, from its world's start, until its explorer ends it or the time "
       "limit ("
       "pololu-3pi-plus-lidar: " +
       fmt::format("{:g}", r.options.time_limit_lidar_s) +
       " s; the ToF ring and the thesis lasers: " +
       fmt::format("{:g}", r.options.time_limit_ranging_s) +
       " s). Each profile has its realistic motion model on (wheel slip, Ed and Eb; "
       "docs/robot-profiles.md). Every robot maps on the log-odds occupancy grid (2.5 cm cells; "
       "the thesis explorer's turns and brake are unchanged, only its map is a grid), scored "
       "against the truth every second (docs/metrics.md).\n\n";
  // Estimators, per profile.
  std::map<std::string, std::string> est;
  for (const auto& x : r.runs) est[x.c.profile] = x.estimator;
  m += "Estimators:";
  for (const auto& [p, e] : est) m += fmt::format(" {}: {};", p, e);
  m.back() = '.';
  m += "\n\nWorlds:\n\n";
  for (const auto& w : r.worlds)
    m += fmt::format("- **{}**: {}{}\n", w.name, w.source,
                     w.bitmap && !(w.width_m > 0) ? " (**left out**: no size given)" : "");
  m += "\n## Frontier against the thesis explorer: time to 90 %\n\n"
       "The thesis explorer's median time to 90 % explored over frontier's, per world and "
       "profile (target: at least 2). `>` : the thesis explorer's median run did not reach 90 % "
       "within its time limit, so the ratio is at least the limit over frontier's time: met when "
       "that bound is at least 2, else not shown (the ratio is unknown).\n\n";
  m += "| world |";
  for (const auto& p : explore_study_profiles()) m += " " + p + " |";
  m += "\n|---|";
  for (std::size_t i = 0; i < explore_study_profiles().size(); ++i) m += "---|";
  m += "\n";
  int met = 0, known = 0, unknown = 0;
  std::vector<std::string> worlds_seen;
  for (const auto& g : groups)
    if (std::find(worlds_seen.begin(), worlds_seen.end(), g.world) == worlds_seen.end())
      worlds_seen.push_back(g.world);
  for (const auto& w : worlds_seen) {
    m += "| " + w + " |";
    for (const auto& p : explore_study_profiles()) {
      const Ratio q =
          ratio_of(find_group(groups, "thesis-p2", p, w), find_group(groups, "frontier", p, w));
      if (q.known) {
        ++known;
        met += q.met;
        unknown += q.unknown;
      }
      m += q.known ? fmt::format(" {} ({}) |", q.text, q.verdict()) : " - |";
    }
    m += "\n";
  }
  m += fmt::format("\nTarget met in {} of {} (world, profile) pairs", met, known);
  m += unknown > 0 ? fmt::format(
                         "; not shown in {} (the thesis explorer did not reach 90 % within its "
                         "limit and the bound, the limit over frontier's T90, is below 2).\n",
                         unknown)
                   : std::string(".\n");

  m += "\n## Summary per explorer, profile and world (medians over seeds)\n\n"
       "| world | profile | explorer | runs | T50 s | T90 s (reached) | explored | map accuracy | "
       "false free | collisions | ATE m | end "
       "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : groups)
    m += fmt::format(
        "| {} | {} | {} | {} | {} | {} ({} of {}) | {:.3f} | {:.3f} | {:g} | {:g} | "
        "{:.3f} | {} |\n",
        g.world, g.profile, g.explorer, g.runs.size(), time_text(g.t50), time_text(g.t90),
        g.reached90, g.runs.size(), g.explored, g.accuracy, g.false_free, g.collisions, g.ate,
        g.ends);
  m += "\n## Coverage curves\n\n"
       "Per world, the median over seeds of the explored fraction each second (a run that ended "
       "early keeps its final map), one curve per explorer and profile (legend: thesis = "
       "thesis-p2; webots = thesis-webots, 3pi+ = pololu-3pi-plus, 3pi+ lidar = "
       "pololu-3pi-plus-lidar).\n\n";
  for (const auto& w : worlds_seen) m += fmt::format("- {}: `{}`\n", w, plot_name(w));
  m += "\n## Every run\n\n"
       "| world | profile | explorer | seed | T50 s | T90 s | explored | map accuracy | false free "
       "| collisions | ATE m | end |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& x : r.runs)
    m += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {:.3f} | {:.3f} | {} | {} | {:.3f} | {} ({:.0f} "
        "s) |\n",
        x.c.world, x.c.profile, x.c.explorer, x.c.seed,
        x.t50_s ? fmt::format("{:.0f}", *x.t50_s) : "-",
        x.t90_s ? fmt::format("{:.0f}", *x.t90_s) : "-", x.explored_fraction, x.map_accuracy,
        x.false_free_cells, x.collisions, x.ate_rmse_m, x.end_reason, x.sim_time_s);
  m += "\nFiles: study.csv (every run), summary.csv (the medians), coverage.csv (every run's "
       "explored fraction over time), plots/coverage_<world>.png; timing.csv (wall times: the "
       "only file that changes between studies of the same options).\n";
  return m;
}

}  // namespace swarmmap::runner
