#include "runner/thesis_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "core/angle.hpp"
#include "core/atomic_file.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "eval/parallel_jobs.hpp"
#include "runner/run.hpp"
#include "runner/scenario.hpp"
#include "sim/static_geometry.hpp"
#include "world/load_world.hpp"

namespace swarmmap::runner {

const std::vector<ThesisExperiment>& thesis_experiments() {
  // FACTS.md section 5 (thesis chapter 9): prototype, sensor, start section, minutes, sections
  // entered, max accumulated error bound, collisions the thesis reports.
  static const std::vector<ThesisExperiment> table = [] {
    std::vector<ThesisExperiment> t{
        {"p1-sonar-s1-5min", 1, "sonar", 1, 5, 3, "1, 2, 3", 0.175, false, false, "", {}, ""},
        {"p1-sonar-s1-60min",
         1,
         "sonar",
         1,
         60,
         3,
         "1, 2, 3 (stuck looping in 3)",
         0.25,
         false,
         false,
         "stuck looping in 3",
         {},
         ""},
        {"p1-sonar-s6-5min",
         1,
         "sonar",
         6,
         5,
         2,
         "6, 7",
         20.0,
         true,
         true,
         "collision with a box corner",
         {},
         ""},
        {"p1-sonar-s6-60min",
         1,
         "sonar",
         6,
         60,
         2,
         "6, 7",
         160.0,
         true,
         true,
         "repeated collisions",
         {},
         ""},
        {"p1-laser-s1-5min", 1, "laser", 1, 5, 8, "all but 7", 1.0, false, false, "", {}, ""},
        {"p1-laser-s1-60min",
         1,
         "laser",
         1,
         60,
         9,
         "all nine",
         14.0,
         false,
         false,
         "error grows after 10,000 nodes, looping 6-7",
         {},
         ""},
        {"p1-laser-s6-5min", 1, "laser", 6, 5, 4, "6, 5, 8, 9", 1.4, false, false, "", {}, ""},
        {"p1-laser-s6-60min",
         1,
         "laser",
         6,
         60,
         9,
         "all nine (then stuck looping 4-5)",
         7.0,
         false,
         false,
         "stuck looping 4-5",
         {},
         ""},
        {"p2-sonar-s1-60min",
         2,
         "sonar",
         1,
         60,
         3,
         "1, 2, 3 (stuck in 3)",
         0.7,
         false,
         false,
         "stuck in 3",
         {},
         ""},
        {"p2-sonar-s6-60min",
         2,
         "sonar",
         6,
         60,
         2,
         "6, 7 only",
         250.0,
         true,
         true,
         "repeated collisions",
         {},
         ""},
        {"p2-laser-s1-60min", 2, "laser", 1, 60, 9, "all nine", 1.75, false, false, "", {}, ""},
        {"p2-laser-s6-60min",
         2,
         "laser",
         6,
         60,
         5,
         "6, 7, 5, 8, 9",
         1.75,
         false,
         false,
         "",
         {},
         ""},
    };
    // The sections the thesis names and the seed-text lines its figures come from
    // (../shared/seed/000_daee525ba6def0c5.txt).
    const std::vector<std::string> all{"1", "2", "3", "4", "5", "6", "7", "8", "9"};
    const std::vector<std::pair<std::vector<std::string>, std::string>> sets{
        {{"1", "2", "3"}, "l.955"},
        {{"1", "2", "3"}, "l.973"},
        {{"6", "7"}, "l.1003, l.1005"},
        {{"6", "7"}, "l.1018, l.1022"},
        {{"1", "2", "3", "4", "8", "9", "5", "6"}, "l.1049-1051, l.1065"},
        {all, "l.1085"},
        {{"6", "5", "8", "9"}, "l.1098, l.1116"},
        {all, "l.1125"},
        {{"1", "2", "3"}, "l.1186"},
        {{"6", "7"}, "l.1200, l.1202"},
        {all, "l.1223, l.1227"},
        {{"6", "7", "5", "8", "9"}, "l.1241, l.1243"},
    };
    for (std::size_t i = 0; i < t.size(); ++i) {
      t[i].thesis_section_set = sets[i].first;
      t[i].seed_lines = sets[i].second;
    }
    return t;
  }();
  return table;
}

std::vector<ThesisVariant> thesis_variants(const ThesisExperiment& e) {
  const std::string profile =
      e.prototype == 1 ? (e.sensor == "sonar" ? "thesis-webots-p1-sonar" : "thesis-webots-p1")
                       : (e.sensor == "sonar" ? "thesis-webots-sonar" : "thesis-webots");
  auto use = [](const std::string& p) { return "robots.0.profile=" + p; };
  std::vector<ThesisVariant> v{{"literal", "the scenario as it is (the literal reading)", {}}};
  if (e.prototype == 1) {
    v.push_back({"ring-60",
                 "the 60 deg base of s. 7.1 instead of Figure 27's 45 deg ring",
                 {use(e.sensor == "sonar" ? "thesis-webots-p1-60-sonar" : "thesis-webots-p1-60")}});
    v.push_back({"dead-end-70cm",
                 "P1 with the dead-end stop and the 70 cm condition on its 180 deg turn (from "
                 "P2's code)",
                 {"behaviour.explorer.p1_dead_end_stop=true",
                  "behaviour.explorer.p1_rear_turn_front_limit=true"}});
    v.push_back({"mixed-30",
                 "l.886's undefined mixed case read as a corridor (ds0_min 30 cm)",
                 {"behaviour.explorer.ds0_min_mixed_cm=30"}});
  }
  if (e.sensor == "sonar")
    v.push_back({"hcsr04",
                 "the HC-SR04 model (5 rays over 15 deg, 0.5 % noise) as the sonar",
                 {use(profile + "-hcsr04")}});
  v.push_back(
      {"32ms", "the .wbt's real step: step(3) on a 32 ms basicTimeStep", {use(profile + "-32ms")}});
  v.push_back({"friction",
               "the wheel-floor friction model (mu 1, 10 N m servo, loads from the .wbt; "
               "sim/friction_contact.hpp): the wheels slip at start-up, lock and slide at stops",
               {use(profile + "-friction")}});
  return v;
}

std::vector<std::string> thesis_distribution_names() {
  std::vector<std::string> n;
  for (const auto& e : thesis_experiments())
    if (e.start_section == 6) n.push_back(e.scenario + "--starts");
  return n;
}

std::string thesis_difference(const ThesisExperiment& e, const eval::RobotMetrics& ours) {
  std::vector<std::string> missing, extra, what;
  auto has = [](const auto& list, const std::string& s) {
    return std::find(list.begin(), list.end(), s) != list.end();
  };
  std::vector<std::string> entered;
  for (const auto& x : ours.sections_entered) entered.push_back(x.section);
  for (const auto& s : e.thesis_section_set)
    if (!has(entered, s)) missing.push_back(s);
  for (const auto& s : entered)
    if (!has(e.thesis_section_set, s)) extra.push_back(s);
  if (!missing.empty()) what.push_back(fmt::format("never enters {}", fmt::join(missing, ", ")));
  if (!extra.empty()) what.push_back(fmt::format("also enters {}", fmt::join(extra, ", ")));
  // The thesis counted the collisions it saw in Webots' view: a crash (the body stopped), not a
  // graze it slides through (issue 15 s. 5); grazes are reported beside the verdict.
  if (e.thesis_collisions != (ours.crashes > 0))
    what.push_back(e.thesis_collisions ? "no crash where the thesis saw collisions"
                                       : fmt::format("{} crash{} where the thesis saw none",
                                                     ours.crashes, ours.crashes == 1 ? "" : "es"));
  return fmt::format("{}", fmt::join(what, "; "));
}

namespace {

std::string sections_text(const eval::RobotMetrics& r) {
  std::string s;
  for (const auto& e : r.sections_entered) s += (s.empty() ? "" : ", ") + e.section;
  return s.empty() ? "none" : s;
}

bool within_bound(const ThesisExperiment& e, double ours) {
  return e.thesis_error_above ? ours > e.thesis_error_bound_pct : ours < e.thesis_error_bound_pct;
}

std::string bound_text(const ThesisExperiment& e) {
  return fmt::format("{} {:g} %", e.thesis_error_above ? ">" : "<", e.thesis_error_bound_pct);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

}  // namespace

StudyResult run_thesis_study(const StudyOptions& opt) {
  const auto dir = find_data_path("scenarios/thesis");
  if (!dir)
    throw Error(
        "scenarios/thesis not found in the current directory, beside the executable or in their "
        "parents");
  // --only: rows by name, distributions by "<row>--starts" ("starts": all of them).
  const std::vector<std::string> dist_names = thesis_distribution_names();
  const auto selected = [&](const std::string& name) {
    return std::find(opt.only.begin(), opt.only.end(), name) != opt.only.end();
  };
  std::vector<ThesisExperiment> todo, todo_dist;
  for (const auto& e : thesis_experiments()) {
    if (opt.only.empty() || selected(e.scenario)) todo.push_back(e);
    if (e.start_section == 6 && (selected(e.scenario + "--starts") || selected("starts")))
      todo_dist.push_back(e);
  }
  std::vector<std::string> names;
  for (const auto& e : thesis_experiments()) names.push_back(e.scenario);
  names.insert(names.end(), dist_names.begin(), dist_names.end());
  names.push_back("starts");
  for (const auto& o : opt.only)
    if (std::find(names.begin(), names.end(), o) == names.end())
      throw Error(fmt::format("study thesis: no experiment named {} (experiments: {}){}",
                              quote_text(o), fmt::join(names, ", "), did_you_mean(o, names)));
  if (!todo_dist.empty() && opt.starts < 1)
    throw Error(fmt::format("study thesis: --starts {} (a distribution needs at least 1 start)",
                            opt.starts));

  // The runs: every row's readings (literal first). Read every scenario first, so a broken file
  // stops the study before anything runs.
  struct Job {
    ThesisExperiment experiment;
    ThesisVariant variant;
    Scenario scenario;
    int distribution = -1;  ///< index into result.distributions, or -1 for a row's reading
    int sample = -1;
  };
  std::vector<Job> jobs_todo;
  for (const auto& e : todo) {
    std::vector<ThesisVariant> vs = thesis_variants(e);
    if (!opt.variants) vs.resize(1);
    if (!opt.readings.empty())
      std::erase_if(vs, [&](const ThesisVariant& v) {
        return v.name != "literal" &&
               std::find(opt.readings.begin(), opt.readings.end(), v.name) == opt.readings.end();
      });
    for (const auto& v : vs) {
      std::vector<std::string> ov = v.overrides;
      ov.insert(ov.end(), opt.overrides.begin(), opt.overrides.end());
      jobs_todo.push_back(
          {e, v,
           load_scenario((std::filesystem::path(*dir) / (e.scenario + ".yaml")).string(), ov)});
    }
  }

  // The distributions: the literal reading (with --set) from every sampled start, in free space
  // of the row's own world for its own robot.
  StudyResult result;
  for (const auto& e : todo_dist) {
    const Scenario base = load_scenario(
        (std::filesystem::path(*dir) / (e.scenario + ".yaml")).string(), opt.overrides);
    if (base.robots.size() != 1) throw Error(base.path, 0, "a thesis scenario has one robot");
    const world::LoadedWorld w = world::load_world(base.world, base.world_load);
    StartDistribution d;
    d.experiment = e;
    d.box = section6_start_box(w.world);
    d.seed = opt.starts_seed;
    const std::vector<Pose2> starts =
        sample_starts(d.box, opt.starts, d.seed, sim::StaticGeometry(w.world),
                      base.robots[0].loaded.description.body_radius_m);
    const int di = static_cast<int>(result.distributions.size());
    for (int k = 0; k < static_cast<int>(starts.size()); ++k) {
      StartRun run;
      run.sample = k;
      run.start = starts[k];
      d.runs.push_back(run);
      Scenario sc = base;
      sc.robots[0].start.clear();
      sc.robots[0].start_pose = starts[k];
      jobs_todo.push_back({e, {"starts", "", {}}, std::move(sc), di, k});
    }
    result.distributions.push_back(std::move(d));
  }

  std::filesystem::create_directories(opt.out_dir);
  result.rows.resize(jobs_todo.size());
  const int jobs = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  // Longest runs first (simulated steps times rays per step), so two cores finish together;
  // the rows keep the table's order whatever order they run in.
  std::vector<int> order(jobs_todo.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const auto cost = [&](int i) { return estimated_run_cost(jobs_todo[i].scenario); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost(a) > cost(b); });
  const auto name_of = [&](int i) {
    const Job& j = jobs_todo[i];
    if (j.distribution >= 0) return fmt::format("{}--starts/{}", j.experiment.scenario, j.sample);
    return j.variant.name == "literal" ? j.experiment.scenario
                                       : j.experiment.scenario + "--" + j.variant.name;
  };
  const auto t0 = std::chrono::steady_clock::now();
  eval::run_parallel(
      static_cast<int>(jobs_todo.size()), jobs,
      [&](int k) {
        const int i = order[k];
        const Job& job = jobs_todo[i];
        RunOptions ro;
        if (job.distribution >= 0) {
          // A start of a distribution: the simulation and its metrics, no run directory.
          const RunResult r = run_scenario(job.scenario, ro);
          StartRun& run = result.distributions[job.distribution].runs[job.sample];
          run.ours = r.metrics.robots.front();
          run.sim_time_s = r.metrics.sim_time_s;
          run.matches = thesis_difference(job.experiment, run.ours).empty();
          run.within_bound = within_bound(job.experiment, run.ours.thesis_error_pct_max);
          return;
        }
        StudyRow& row = result.rows[i];
        row.experiment = job.experiment;
        row.variant = job.variant.name;
        row.run_dir = (std::filesystem::path(opt.out_dir) / name_of(i)).string();
        ro.out_dir = row.run_dir;
        ro.viewer_file = opt.viewer;
        const RunResult r = run_scenario(job.scenario, ro);
        if (r.metrics.robots.empty())
          throw Error(job.scenario.path, 0, "the scenario has no robot");
        row.ours = r.metrics.robots.front();
        row.sim_time_s = r.metrics.sim_time_s;
        row.wall_time_s = r.metrics.wall_time_s;
      },
      [&](int k) { return name_of(order[k]); },
      opt.progress ? std::function<void(const eval::JobProgress&)>(eval::print_progress_bar)
                   : nullptr);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The rows' slots of the distributions' jobs stay empty: drop them (the rows keep their order).
  std::erase_if(result.rows, [](const StudyRow& r) { return r.run_dir.empty(); });
  result.markdown_path = (std::filesystem::path(opt.out_dir) / "study.md").string();
  result.csv_path = (std::filesystem::path(opt.out_dir) / "study.csv").string();
  write_file_atomic(result.csv_path, thesis_study_csv(result));
  const std::string starts_csv = (std::filesystem::path(opt.out_dir) / "starts.csv").string();
  if (!result.distributions.empty()) {
    result.starts_csv_path = starts_csv;
    write_file_atomic(result.starts_csv_path, thesis_starts_csv(result));
  } else {
    std::filesystem::remove(starts_csv);  // an earlier study's, which this one did not run
  }
  write_file_atomic(result.markdown_path, thesis_study_markdown(result));
  return result;
}

std::string thesis_study_summary(const std::vector<StudyRow>& all_rows) {
  std::vector<StudyRow> rows;
  for (const auto& r : all_rows)
    if (r.variant == "literal") rows.push_back(r);
  std::vector<double> laser_sections, sonar_sections, laser_err, sonar_err;
  int sonar_s6 = 0, sonar_s6_colliding = 0, laser_colliding = 0;
  for (const auto& r : rows) {
    const bool laser = r.experiment.sensor == "laser";
    (laser ? laser_sections : sonar_sections)
        .push_back(static_cast<double>(r.ours.sections_entered.size()));
    (laser ? laser_err : sonar_err).push_back(r.ours.thesis_error_pct_max);
    if (!laser && r.experiment.start_section == 6) {
      ++sonar_s6;
      if (r.ours.collisions > 0) ++sonar_s6_colliding;
    }
    if (laser && r.ours.collisions > 0) ++laser_colliding;
  }
  std::string s;
  if (!laser_sections.empty() && !sonar_sections.empty()) {
    const double ls = mean(laser_sections), ss = mean(sonar_sections);
    const double le = mean(laser_err), se = mean(sonar_err);
    const bool beats = ls >= ss && le <= se;
    s += fmt::format(
        "- **Laser against sonar**: laser runs entered {:.1f} sections on average against {:.1f} "
        "for "
        "sonar, with a mean max accumulated error of {:.2f} % against {:.2f} %. {}\n",
        ls, ss, le, se,
        beats ? "Laser beats sonar here too, as in the thesis."
              : "Unlike the thesis, laser does not beat sonar on both counts here.");
  }
  if (sonar_s6 > 0)
    s += fmt::format(
        "- **Sonar collisions from section 6**: {} of {} sonar runs from section 6 collided{}; the "
        "thesis "
        "reports collisions in all of them (a box corner, then repeated collisions). Laser runs "
        "with "
        "collisions: {}.\n",
        sonar_s6_colliding, sonar_s6,
        sonar_s6_colliding == sonar_s6 ? " (they appear here too)" : "", laser_colliding);
  std::vector<std::string> diffs;
  for (const auto& r : rows) {
    const auto& e = r.experiment;
    const int ours = static_cast<int>(r.ours.sections_entered.size());
    std::vector<std::string> what;
    if (std::abs(ours - e.thesis_sections) >= 2)
      what.push_back(fmt::format("{} sections against the thesis's {}", ours, e.thesis_sections));
    if (!within_bound(e, r.ours.thesis_error_pct_max))
      what.push_back(fmt::format("max error {:.3g} % where the thesis has {}",
                                 r.ours.thesis_error_pct_max, bound_text(e)));
    if (e.thesis_collisions != (r.ours.collisions > 0))
      what.push_back(
          e.thesis_collisions
              ? "no collision where the thesis saw some"
              : fmt::format("{} collisions where the thesis reports none", r.ours.collisions));
    if (!what.empty()) diffs.push_back(fmt::format("{}: {}", e.scenario, fmt::join(what, "; ")));
  }
  if (diffs.empty()) {
    s += "- **Differences**: every row agrees with the thesis within its stated bounds.\n";
  } else {
    s += fmt::format("- **Where we differ** ({} of {} rows):\n", diffs.size(), rows.size());
    for (const auto& d : diffs) s += "  - " + d + "\n";
    s += "- **Why, as far as the model explains it**: the section-6 start is approximate (the "
         "thesis "
         "gives only a picture of it); the sonar table, ray count and cone are ours (the thesis "
         "does not give them; docs/sensors.md), and they decide which box corners a sonar misses; "
         "a run is one seed of a chaotic process: a 1 mm difference at a turn sends the robot down "
         "another corridor an hour later, so section counts of single runs differ by chance. The "
         "accumulated error is a ratio of distances from the corner and says little about the "
         "real position error, listed beside it.\n";
  }
  return s;
}

namespace {
// Collision episodes by kind: "no collision", "1 crash", "2 crashes, 1 graze".
std::string contacts_text(std::int64_t grazes, std::int64_t crashes) {
  if (grazes + crashes == 0) return "no collision";
  std::vector<std::string> parts;
  if (crashes > 0) parts.push_back(fmt::format("{} crash{}", crashes, crashes == 1 ? "" : "es"));
  if (grazes > 0) parts.push_back(fmt::format("{} graze{}", grazes, grazes == 1 ? "" : "s"));
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::string cell_of(const StudyRow& r) {
  return fmt::format("{} ({}); {}; {:.3g} %", sections_text(r.ours), r.ours.sections_entered.size(),
                     contacts_text(r.ours.grazes, r.ours.crashes), r.ours.thesis_error_pct_max);
}

std::string thesis_text(const ThesisExperiment& e) {
  return fmt::format("{} ({}); {}; {} ({})", fmt::join(e.thesis_section_set, ", "),
                     e.thesis_sections, e.thesis_collisions ? "collisions" : "no collision",
                     bound_text(e), e.seed_lines);
}
}  // namespace

namespace {
const StartDistribution* distribution_of(const StudyResult& res, const std::string& scenario) {
  for (const auto& d : res.distributions)
    if (d.experiment.scenario == scenario) return &d;
  return nullptr;
}

int matching_runs(const StartDistribution& d) {
  int n = 0;
  for (const auto& r : d.runs) n += r.matches ? 1 : 0;
  return n;
}

std::string pct(int k, std::size_t n) {
  return n == 0 ? "-" : fmt::format("{:.0f} %", 100.0 * k / static_cast<double>(n));
}
}  // namespace

std::string thesis_study_markdown(const StudyResult& res) {
  std::string m = "# The thesis study: chapter 9 rerun\n\n";
  double sim = 0;
  std::size_t start_runs = 0;
  for (const auto& r : res.rows) sim += r.sim_time_s;
  for (const auto& d : res.distributions)
    for (const auto& r : d.runs) {
      sim += r.sim_time_s;
      ++start_runs;
    }
  m += fmt::format("{} runs, {:.0f} simulated minutes in {:.1f} s of wall time.\n\n",
                   res.rows.size() + start_runs, sim / 60.0, res.wall_time_s);
  if (!res.rows.empty()) {
    // The row table: one line per experiment, its readings side by side.
    std::vector<std::string> names;
    std::vector<std::pair<std::string, std::string>> meanings;
    for (const auto& r : res.rows)
      if (std::find(names.begin(), names.end(), r.variant) == names.end()) {
        names.push_back(r.variant);
        for (const auto& v : thesis_variants(r.experiment))
          if (v.name == r.variant) meanings.emplace_back(v.name, v.meaning);
      }
    m += "## Row table\n\nEach cell: sections entered, in order of first entry (count); "
         "collision episodes by kind (a crash stops the body, a graze slides along; "
         "docs/metrics.md); max accumulated error. Verdict: the literal reading against the "
         "thesis (the same set of sections, collisions seen or not, a collision seen being a "
         "crash: the thesis counted what it saw in Webots' view); cause: what differs, and "
         "which named reading gives the thesis's conclusion instead; for a section-6 row whose "
         "distribution over starts ran, how many of its starts give the thesis's conclusion. "
         "Readings:\n\n";
    for (const auto& [n, meaning] : meanings) m += fmt::format("- `{}`: {}\n", n, meaning);
    m += "\n| experiment | thesis (seed lines) |";
    for (const auto& n : names) m += " " + n + " |";
    m += " verdict | cause |\n|---|---|";
    for (std::size_t i = 0; i < names.size(); ++i) m += "---|";
    m += "---|---|\n";
    for (const auto& lit : res.rows) {
      const auto& e = lit.experiment;
      if (lit.variant != "literal") continue;
      m += fmt::format("| {} | {} |", e.scenario, thesis_text(e));
      std::vector<std::string> matching;
      for (const auto& n : names) {
        const StudyRow* found = nullptr;
        for (const auto& r : res.rows)
          if (r.experiment.scenario == e.scenario && r.variant == n) found = &r;
        // Appended piece by piece: GCC 12's -Wrestrict misreads `" " + string&&` here (a false
        // positive of its memcpy overlap check).
        if (found) {
          m += ' ';
          m += cell_of(*found);
          m += " |";
        } else {
          m += " - |";
        }
        if (found && n != "literal" && thesis_difference(e, found->ours).empty())
          matching.push_back(n);
      }
      const std::string diff = thesis_difference(e, lit.ours);
      std::vector<std::string> cause;
      if (!diff.empty()) {
        cause.push_back(diff);
        cause.push_back(matching.empty() ? "no named reading gives the thesis's conclusion"
                                         : fmt::format("the thesis's conclusion with {}",
                                                       fmt::join(matching, ", ")));
      }
      if (!e.thesis_collisions && lit.ours.grazes > 0)
        cause.push_back(fmt::format("{} graze{} (not counted: the thesis would not have seen it)",
                                    lit.ours.grazes, lit.ours.grazes == 1 ? "" : "s"));
      if (const StartDistribution* d = distribution_of(res, e.scenario))
        cause.push_back(
            fmt::format("over {} starts in Figure 61's box the thesis's conclusion from {} ({})",
                        d->runs.size(), matching_runs(*d), pct(matching_runs(*d), d->runs.size())));
      m +=
          fmt::format(" {} | {} |\n", diff.empty() ? "same conclusion" : "differs",
                      cause.empty() ? std::string("-") : fmt::format("{}", fmt::join(cause, "; ")));
    }
    m += "\n## Every run\n\n";
    m += "| experiment | reading | proto | sensor | start | min | sections (thesis) | sections "
         "(ours) | max error % (thesis) | max error % (ours) | position error max m | collisions "
         "(thesis) | collisions (ours) | grazes / crashes | nodes |\n";
    m += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : res.rows) {
      const auto& e = r.experiment;
      m += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} ({}) | {} ({}) | {} | {:.3f}{} | {:.3f} | {} | {} | "
          "{} / {} | {} |\n",
          e.scenario, r.variant, e.prototype, e.sensor, e.start_section, e.minutes,
          e.thesis_sections, e.thesis_sections_text, r.ours.sections_entered.size(),
          sections_text(r.ours), bound_text(e), r.ours.thesis_error_pct_max,
          within_bound(e, r.ours.thesis_error_pct_max) ? "" : " (outside)",
          r.ours.position_error_m_max, e.thesis_collisions ? "yes" : "none reported",
          r.ours.collisions, r.ours.grazes, r.ours.crashes, r.ours.nodes);
    }
    m += "\n## Summary (literal readings)\n\n" + thesis_study_summary(res.rows);
    m += "\nEach run's directory (metrics.json, plots, report.html) is beside this file, named "
         "after the experiment (and `--reading` for the named alternatives).\n";
  }
  m += thesis_starts_markdown(res);
  return m;
}

std::string thesis_starts_markdown(const StudyResult& res) {
  if (res.distributions.empty()) return "";
  const StartBox& box = res.distributions.front().box;
  std::string m = fmt::format(
      "\n## Section-6 starts: each row over Figure 61's uncertainty\n\n"
      "The thesis shows its section-6 start only in a picture (Figure 61, l.980 and l.1092). "
      "Each row below was run, literal reading, from {} starts sampled in the box ({:.2f} m, "
      "{:.2f} m, {:.0f} deg) +- ({:.2f} m, {:.2f} m, {:.0f} deg) (docs/study-thesis.md gives "
      "the reasoning): a Latin hypercube, seed {}, every start's body at least {:.2f} m from "
      "every obstacle. starts.csv lists every start and its outcome; those runs write no run "
      "directory. An outcome: the sections entered in order of first entry, crashed or not, "
      "grazed or not, "
      "the max accumulated error on the thesis's side of its bound or not.\n",
      res.distributions.front().runs.size(), box.nominal.x(), box.nominal.y(),
      rad2deg(box.nominal.yaw), box.half_x_m, box.half_y_m, rad2deg(box.half_yaw_rad),
      res.distributions.front().seed, kStartClearance_m);
  for (const auto& d : res.distributions) {
    const auto& e = d.experiment;
    int within = 0, both = 0;
    for (const auto& r : d.runs) {
      within += r.within_bound ? 1 : 0;
      both += r.matches && r.within_bound ? 1 : 0;
    }
    const int k = matching_runs(d);
    m += fmt::format(
        "\n### {}\n\nThe thesis: {}. The thesis's conclusion (its set of sections, crashes "
        "or none) from {} of {} starts ({}); with the max error also on its side of {}: "
        "{} of {} ({}). Error on its side of the bound from {} starts.\n\n",
        e.scenario, thesis_text(e), k, d.runs.size(), pct(k, d.runs.size()), bound_text(e), both,
        d.runs.size(), pct(both, d.runs.size()), within);
    m += fmt::format(
        "| sections entered, in order | crashed | grazed | max error {} | runs | share | "
        "collision episodes per run | grazes / crashes (all its runs) | max error % | the "
        "thesis's conclusion |\n|---|---|---|---|---|---|---|---|---|---|\n",
        bound_text(e));
    // "a" or "a .. b" (a range over the outcome's runs).
    auto range = [](const std::string& a, const std::string& b) {
      return a == b ? a : a + " .. " + b;
    };
    for (const StartOutcome& o : start_outcomes(d.runs)) {
      m += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} / {} | {} | {} |\n",
          o.sections.empty() ? "none" : fmt::format("{}", fmt::join(o.sections, ", ")),
          o.crashed ? "yes" : "no", o.grazed ? "yes" : "no", o.within_bound ? "yes" : "no", o.runs,
          pct(o.runs, d.runs.size()),
          range(std::to_string(o.collisions_min), std::to_string(o.collisions_max)), o.grazes,
          o.crashes,
          range(fmt::format("{:.3g}", o.error_min_pct), fmt::format("{:.3g}", o.error_max_pct)),
          o.matches ? "yes" : "no");
    }
  }
  return m;
}

std::string thesis_study_csv(const StudyResult& res) {
  std::string c =
      "experiment,prototype,sensor,start_section,minutes,thesis_sections,ours_sections,ours_"
      "sections_list,"
      "thesis_error_bound_pct,thesis_error_above,ours_thesis_error_pct_max,within_thesis_bound,"
      "ours_position_error_m_max,ours_ate_rmse_m,thesis_collisions,ours_collisions,ours_nodes,ours_"
      "distance_m,"
      "sim_time_s,wall_time_s,reading\n";
  for (const auto& r : res.rows) {
    const auto& e = r.experiment;
    std::string list;
    for (const auto& s : r.ours.sections_entered) list += (list.empty() ? "" : " ") + s.section;
    c += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{:.6f},{},{:.6f},{:.6f},{},{},{},{:.4f},{:.3f},{:.3f},{}\n",
        e.scenario, e.prototype, e.sensor, e.start_section, e.minutes, e.thesis_sections,
        r.ours.sections_entered.size(), list, e.thesis_error_bound_pct,
        e.thesis_error_above ? "true" : "false", r.ours.thesis_error_pct_max,
        within_bound(e, r.ours.thesis_error_pct_max) ? "true" : "false",
        r.ours.position_error_m_max, r.ours.ate_rmse_m, e.thesis_collisions ? "true" : "false",
        r.ours.collisions, r.ours.nodes, r.ours.distance_m, r.sim_time_s, r.wall_time_s, r.variant);
  }
  return c;
}

}  // namespace swarmmap::runner

namespace swarmmap::runner {

std::string thesis_starts_csv(const StudyResult& res) {
  // The start pose in shortest round-trip form: `--set robots.0.start=[x, y, yaw]` reruns it.
  std::string c =
      "experiment,sample,x_m,y_m,yaw_rad,sections_list,collisions,grazes,crashes,thesis_error_"
      "pct_max,position_error_m_max,matches_thesis,within_thesis_bound\n";
  for (const auto& d : res.distributions)
    for (const auto& r : d.runs) {
      std::string list;
      for (const auto& s : r.ours.sections_entered) list += (list.empty() ? "" : " ") + s.section;
      c += fmt::format("{},{},{},{},{},{},{},{},{},{:.6f},{:.6f},{},{}\n", d.experiment.scenario,
                       r.sample, r.start.x(), r.start.y(), r.start.yaw, list, r.ours.collisions,
                       r.ours.grazes, r.ours.crashes, r.ours.thesis_error_pct_max,
                       r.ours.position_error_m_max, r.matches ? "true" : "false",
                       r.within_bound ? "true" : "false");
    }
  return c;
}

}  // namespace swarmmap::runner
