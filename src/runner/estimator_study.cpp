#include "runner/estimator_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "estimation/estimator_registry.hpp"
#include "eval/parallel_jobs.hpp"
#include "runner/run.hpp"
#include "runner/scenario.hpp"

namespace swarmmap::runner {

namespace fs = std::filesystem;

namespace {

const char* kOdometry = "odometry";
const char* kEkf = "ekf";
const char* kScanToMap = "ekf+scan_to_map";

std::string find_or_throw(const std::string& relative, const std::string& what) {
  const auto p = find_data_path(relative);
  if (!p)
    throw Error(fmt::format(
        "study slam: {} ({}) not found in the current directory, beside the executable or in "
        "their parents",
        what, relative));
  return fs::absolute(*p).lexically_normal().string();
}

bool has(const std::vector<std::string>& v, const std::string& name) {
  return std::find(v.begin(), v.end(), name) != v.end();
}

// The frontier scenario of the profile, as it ships (the explorer's own settings).
std::string template_of(const EstimatorStudyCase& c) {
  return c.profile == "pololu-3pi-plus-lidar" ? "scenarios/explore-frontier-lidar-map1.yaml"
                                              : "scenarios/explore-frontier-tof-map1.yaml";
}

// behaviour.estimation for an estimator of the study.
std::string estimation_of(const std::string& e) {
  if (e == kOdometry) return "{kind: wheel_odometry}";
  if (e == kScanToMap) return "{kind: ekf, scan_to_map: {enabled: true}}";
  return "{kind: " + e + "}";
}

std::vector<std::string> case_overrides(const EstimatorStudyCase& c, const std::string& world) {
  return {"world=" + world, "robots.0.profile=" + c.profile, "robots.0.start=section1",
          "robots.0.motion_model.enabled=true", fmt::format("seed={}", c.seed),
          // A second past the explore phase, so that the phase's own end ends the run.
          fmt::format("duration_s={}", c.time_limit_s + 1.0),
          fmt::format("behaviour.mission=[{{phase: explore, duration_s: {}}}]", c.time_limit_s),
          "behaviour.estimation=" + estimation_of(c.estimator),
          "behaviour.mapping.kind=occupancy_grid",
          "outputs={workspace: false, maps: false, node_series: false, plots: false, report: "
          "false}"};
}

std::string case_label(const EstimatorStudyCase& c) {
  return fmt::format("{}_{}_{}_s{}", c.world, c.profile, c.estimator, c.seed);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::string opt_num(const std::optional<double>& v, const char* f = "{:.5f}") {
  return v ? fmt::format(fmt::runtime(f), *v) : std::string();
}

std::string csv_quote(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

// The runs of one (world, profile, estimator), in the result's order.
struct Group {
  std::string world, profile, estimator;
  std::vector<const EstimatorStudyRun*> runs;  ///< those that ran
  std::string not_run;                         ///< the reason, when none ran
  double ate = 0, rpe = 0, accuracy = 0, explored = 0;
  std::string ends;
};

std::vector<Group> groups_of(const EstimatorStudyResult& r) {
  std::vector<Group> out;
  for (const EstimatorStudyRun& run : r.runs) {
    auto it = std::find_if(out.begin(), out.end(), [&](const Group& g) {
      return g.world == run.c.world && g.profile == run.c.profile && g.estimator == run.c.estimator;
    });
    if (it == out.end()) {
      out.push_back({run.c.world, run.c.profile, run.c.estimator, {}, {}, 0, 0, 0, 0, {}});
      it = out.end() - 1;
    }
    if (run.ran)
      it->runs.push_back(&run);
    else
      it->not_run = run.not_run;
  }
  for (Group& g : out) {
    std::vector<double> ate, rpe, acc, ex;
    std::map<std::string, int> ends;
    for (const EstimatorStudyRun* x : g.runs) {
      ate.push_back(x->ate_rmse_m);
      if (x->rpe_m_per_m) rpe.push_back(*x->rpe_m_per_m);
      acc.push_back(x->map_accuracy);
      ex.push_back(x->explored_fraction);
      ++ends[x->end_reason];
    }
    g.ate = median(ate);
    g.rpe = median(rpe);
    g.accuracy = median(acc);
    g.explored = median(ex);
    for (const auto& [k, n] : ends)
      g.ends += (g.ends.empty() ? "" : ", ") + fmt::format("{} {}", k, n);
  }
  return out;
}

const Group* find_group(const std::vector<Group>& gs, const std::string& world,
                        const std::string& profile, const std::string& estimator) {
  for (const Group& g : gs)
    if (g.world == world && g.profile == profile && g.estimator == estimator) return &g;
  return nullptr;
}

std::string num(double v, const char* f = "{:.4f}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("-");
}

}  // namespace

std::vector<std::string> estimator_study_estimators() {
  std::vector<std::string> v{kOdometry, kEkf, kScanToMap};
  for (const estimation::EstimatorKind& k : estimation::estimator_kinds()) {
    const std::string n = k.name;
    if (n != "thesis" && n != "wheel_odometry" && n != kEkf) v.push_back(n);
  }
  return v;
}

const std::vector<std::string>& estimator_study_profiles() {
  static const std::vector<std::string> v{"pololu-3pi-plus", "pololu-3pi-plus-lidar"};
  return v;
}

std::vector<EstimatorStudyCase> estimator_study_cases(const EstimatorStudyOptions& o) {
  const std::vector<std::string> all_e = estimator_study_estimators();
  for (const auto& e : o.estimators)
    if (!has(all_e, e))
      throw Error(fmt::format("study slam: no estimator named {} ({}){}", quote_text(e),
                              fmt::join(all_e, ", "), did_you_mean(e, all_e)));
  for (const auto& p : o.profiles)
    if (!has(estimator_study_profiles(), p))
      throw Error(fmt::format("study slam: no profile named {} ({}){}", quote_text(p),
                              fmt::join(estimator_study_profiles(), ", "),
                              did_you_mean(p, estimator_study_profiles())));
  for (const auto& w : o.worlds) {
    bool ok = false;
    for (int m = 1; m <= 5; ++m) ok = ok || w == fmt::format("thesis-map{}", m);
    if (!ok)
      throw Error(fmt::format(
          "study slam: no world named {} (thesis-map1 .. thesis-map5){}", quote_text(w),
          did_you_mean(
              w, {"thesis-map1", "thesis-map2", "thesis-map3", "thesis-map4", "thesis-map5"})));
  }
  if (o.seeds < 1 || o.seeds > 1000)
    throw Error(fmt::format("study slam: --seeds {} must be in [1, 1000]", o.seeds));
  if (!(o.time_limit_s > 0) || o.time_limit_s > 1e6)
    throw Error(
        fmt::format("study slam: a time limit of {} s must be in (0, 1e6]", o.time_limit_s));
  const std::vector<std::string> worlds =
      o.worlds.empty() ? std::vector<std::string>{"thesis-map1"} : o.worlds;
  std::vector<EstimatorStudyCase> out;
  for (const std::string& w : worlds)
    for (const std::string& p : estimator_study_profiles()) {
      if (!o.profiles.empty() && !has(o.profiles, p)) continue;
      for (const std::string& e : all_e) {
        if (!o.estimators.empty() && !has(o.estimators, e)) continue;
        for (int s = 1; s <= o.seeds; ++s) out.push_back({e, p, w, s, o.time_limit_s});
      }
    }
  return out;
}

EstimatorStudyResult run_estimator_study(const EstimatorStudyOptions& opt) {
  EstimatorStudyResult res;
  res.options = opt;
  const auto cases = estimator_study_cases(opt);
  if (cases.empty()) throw Error("study slam: the options select no run");

  // Every scenario read first: a missing file or a bad --set stops the study before anything
  // runs. A kind that rejects a profile (an Error naming the estimation block) makes that case
  // "not run", with its reason.
  std::vector<std::optional<Scenario>> scenarios(cases.size());
  res.runs.resize(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const EstimatorStudyCase& c = cases[i];
    EstimatorStudyRun& run = res.runs[i];
    run.c = c;
    std::vector<std::string> o =
        case_overrides(c, find_or_throw("worlds/" + c.world + ".yaml", "the world " + c.world));
    const std::size_t own = o.size();
    o.insert(o.end(), opt.overrides.begin(), opt.overrides.end());
    const std::string path = find_or_throw(template_of(c), "the study's scenario");
    try {
      Scenario s = load_scenario(path, o);
      s.name = case_label(c);
      if (c.estimator == kScanToMap && !s.robots.front().loaded.description.lidars.empty()) {
        // A lidar robot maps with its lidar, not its distance sensors; the ring's matches are
        // for the robots whose grid the ring builds.
        run.not_run =
            "scan_to_map matches the distance-sensor ring, which a lidar robot does not "
            "map with";
        continue;
      }
      scenarios[i] = std::move(s);
    } catch (const Error& e) {
      // Without the study's estimation the scenario must load: otherwise the fault is not the
      // kind's (a bad --set, a broken file) and the study stops.
      std::vector<std::string> plain(o.begin(), o.begin() + static_cast<std::ptrdiff_t>(own));
      plain.erase(std::remove(plain.begin(), plain.end(),
                              "behaviour.estimation=" + estimation_of(c.estimator)),
                  plain.end());
      plain.insert(plain.end(), opt.overrides.begin(), opt.overrides.end());
      (void)load_scenario(path, plain);
      run.not_run = e.what();
    }
  }

  fs::create_directories(opt.out_dir);
  res.jobs =
      opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<int> todo;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (scenarios[i]) todo.push_back(static_cast<int>(i));
  // Lidar runs first (the longest), so the cores finish together; the files do not depend on it.
  std::stable_sort(todo.begin(), todo.end(), [&](int a, int b) {
    return (cases[a].profile == "pololu-3pi-plus-lidar") >
           (cases[b].profile == "pololu-3pi-plus-lidar");
  });
  const auto t0 = std::chrono::steady_clock::now();
  eval::run_parallel(
      static_cast<int>(todo.size()), res.jobs,
      [&](int k) {
        const int i = todo[k];
        EstimatorStudyRun& run = res.runs[i];
        RunOptions ro;
        ro.stop_when_done = true;
        RunResult r;
        try {
          r = run_scenario(*scenarios[i], ro);
        } catch (const Error& e) {
          // A kind that refuses the robot when it is built (a SLAM without a lidar).
          run.not_run = e.what();
          return;
        }
        if (r.metrics.robots.empty() || r.maps.empty())
          throw Error(scenarios[i]->path, 0, "study slam: the run has no occupancy-grid robot");
        const eval::RobotMetrics& m = r.metrics.robots.front();
        run.ran = true;
        run.ate_rmse_m = m.ate_rmse_m;
        run.rpe_m_per_m = m.rpe_m_per_m;
        run.rpe_rad_per_m = m.rpe_rad_per_m;
        run.map_accuracy = r.maps.front().score.map_accuracy;
        run.explored_fraction = r.maps.front().score.explored_fraction;
        run.end_reason = r.maps.front().end_reason;
        run.collisions = m.collisions;
        run.distance_m = m.distance_m;
        run.sim_time_s = r.metrics.sim_time_s;
        if (m.scan_to_map) {
          const eval::ScanToMapMetrics& s = *m.scan_to_map;
          run.scan_to_map = true;
          run.s2m_windows = s.windows;
          run.s2m_accepted = s.accepted;
          run.s2m_gated = s.gated;
          run.s2m_rejected = s.few_returns + s.no_map + s.poor_score + s.degenerate;
          run.s2m_mean_returns = s.mean_returns;
          run.s2m_mean_innovation_m = s.mean_innovation_m;
          run.s2m_mean_constrained = s.mean_constrained;
        }
        run.wall_time_s = r.metrics.wall_time_s;
      },
      [&](int k) { return case_label(cases[todo[k]]); },
      opt.progress ? std::function<void(const eval::JobProgress&)>(eval::print_progress_bar)
                   : nullptr);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  res.csv_path = (fs::path(opt.out_dir) / "study.csv").string();
  res.markdown_path = (fs::path(opt.out_dir) / "study.md").string();
  write_file_atomic(res.csv_path, estimator_study_csv(res));
  write_file_atomic(res.markdown_path, estimator_study_markdown(res));
  return res;
}

std::string estimator_study_csv(const EstimatorStudyResult& r) {
  std::string c =
      "estimator,profile,world,seed,time_limit_s,ran,ate_rmse_m,rpe_m_per_m,rpe_rad_per_m,"
      "map_accuracy,explored_fraction,collisions,distance_m,sim_time_s,end_reason,s2m_windows,"
      "s2m_accepted,s2m_gated,s2m_rejected,s2m_mean_returns,s2m_mean_innovation_m,"
      "s2m_mean_constrained,not_run\n";
  for (const EstimatorStudyRun& x : r.runs) {
    c += fmt::format("{},{},{},{},{:g},{},", x.c.estimator, x.c.profile, x.c.world, x.c.seed,
                     x.c.time_limit_s, x.ran ? "true" : "false");
    if (x.ran)
      c += fmt::format("{:.5f},{},{},{:.4f},{:.4f},{},{:.2f},{:.2f},{},", x.ate_rmse_m,
                       opt_num(x.rpe_m_per_m), opt_num(x.rpe_rad_per_m), x.map_accuracy,
                       x.explored_fraction, x.collisions, x.distance_m, x.sim_time_s, x.end_reason);
    else
      c += ",,,,,,,,,";
    if (x.scan_to_map)
      c += fmt::format("{},{},{},{},{:.1f},{:.4f},{:.2f},", x.s2m_windows, x.s2m_accepted,
                       x.s2m_gated, x.s2m_rejected, x.s2m_mean_returns, x.s2m_mean_innovation_m,
                       x.s2m_mean_constrained);
    else
      c += ",,,,,,,";
    c += csv_quote(x.not_run) + "\n";
  }
  return c;
}

std::string estimator_study_markdown(const EstimatorStudyResult& r) {
  const auto groups = groups_of(r);
  std::string m = "# Estimator study: odometry, EKF, EKF + scan-to-map, SLAM\n\n";
  int ran = 0;
  double sim = 0;
  for (const auto& x : r.runs) {
    ran += x.ran;
    sim += x.sim_time_s;
  }
  m += fmt::format(
      "{} runs ({} run, {} not run), {} seed{} each, {:.0f} simulated minutes. `swarmmap study "
      "slam`; the wall time is printed by the command, not written here, so that these files are "
      "the same for any --jobs.\n\n",
      r.runs.size(), ran, r.runs.size() - ran, r.options.seeds, r.options.seeds == 1 ? "" : "s",
      sim / 60);
  m += fmt::format(
      "Every run is the frontier exploration of its profile's shipped scenario "
      "(scenarios/explore-frontier-tof-map1.yaml, -lidar-map1.yaml), from section 1 of its world, "
      "for at most {:g} s, with the profile's realistic motion model on, mapped on the log-odds "
      "grid; only behaviour.estimation differs. ATE: RMS of the position error over the run; "
      "RPE per metre of true path (docs/metrics.md); map accuracy and explored fraction of the "
      "robot's grid against the truth at the end.\n\n",
      r.options.time_limit_s);
  m += "Estimators: `odometry` = kind wheel_odometry (encoders only); `ekf` = wheels + gyro + "
       "compass; `ekf+scan_to_map` = the EKF with behaviour.estimation.scan_to_map on "
       "(docs/estimation.md); any other name is the registered kind of that name.\n\n";

  m += "## Medians over seeds\n\n"
       "| world | profile | estimator | runs | ATE m | RPE m/m | map accuracy | explored | end "
       "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Group& g : groups) {
    if (g.runs.empty()) {
      m += fmt::format("| {} | {} | {} | 0 | not run: {} | | | | |\n", g.world, g.profile,
                       g.estimator, g.not_run);
      continue;
    }
    m += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", g.world, g.profile,
                     g.estimator, g.runs.size(), num(g.ate), num(g.rpe, "{:.5f}"),
                     num(g.accuracy, "{:.3f}"), num(g.explored, "{:.3f}"), g.ends);
  }

  // The ring's verdict: did its matches improve on the EKF they update?
  m += "\n## Scan-to-map on the ToF ring\n\n";
  bool any = false;
  for (const Group& g : groups) {
    if (g.estimator != kScanToMap || g.runs.empty()) continue;
    const Group* base = find_group(groups, g.world, g.profile, kEkf);
    long long windows = 0, accepted = 0, gated = 0, rejected = 0;
    std::vector<double> innov, returns;
    for (const auto* x : g.runs) {
      windows += x->s2m_windows;
      accepted += x->s2m_accepted;
      gated += x->s2m_gated;
      rejected += x->s2m_rejected;
      innov.push_back(x->s2m_mean_innovation_m);
      returns.push_back(x->s2m_mean_returns);
    }
    any = true;
    m += fmt::format(
        "- **{} on {}**: {} windows; matches accepted {} ({:.0f} %), outside the gate {}, "
        "rejected (few returns, no map, poor score, degenerate) {}; median returns per window "
        "{:.0f}; median |match - prediction| {:.3f} m.",
        g.profile, g.world, windows, accepted, windows ? 100.0 * accepted / windows : 0.0, gated,
        rejected, median(returns), median(innov));
    if (base && !base->runs.empty()) {
      const bool better = g.ate < base->ate;
      m += fmt::format(
          " ATE {} m with the updates against {} m without ({}); map accuracy {} against {}.",
          num(g.ate), num(base->ate),
          better ? "better"
                 : "no better: the matches do not improve "
                   "on the EKF",
          num(g.accuracy, "{:.3f}"), num(base->accuracy, "{:.3f}"));
      if (!better && std::isfinite(base->ate) && median(innov) > base->ate)
        m += fmt::format(
            " The matches differ from the EKF's prediction by {:.1f} x the EKF's own ATE: the "
            "ring's returns against its own grid are too coarse to correct it.",
            median(innov) / base->ate);
    }
    m += "\n";
  }
  if (!any) m += "No ekf+scan_to_map run in this study.\n";

  m += "\n## Every run\n\n"
       "| world | profile | estimator | seed | ATE m | RPE m/m | map accuracy | explored | "
       "collisions | end | scan-to-map accepted / windows |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const EstimatorStudyRun& x : r.runs) {
    if (!x.ran) {
      m += fmt::format("| {} | {} | {} | {} | not run | | | | | | |\n", x.c.world, x.c.profile,
                       x.c.estimator, x.c.seed);
      continue;
    }
    m += fmt::format(
        "| {} | {} | {} | {} | {:.4f} | {} | {:.3f} | {:.3f} | {} | {} ({:.0f} s) | {} |\n",
        x.c.world, x.c.profile, x.c.estimator, x.c.seed, x.ate_rmse_m, opt_num(x.rpe_m_per_m),
        x.map_accuracy, x.explored_fraction, x.collisions, x.end_reason, x.sim_time_s,
        x.scan_to_map ? fmt::format("{} / {}", x.s2m_accepted, x.s2m_windows) : "-");
  }
  m += "\nFiles: study.csv (every run, the scan-to-map counts of metrics.json "
       "robots[].scan_to_map included).\n";
  return m;
}

}  // namespace swarmmap::runner
