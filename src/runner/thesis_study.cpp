#include "runner/thesis_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "eval/parallel_jobs.hpp"
#include "runner/run.hpp"
#include "runner/scenario.hpp"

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
  if (e.thesis_collisions != (ours.collisions > 0))
    what.push_back(e.thesis_collisions ? "no collision where the thesis saw some"
                                       : fmt::format("{} collisions", ours.collisions));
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
  std::vector<ThesisExperiment> todo;
  for (const auto& e : thesis_experiments())
    if (opt.only.empty() ||
        std::find(opt.only.begin(), opt.only.end(), e.scenario) != opt.only.end())
      todo.push_back(e);
  std::vector<std::string> names;
  for (const auto& e : thesis_experiments()) names.push_back(e.scenario);
  for (const auto& o : opt.only)
    if (std::none_of(todo.begin(), todo.end(), [&](const auto& e) { return e.scenario == o; }))
      throw Error(fmt::format("study thesis: no experiment named {} (experiments: {}){}",
                              quote_text(o), fmt::join(names, ", "), did_you_mean(o, names)));

  // The runs: every row's readings (literal first). Read every scenario first, so a broken file
  // stops the study before anything runs.
  struct Job {
    ThesisExperiment experiment;
    ThesisVariant variant;
    Scenario scenario;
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

  std::filesystem::create_directories(opt.out_dir);
  StudyResult result;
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
    return j.variant.name == "literal" ? j.experiment.scenario
                                       : j.experiment.scenario + "--" + j.variant.name;
  };
  const auto t0 = std::chrono::steady_clock::now();
  eval::run_parallel(
      static_cast<int>(jobs_todo.size()), jobs,
      [&](int k) {
        const int i = order[k];
        StudyRow& row = result.rows[i];
        row.experiment = jobs_todo[i].experiment;
        row.variant = jobs_todo[i].variant.name;
        row.run_dir = (std::filesystem::path(opt.out_dir) / name_of(i)).string();
        RunOptions ro;
        ro.out_dir = row.run_dir;
        const RunResult r = run_scenario(jobs_todo[i].scenario, ro);
        if (r.metrics.robots.empty())
          throw Error(jobs_todo[i].scenario.path, 0, "the scenario has no robot");
        row.ours = r.metrics.robots.front();
        row.sim_time_s = r.metrics.sim_time_s;
        row.wall_time_s = r.metrics.wall_time_s;
      },
      [&](int k) { return name_of(order[k]); },
      opt.progress ? std::function<void(const eval::JobProgress&)>(eval::print_progress_bar)
                   : nullptr);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.markdown_path = (std::filesystem::path(opt.out_dir) / "study.md").string();
  result.csv_path = (std::filesystem::path(opt.out_dir) / "study.csv").string();
  write_file_atomic(result.csv_path, thesis_study_csv(result));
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
std::string cell_of(const StudyRow& r) {
  return fmt::format("{} ({}); {} coll.; {:.3g} %", sections_text(r.ours),
                     r.ours.sections_entered.size(), r.ours.collisions,
                     r.ours.thesis_error_pct_max);
}
}  // namespace

std::string thesis_study_markdown(const StudyResult& res) {
  std::string m = "# The thesis study: chapter 9 rerun\n\n";
  double sim = 0;
  for (const auto& r : res.rows) sim += r.sim_time_s;
  m += fmt::format("{} runs, {:.0f} simulated minutes in {:.1f} s of wall time.\n\n",
                   res.rows.size(), sim / 60.0, res.wall_time_s);
  // The row table: one line per experiment, its readings side by side.
  std::vector<std::string> names;
  std::vector<std::pair<std::string, std::string>> meanings;
  for (const auto& r : res.rows)
    if (std::find(names.begin(), names.end(), r.variant) == names.end()) {
      names.push_back(r.variant);
      for (const auto& v : thesis_variants(r.experiment))
        if (v.name == r.variant) meanings.emplace_back(v.name, v.meaning);
    }
  m += "## Row table\n\nEach cell: sections entered (count); collision episodes; max "
       "accumulated error. Verdict: the literal reading against the thesis (same sections, "
       "collisions seen or not); cause: what differs, and which named reading gives the "
       "thesis's conclusion instead. Readings:\n\n";
  for (const auto& [n, meaning] : meanings) m += fmt::format("- `{}`: {}\n", n, meaning);
  m += "\n| experiment | thesis (seed lines) |";
  for (const auto& n : names) m += " " + n + " |";
  m += " verdict | cause |\n|---|---|";
  for (std::size_t i = 0; i < names.size(); ++i) m += "---|";
  m += "---|---|\n";
  std::vector<std::string> done;
  for (const auto& lit : res.rows) {
    const auto& e = lit.experiment;
    if (lit.variant != "literal") continue;
    m += fmt::format("| {} | {} ({}); {}; {} ({}) |", e.scenario,
                     fmt::join(e.thesis_section_set, ", "), e.thesis_sections,
                     e.thesis_collisions ? "collisions" : "no collision", bound_text(e),
                     e.seed_lines);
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
    std::string cause = diff.empty() ? "-" : diff;
    if (!diff.empty())
      cause += matching.empty()
                   ? "; no named reading gives the thesis's sections"
                   : fmt::format("; the thesis's conclusion with {}", fmt::join(matching, ", "));
    m += fmt::format(" {} | {} |\n", diff.empty() ? "same conclusion" : "differs", cause);
  }
  m += "\n## Every run\n\n";
  m += "| experiment | reading | proto | sensor | start | min | sections (thesis) | sections "
       "(ours) | "
       "max error % (thesis) | max error % (ours) | position error max m | collisions (thesis) | "
       "collisions (ours) | nodes |\n";
  m += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : res.rows) {
    const auto& e = r.experiment;
    m += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} ({}) | {} ({}) | {} | {:.3f}{} | {:.3f} | {} | {} | {} "
        "|\n",
        e.scenario, r.variant, e.prototype, e.sensor, e.start_section, e.minutes, e.thesis_sections,
        e.thesis_sections_text, r.ours.sections_entered.size(), sections_text(r.ours),
        bound_text(e), r.ours.thesis_error_pct_max,
        within_bound(e, r.ours.thesis_error_pct_max) ? "" : " (outside)",
        r.ours.position_error_m_max, e.thesis_collisions ? "yes" : "none reported",
        r.ours.collisions, r.ours.nodes);
  }
  m += "\n## Summary (literal readings)\n\n" + thesis_study_summary(res.rows);
  m += "\nEach run's directory (metrics.json, plots, report.html) is beside this file, named after "
       "the experiment (and `--reading` for the named alternatives).\n";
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
