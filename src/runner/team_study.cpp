#include "runner/team_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

#include "core/angle.hpp"
#include "core/atomic_file.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "eval/parallel_jobs.hpp"
#include "report/figure.hpp"
#include "runner/run.hpp"
#include "runner/scenario.hpp"
#include "runner/study_stats.hpp"
#include "world/footprint.hpp"
#include "world/load_world.hpp"

namespace swarmmap::runner {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The team mission's scenario (issue 12's `make run`): its robots, explorer, estimator, mapping,
// navigation and DSCT settings are what the study measures; the study replaces the world, the
// robots' starts, the mission (explore only), the seed and the failures.
const char* kTemplate = "scenarios/team-dsct-mission-map1.yaml";
const char* kProfile = "pololu-3pi-plus";

bool wanted(const std::vector<std::string>& only, const std::string& name) {
  return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
}

std::string fmt_pose(const Pose2& p) {
  return fmt::format("[{}, {}, {}]", p.x(), p.y(), p.yaw);
}

std::string case_label(const TeamStudyCase& c) {
  return fmt::format("{}_n{}_{}_s{}", c.world, c.robots, c.variant, c.seed);
}

std::string opt_s(const std::optional<double>& t) {
  return t ? fmt::format("{:.1f}", *t) : std::string();
}
std::string time_text(double t) {
  return std::isfinite(t) ? fmt::format("{:.0f}", t) : std::string("not reached");
}

// The study's own settings of a case, applied before the user's --set.
std::vector<std::string> case_overrides(const TeamStudyCase& c, const TeamStudyWorld& w,
                                        const std::vector<Pose2>& starts, bool keep_runs) {
  std::vector<std::string> o;
  o.push_back("world=" + w.world.path);
  if (w.world.bitmap)
    o.push_back(fmt::format("world_bitmap={{size_m: [{}, {}], boundary: true}}", w.world.width_m,
                            w.world.height_m));
  std::string robots = "robots=[";
  for (int i = 0; i < c.robots; ++i)
    robots += fmt::format("{}{{name: r{}, profile: {}, start: {}}}", i ? ", " : "", i, kProfile,
                          fmt_pose(starts[i]));
  o.push_back(robots + "]");
  o.push_back(fmt::format("seed={}", c.seed));
  // A second past the explore phase, so that the phase's own end is what ends the run
  // (RunOptions::stop_when_done), as in study explore.
  o.push_back(fmt::format("duration_s={}", c.time_limit_s + 1.0));
  o.push_back(
      fmt::format("behaviour.mission=[{{phase: explore, duration_s: {}}}]", c.time_limit_s));
  // The template kills its master; every variant sets its own failures.
  o.push_back("team.failures.master_killed.at_s=-1");
  if (c.variant == "master_killed")
    o.push_back(fmt::format("team.failures.master_killed.at_s={}", c.fail_at_s));
  else if (c.variant == "robot_dead")
    o.push_back(fmt::format("team.failures.robot_dies={{robot: r{}, at_s: {}}}", c.robots - 1,
                            c.fail_at_s));
  else if (c.variant == "loss30")
    o.push_back("team.radio.loss_probability=0.3");
  if (!keep_runs)
    o.push_back(
        "outputs={workspace: false, maps: false, node_series: false, plots: false, report: "
        "false}");
  return o;
}

// Relative cost of a run, for the order runs start in (longest first; outputs do not depend on
// it).
double case_cost(const TeamStudyCase& c, const TeamStudyWorld& w) {
  const double area = w.world.bitmap ? w.world.width_m * w.world.height_m / 25.0 : 1.0;
  return c.time_limit_s * c.robots * std::sqrt(area);
}

struct Group {
  std::string world, variant;
  int robots = 0;
  std::vector<const TeamStudyRun*> runs;
  double t50 = kInf, t90 = kInf, explored = 0, accuracy = 0, overlap = 0, bytes = 0, collisions = 0,
         limit = 0;
  int reached90 = 0;
  std::string ends;
};

std::vector<Group> groups_of(const TeamStudyResult& r) {
  std::vector<Group> out = groups_in_order<Group>(
      r.runs, [](const TeamStudyRun& x) { return std::tuple(x.c.world, x.c.robots, x.c.variant); },
      [](Group& g, const TeamStudyRun& x) {
        g.world = x.c.world;
        g.robots = x.c.robots;
        g.variant = x.c.variant;
      });
  for (Group& g : out) {
    std::vector<double> t50, t90, ex, acc, ov, by, col;
    std::map<std::string, int> ends;
    for (const TeamStudyRun* run : g.runs) {
      t50.push_back(run->t50_s.value_or(kInf));
      t90.push_back(run->t90_s.value_or(kInf));
      g.reached90 += run->t90_s.has_value();
      ex.push_back(run->explored_fraction);
      acc.push_back(run->map_accuracy);
      ov.push_back(run->overlap_fraction);
      by.push_back(run->bytes_per_robot);
      col.push_back(static_cast<double>(run->collisions));
      g.limit = run->c.time_limit_s;
      g.ends += (g.ends.empty() ? "" : "; ") + run->ends;
    }
    g.t50 = censored_median(t50);
    g.t90 = censored_median(t90);
    g.explored = censored_median(ex);
    g.accuracy = censored_median(acc);
    g.overlap = censored_median(ov);
    g.bytes = censored_median(by);
    g.collisions = censored_median(col);
  }
  return out;
}

const Group* find_group(const std::vector<Group>& gs, const std::string& world, int robots,
                        const std::string& variant) {
  for (const Group& g : gs)
    if (g.world == world && g.robots == robots && g.variant == variant) return &g;
  return nullptr;
}

// One target's line in study.md: the figure it was judged on and the verdict.
struct Verdict {
  std::string world, target, figure, verdict;  ///< verdict: "met", "not met", "not measured"
};

// T90 of N robots against one robot's, the target ratio `limit`.
Verdict speedup(const std::vector<Group>& gs, const std::string& world, int n, double limit) {
  Verdict v{world, fmt::format("{} robots: T90 <= {:g} x one robot's", n, limit), "",
            "not measured"};
  const Group* one = find_group(gs, world, 1, "lossless");
  const Group* team = find_group(gs, world, n, "lossless");
  if (!one || !team) {
    v.figure = fmt::format("no lossless run of {} in this study", one ? fmt::format("{}", n) : "1");
    return v;
  }
  if (!std::isfinite(team->t90)) {
    v.figure = fmt::format("{} robots did not reach 90 % within {:g} s (median)", n, team->limit);
    v.verdict = "not met";
    return v;
  }
  if (std::isfinite(one->t90)) {
    const double q = team->t90 / one->t90;
    v.figure = fmt::format("{:.0f} s / {:.0f} s = {:.2f}", team->t90, one->t90, q);
    v.verdict = q <= limit ? "met" : "not met";
  } else {
    // One robot's median run did not reach 90 % within the limit: it would need longer, so the
    // ratio is below T90(N) / limit (an upper bound: met when the bound is).
    const double q = team->t90 / one->limit;
    v.figure = fmt::format("{:.0f} s / (> {:.0f} s: one robot did not reach 90 %) < {:.2f}",
                           team->t90, one->limit, q);
    v.verdict = q <= limit ? "met" : "not shown (one robot's T90 unknown)";
  }
  return v;
}

std::vector<Verdict> master_killed(const std::vector<Group>& gs, const std::string& world, int n,
                                   double timeout_s) {
  std::vector<Verdict> out;
  const Group* g = find_group(gs, world, n, "master_killed");
  if (!g) return out;
  const std::string who = fmt::format("master killed, {} robots: ", n);
  // The worst seed decides (every run must meet it).
  double worst_elect = 0, worst_kept = 1;
  int elected = 0, kept_known = 0, explored = 0, alive = 0;
  for (const TeamStudyRun* r : g->runs) {
    if (r->elect_timeouts) {
      ++elected;
      worst_elect = std::max(worst_elect, *r->elect_timeouts);
    }
    if (r->kept_fraction) {
      ++kept_known;
      worst_kept = std::min(worst_kept, *r->kept_fraction);
    }
    explored += r->ended_explored;
    alive += r->alive;
  }
  const int runs = static_cast<int>(g->runs.size());
  Verdict e{world, who + "new master within <= 3 heartbeat timeouts", "", ""};
  if (elected < runs) {
    e.figure = fmt::format("no new master in {} of {} runs", runs - elected, runs);
    e.verdict = "not met";
  } else {
    e.figure = fmt::format("worst of {} runs: {:.2f} timeouts ({:.2f} s; timeout {:g} s)", runs,
                           worst_elect, worst_elect * timeout_s, timeout_s);
    e.verdict = worst_elect <= 3.0 ? "met" : "not met";
  }
  out.push_back(e);
  Verdict k{world, who + ">= 99 % of the fused map's known cells kept", "", ""};
  if (kept_known < runs) {
    k.figure =
        fmt::format("not measured in {} of {} runs (no new master fused)", runs - kept_known, runs);
    k.verdict = "not met";
  } else {
    k.figure = fmt::format("worst of {} runs: {:.2f} %", runs, 100 * worst_kept);
    k.verdict = worst_kept >= 0.99 ? "met" : "not met";
  }
  out.push_back(k);
  Verdict x{world, who + "the exploration still ends `explored`", "", ""};
  x.figure =
      fmt::format("{} of {} surviving robots ended explored ({} runs)", explored, alive, runs);
  x.verdict = alive > 0 && explored == alive ? "met" : "not met";
  out.push_back(x);
  return out;
}

std::vector<Verdict> loss(const std::vector<Group>& gs, const std::string& world, int n) {
  std::vector<Verdict> out;
  const Group* l = find_group(gs, world, n, "loss30");
  const Group* b = find_group(gs, world, n, "lossless");
  if (!l || !b) return out;
  const std::string who = fmt::format("30 % loss, {} robots: ", n);
  Verdict a{world, who + "merged-map accuracy within 1 pp of lossless", "", ""};
  const double pp = 100 * (l->accuracy - b->accuracy);
  a.figure =
      fmt::format("{:.3f} against {:.3f} ({:+.2f} pp, medians)", l->accuracy, b->accuracy, pp);
  a.verdict = pp >= -1.0 ? "met" : "not met";  // better than lossless is within
  out.push_back(a);
  Verdict t{world, who + "T90 <= 1.5 x lossless", "", ""};
  if (!std::isfinite(l->t90)) {
    t.figure = fmt::format("with loss 90 % not reached within {:g} s (median)", l->limit);
    t.verdict = "not met";
  } else if (!std::isfinite(b->t90)) {
    t.figure = fmt::format("{:.0f} s; lossless did not reach 90 % (median)", l->t90);
    t.verdict = "not shown (lossless T90 unknown)";
  } else {
    const double q = l->t90 / b->t90;
    t.figure = fmt::format("{:.0f} s / {:.0f} s = {:.2f}", l->t90, b->t90, q);
    t.verdict = q <= 1.5 ? "met" : "not met";
  }
  out.push_back(t);
  return out;
}

std::vector<Verdict> verdicts(const TeamStudyResult& r) {
  const auto gs = groups_of(r);
  std::vector<Verdict> out;
  for (const TeamStudyWorld& w : r.worlds) {
    const std::string& name = w.world.name;
    if (!find_group(gs, name, 1, "lossless") && !find_group(gs, name, 3, "lossless")) continue;
    out.push_back(speedup(gs, name, 3, 0.5));
    out.push_back(speedup(gs, name, 5, 0.35));
    for (int n : {2, 3, 5, 8}) {
      for (auto& v : master_killed(gs, name, n, r.heartbeat_timeout_s)) out.push_back(v);
      for (auto& v : loss(gs, name, n)) out.push_back(v);
    }
  }
  return out;
}

// A line plot of one figure against the team size: per world one line through the lossless
// cells' medians (a cell whose median is not finite is left out), the failure variants as dots
// in the world's colour.
struct SizePlot {
  std::string title, y_label, path;
  double (*value)(const Group&);
};

void plot_against_size(const TeamStudyResult& r, const SizePlot& p) {
  const auto gs = groups_of(r);
  int n_max = 1;
  double y_max = 0;
  for (const Group& g : gs) {
    n_max = std::max(n_max, g.robots);
    const double v = p.value(g);
    if (std::isfinite(v)) y_max = std::max(y_max, v);
  }
  report::Figure fig(1000, 560);
  fig.set_title(p.title);
  fig.subtitle(
      "lines: lossless (median over seeds); dots: failure variants; left out: not reached");
  fig.legend_outside(300);
  report::AxesSpec axes;
  axes.x_min = 0;
  axes.x_max = n_max + 1;
  axes.y_min = 0;
  axes.y_max = y_max > 0 ? y_max * 1.1 : 1.0;
  axes.x_label = "robots";
  axes.y_label = p.y_label;
  axes.equal_aspect = false;
  fig.set_axes(axes);
  const auto& variants = team_study_variants();
  for (std::size_t wi = 0; wi < r.worlds.size(); ++wi) {
    const std::string& world = r.worlds[wi].world.name;
    for (std::size_t vi = 0; vi < variants.size(); ++vi) {
      const report::Color col =
          report::colors::categorical(static_cast<int>(wi * variants.size() + vi));
      std::vector<Vec2> pts;
      for (const Group& g : gs)
        if (g.world == world && g.variant == variants[vi] && std::isfinite(p.value(g)))
          pts.push_back({static_cast<double>(g.robots), p.value(g)});
      if (pts.empty()) continue;
      std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
      if (vi == 0) {
        fig.polyline(pts, col, 2.0);
        fig.legend(world, col);
      } else {
        fig.legend(fmt::format("{} {}", world, variants[vi]), col, report::LegendKind::Marker);
      }
      fig.markers(pts, col, vi == 0 ? 3.5 : 5.0);
    }
  }
  fig.write_png(p.path);
}

}  // namespace

const std::vector<std::string>& team_study_variants() {
  static const std::vector<std::string> v{"lossless", "master_killed", "loss30", "robot_dead"};
  return v;
}

std::vector<Pose2> team_start_poses(const world::World& world, const std::string& world_name,
                                    const Pose2& area, int n, double spacing_m, double clearance_m,
                                    double path_clearance_m) {
  if (n < 1) throw Error(fmt::format("study team: {} robots: at least 1", n));
  const Vec2 c = area.position;
  // The centre is the world's own start (the scenario's place for one robot): it needs room for
  // the body only.
  if (world::clearance(world, c) < path_clearance_m)
    throw Error(
        fmt::format("study team: {}: the start area ({}, {}) is {:.3f} m from an obstacle, "
                    "less than {} m",
                    world_name, c.x, c.y, world::clearance(world, c), path_clearance_m));
  // Hexagonal lattice points within 3 + ceil(sqrt(n)) rings (near the area: 1.8 m for eight
  // robots at 0.3 m), nearest first, then by angle from the area's heading (counter-clockwise),
  // then by index: one order, whatever the platform's sort.
  struct Candidate {
    Vec2 p;
    double d, angle;
    int index;
  };
  std::vector<Candidate> cand;
  const int kRings = 3 + static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double row = spacing_m * std::sqrt(3.0) / 2;
  for (int j = -kRings; j <= kRings; ++j)
    for (int i = -kRings; i <= kRings; ++i) {
      const Vec2 off{spacing_m * (i + 0.5 * j), row * j};
      const double d = std::hypot(off.x, off.y);
      if (d < 1e-9 || d > kRings * spacing_m + 1e-9) continue;
      double a = std::atan2(off.y, off.x) - area.yaw;
      a = std::fmod(a + 4 * std::numbers::pi, 2 * std::numbers::pi);
      cand.push_back({c + off, d, a, static_cast<int>(cand.size())});
    }
  std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) {
    if (std::abs(a.d - b.d) > 1e-9) return a.d < b.d;
    if (std::abs(a.angle - b.angle) > 1e-9) return a.angle < b.angle;
    return a.index < b.index;
  });
  std::vector<Pose2> out{area};
  for (const Candidate& k : cand) {
    if (static_cast<int>(out.size()) >= n) break;
    if (world::clearance(world, k.p) < clearance_m) continue;
    bool apart = true;
    for (const Pose2& s : out) apart = apart && distance(s.position, k.p) >= spacing_m - 1e-9;
    if (!apart) continue;
    // Reachable from the centre along a straight line with room for the body.
    const int samples = static_cast<int>(std::ceil(k.d / 0.02));
    bool clear = true;
    for (int s = 1; s < samples && clear; ++s)
      clear = world::clearance(world, c + (k.p - c) * (static_cast<double>(s) / samples)) >=
              path_clearance_m;
    if (!clear) continue;
    out.push_back(Pose2(k.p, area.yaw));
  }
  if (static_cast<int>(out.size()) < n)
    throw Error(
        fmt::format("study team: {}: only {} starts {} m apart and {} m clear of obstacles found "
                    "near ({}, {}), "
                    "{} wanted",
                    world_name, out.size(), spacing_m, clearance_m, c.x, c.y, n));
  return out;
}

std::vector<TeamStudyWorld> team_study_worlds(const std::vector<std::string>& only,
                                              const TeamStudyOptions& opt) {
  static const std::vector<std::string> names{"thesis-map1", "thesis-map3", "cave"};
  for (const auto& o : only)
    if (!wanted(names, o))
      throw Error(fmt::format("study team: no world named {} (thesis-map1, thesis-map3, cave){}",
                              quote_text(o), did_you_mean(o, names)));
  std::vector<std::string> pick;
  for (const auto& n : names)
    if (wanted(only, n)) pick.push_back(n);
  std::vector<TeamStudyWorld> out;
  for (const ExploreStudyWorld& w : explore_study_worlds(pick, opt.stage_dir, {})) {
    if (!wanted(pick, w.name)) continue;
    TeamStudyWorld t;
    t.world = w;
    if (w.start_pose) {
      t.area = *w.start_pose;
    } else {
      // Map 1's section1 start lies in a corridor 0.33 m wide (wall(1) at x = -2.13): a team
      // would queue along it. Its room section6 (a start of the world file, 0.6 m clear) holds
      // eight robots around its start; map 3's section1 corner is open enough.
      t.world.start_name = w.name == "thesis-map1" ? "section6" : w.start_name;
      const world::LoadedWorld lw = world::load_world(w.path);
      const world::StartSet* s = lw.world.find_start(t.world.start_name);
      if (!s || s->poses.empty())
        throw Error(w.path, 0,
                    fmt::format("study team: the world has no start {}", t.world.start_name));
      t.area = s->poses.front();
      t.world.source =
          fmt::format("worlds/{}.yaml, team start area: start {}", w.name, t.world.start_name);
    }
    // The thesis maps: the team mission's explore limit (420 s; one ToF robot reaches 90 % of
    // map 1 in 263-399 s, docs/exploration.md); the master dies before three robots' T90 on the
    // mission (50 s). The cave has about nine times map 1's free area.
    t.time_limit_s = w.bitmap ? 900.0 : 420.0;
    t.fail_at_s = w.bitmap ? 120.0 : 25.0;
    if (opt.time_limit_s > 0) t.time_limit_s = opt.time_limit_s;
    if (opt.fail_at_s > 0) t.fail_at_s = opt.fail_at_s;
    out.push_back(t);
  }
  return out;
}

std::vector<TeamStudyCase> team_study_cases(const TeamStudyOptions& opt,
                                            const std::vector<TeamStudyWorld>& worlds) {
  for (const auto& v : opt.variants)
    if (!wanted(team_study_variants(), v))
      throw Error(fmt::format(
          "study team: no variant named {} (lossless, master_killed, loss30, robot_dead){}",
          quote_text(v), did_you_mean(v, team_study_variants())));
  if (opt.seeds < 0 || opt.seeds > 1000)
    throw Error(fmt::format("study team: --seeds {} must be in [1, 1000]", opt.seeds));
  for (int n : opt.robots)
    if (n < 1 || n > 64) throw Error(fmt::format("study team: {} robots: must be in [1, 64]", n));
  for (int n : opt.failure_robots)
    if (n < 2 || n > 64)
      throw Error(fmt::format("study team: failures with {} robots: must be in [2, 64]", n));
  if (opt.time_limit_s < 0 || opt.time_limit_s > 1e6)
    throw Error(
        fmt::format("study team: a time limit of {} s must be in (0, 1e6]", opt.time_limit_s));
  const int seeds = opt.seeds > 0 ? opt.seeds : (opt.full ? 3 : 1);
  std::vector<int> sizes = opt.robots;
  if (sizes.empty()) sizes = opt.full ? std::vector<int>{1, 2, 3, 5, 8} : std::vector<int>{1, 3, 5};
  std::vector<int> failing = opt.failure_robots;
  if (failing.empty()) failing = opt.full ? std::vector<int>{3, 5} : std::vector<int>{3};
  // No failure variant wanted: no failure size (nor its lossless reference) either.
  if (std::none_of(team_study_variants().begin() + 1, team_study_variants().end(),
                   [&](const std::string& v) { return wanted(opt.variants, v); }))
    failing.clear();
  std::vector<int> all = sizes;
  all.insert(all.end(), failing.begin(), failing.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::vector<TeamStudyCase> out;
  for (const TeamStudyWorld& w : worlds)
    for (int n : all)
      for (const std::string& v : team_study_variants()) {
        if (!wanted(opt.variants, v)) continue;
        const bool failure = v != "lossless";
        if (failure && std::find(failing.begin(), failing.end(), n) == failing.end()) continue;
        if ((v == "master_killed" || v == "robot_dead") && !(w.fail_at_s < w.time_limit_s))
          throw Error(fmt::format(
              "study team: {}: the failures at {:g} s come after the time limit {:g} s (--fail-at, "
              "--time-limit)",
              w.world.name, w.fail_at_s, w.time_limit_s));
        for (int s = 1; s <= seeds; ++s)
          out.push_back({w.world.name, n, v, s, w.time_limit_s,
                         v == "master_killed" || v == "robot_dead" ? w.fail_at_s : -1.0});
      }
  return out;
}

TeamStudyResult run_team_study(const TeamStudyOptions& opt) {
  TeamStudyResult res;
  res.options = opt;
  std::vector<std::string> only = opt.worlds;
  if (only.empty() && !opt.full) only.push_back("thesis-map1");
  res.worlds = team_study_worlds(only, opt);
  const auto cases = team_study_cases(opt, res.worlds);
  if (cases.empty()) throw Error("study team: the options select no run");
  const auto world_of = [&](const std::string& name) -> const TeamStudyWorld& {
    return *std::find_if(res.worlds.begin(), res.worlds.end(),
                         [&](const auto& w) { return w.world.name == name; });
  };
  const auto p = find_data_path(kTemplate);
  if (!p)
    throw Error(fmt::format(
        "study team: the team mission's scenario ({}) not found in the current directory, beside "
        "the executable or in their parents",
        kTemplate));
  const std::string templ = fs::absolute(*p).lexically_normal().string();

  // Starts per world, for the largest team (a smaller team takes the first N: robot k stands in
  // the same place whatever the team's size).
  std::map<std::string, std::vector<Pose2>> starts;
  for (const TeamStudyWorld& w : res.worlds) {
    int n_max = 0;
    for (const auto& c : cases)
      if (c.world == w.world.name) n_max = std::max(n_max, c.robots);
    if (n_max == 0) continue;
    world::LoadOptions lo;
    lo.bitmap_width_m = w.world.width_m;
    lo.bitmap_height_m = w.world.height_m;
    lo.bitmap_boundary = w.world.bitmap;
    const world::LoadedWorld lw = world::load_world(w.world.path, lo);
    starts[w.world.name] = team_start_poses(lw.world, w.world.name, w.area, n_max);
  }

  // Every scenario read first, so a bad override or a missing file stops the study before
  // anything runs.
  std::vector<Scenario> scenarios;
  scenarios.reserve(cases.size());
  for (const TeamStudyCase& c : cases) {
    std::vector<std::string> o =
        case_overrides(c, world_of(c.world), starts[c.world], opt.keep_runs);
    o.insert(o.end(), opt.overrides.begin(), opt.overrides.end());
    Scenario s = load_scenario(templ, o);
    if (s.team.protocol != "dsct")
      throw Error(templ, 0, "study team: the runs need team.protocol dsct");
    s.name = case_label(c);
    scenarios.push_back(std::move(s));
  }
  res.heartbeat_timeout_s = scenarios.front().team.dsct.heartbeat_period_s *
                            scenarios.front().team.dsct.missed_heartbeats;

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
        TeamStudyRun& run = res.runs[i];
        run.c = cases[i];
        RunOptions ro;
        ro.stop_when_done = true;
        if (opt.keep_runs)
          ro.out_dir = (fs::path(opt.out_dir) / "runs" / case_label(cases[i])).string();
        const RunResult r = run_scenario(scenarios[i], ro);
        const int n = cases[i].robots;
        if (static_cast<int>(r.maps.size()) != n)
          throw Error(scenarios[i].path, 0, "study team: a robot's map is not an occupancy grid");
        // The merged map (two or more robots) or the one robot's.
        if (r.team_map) {
          run.t50_s = r.team_map->coverage.t50_s();
          run.t90_s = r.team_map->coverage.t90_s();
          run.explored_fraction = r.team_map->score.explored_fraction;
          run.map_accuracy = r.team_map->score.map_accuracy;
          run.overlap_cells = r.team_map->overlap.overlap_cells;
          run.overlap_explored_cells = r.team_map->overlap.explored_cells;
          run.overlap_fraction = r.team_map->overlap.overlap_fraction;
          for (const eval::CoverageRow& row : r.team_map->coverage.rows())
            run.coverage.emplace_back(row.t_s, row.explored_fraction);
        } else {
          const RobotMapResult& m = r.maps.front();
          run.t50_s = m.coverage.t50_s();
          run.t90_s = m.coverage.t90_s();
          run.explored_fraction = m.score.explored_fraction;
          run.map_accuracy = m.score.map_accuracy;
          run.overlap_explored_cells = m.score.explored_cells;
          for (const eval::CoverageRow& row : m.coverage.rows())
            run.coverage.emplace_back(row.t_s, row.explored_fraction);
        }
        if (r.metrics.radio) {
          const auto& by = r.metrics.radio->bytes_sent_by_node;
          for (int j = 0; j < n && j < static_cast<int>(by.size()); ++j) {
            run.bytes_sent += by[j];
            run.bytes_max_robot = std::max<long long>(run.bytes_max_robot, by[j]);
          }
          run.radio_lost = r.metrics.radio->lost;
        }
        run.bytes_per_robot = static_cast<double>(run.bytes_sent) / n;
        for (const eval::RobotMetrics& m : r.metrics.robots) run.collisions += m.collisions;
        // Who is dead at the end (a death without a come-back), from metrics.json `failures`.
        std::vector<std::string> dead;
        if (r.failures) {
          for (const auto& d : (*r.failures)["deaths"]) {
            if (d["back_at_s"].is_null()) dead.push_back(d["robot"].get<std::string>());
            if (!run.time_to_detect_s && d["time_to_detect_s"].is_number())
              run.time_to_detect_s = d["time_to_detect_s"].get<double>();
            if (d.value("was_master", false)) {
              if (d["time_to_elect_s"].is_number())
                run.time_to_elect_s = d["time_to_elect_s"].get<double>();
              if (d["time_to_elect_timeouts"].is_number())
                run.elect_timeouts = d["time_to_elect_timeouts"].get<double>();
              if (d["fused_kept_fraction"].is_number())
                run.kept_fraction = d["fused_kept_fraction"].get<double>();
              run.fused_known_cells = d["fused_known_cells"].get<long long>();
              run.fused_cells_kept = d["fused_cells_kept"].get<long long>();
              if (d["new_master"].is_string()) run.new_master = d["new_master"].get<std::string>();
            }
          }
        }
        std::map<std::string, int> ends;
        for (const RobotMapResult& m : r.maps) {
          const std::string& name = r.metrics.robots[m.robot].name;
          if (std::find(dead.begin(), dead.end(), name) != dead.end()) continue;
          ++run.alive;
          run.ended_explored += m.end_reason == "explored";
          ++ends[m.end_reason];
        }
        for (const auto& [k2, c2] : ends)
          run.ends += (run.ends.empty() ? "" : ", ") + fmt::format("{} {}", k2, c2);
        run.sim_time_s = r.metrics.sim_time_s;
        run.wall_time_s = r.metrics.wall_time_s;
      },
      [&](int k) { return case_label(cases[order[k]]); },
      opt.progress ? std::function<void(const eval::JobProgress&)>(eval::print_progress_bar)
                   : nullptr);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  fs::create_directories(fs::path(opt.out_dir) / "plots");
  const std::string t90_path = (fs::path(opt.out_dir) / "plots" / "t90_vs_robots.png").string();
  const std::string bytes_path = (fs::path(opt.out_dir) / "plots" / "bytes_vs_robots.png").string();
  plot_against_size(res, {"T90 of the merged map against the team size", "T90 (s)", t90_path,
                          [](const Group& g) { return g.t90; }});
  plot_against_size(
      res, {"radio bytes sent per robot against the team size", "bytes sent per robot (kB)",
            bytes_path, [](const Group& g) { return g.bytes / 1000.0; }});
  res.plot_paths = {t90_path, bytes_path};

  res.csv_path = (fs::path(opt.out_dir) / "study.csv").string();
  res.coverage_path = (fs::path(opt.out_dir) / "coverage.csv").string();
  res.markdown_path = (fs::path(opt.out_dir) / "study.md").string();
  write_file_atomic((fs::path(opt.out_dir) / "timing.csv").string(),
                    timing_csv(res.jobs, res.wall_time_s, res.runs,
                               [](const TeamStudyRun& x) { return case_label(x.c); }));
  write_file_atomic(res.coverage_path, team_study_coverage_csv(res));
  write_file_atomic(res.csv_path, team_study_csv(res));
  write_file_atomic(res.markdown_path, team_study_markdown(res));
  return res;
}

std::string team_study_csv(const TeamStudyResult& r) {
  std::string c =
      "world,robots,variant,seed,time_limit_s,fail_at_s,t50_s,t90_s,explored_fraction,"
      "map_accuracy,overlap_cells,overlap_explored_cells,overlap_fraction,bytes_sent,"
      "bytes_per_robot,bytes_max_robot,radio_lost,collisions,alive,ended_explored,"
      "time_to_detect_s,time_to_elect_s,elect_timeouts,fused_known_cells,fused_cells_kept,"
      "kept_fraction,new_master,sim_time_s,ends\n";
  const auto opt4 = [](const std::optional<double>& v) {
    return v ? fmt::format("{:.4f}", *v) : std::string();
  };
  const auto cells = [](long long v) { return v >= 0 ? fmt::format("{}", v) : std::string(); };
  for (const TeamStudyRun& x : r.runs)
    c += fmt::format(
        "{},{},{},{},{:g},{},{},{},{:.4f},{:.4f},{},{},{:.4f},{},{:.1f},{},{},{},{},{},{},{},{},{},"
        "{},{},{},{:.2f},{}\n",
        x.c.world, x.c.robots, x.c.variant, x.c.seed, x.c.time_limit_s,
        x.c.fail_at_s >= 0 ? fmt::format("{:g}", x.c.fail_at_s) : std::string(), opt_s(x.t50_s),
        opt_s(x.t90_s), x.explored_fraction, x.map_accuracy, x.overlap_cells,
        x.overlap_explored_cells, x.overlap_fraction, x.bytes_sent, x.bytes_per_robot,
        x.bytes_max_robot, x.radio_lost, x.collisions, x.alive, x.ended_explored,
        opt4(x.time_to_detect_s), opt4(x.time_to_elect_s), opt4(x.elect_timeouts),
        cells(x.fused_known_cells), cells(x.fused_cells_kept), opt4(x.kept_fraction), x.new_master,
        x.sim_time_s, csv_quote(x.ends));
  return c;
}

std::string team_study_coverage_csv(const TeamStudyResult& r) {
  std::string c = "world,robots,variant,seed,t_s,explored_fraction\n";
  for (const TeamStudyRun& x : r.runs)
    for (const auto& [t, f] : x.coverage)
      c += fmt::format("{},{},{},{},{:.3f},{:.4f}\n", x.c.world, x.c.robots, x.c.variant, x.c.seed,
                       t, f);
  return c;
}

std::string team_study_markdown(const TeamStudyResult& r) {
  const auto groups = groups_of(r);
  std::string m = "# Team study: DSCT teams of 1 to 8 robots exploring together\n\n";
  double sim = 0;
  int seeds = 0;
  for (const auto& x : r.runs) {
    sim += x.sim_time_s;
    seeds = std::max(seeds, x.c.seed);
  }
  m += fmt::format(
      "{} runs ({} seed{} each), {:.0f} simulated minutes. `swarmmap study team{}`; the wall time "
      "is printed by the command and kept in timing.csv, not here, so that these files are the "
      "same for any --jobs.\n\n",
      r.runs.size(), seeds, seeds == 1 ? "" : "s", sim / 60, r.options.full ? " --full" : "");
  m += fmt::format(
      "Every run is the team mission's scenario (`{}`: {} robots with the ToF ring and the "
      "profile's motion model, the EKF, 2.5 cm occupancy grids, frontier exploration on the "
      "robot's view of the fused map, `team.protocol: dsct`, heartbeat timeout {:g} s) with one "
      "explore phase: the run ends when every robot's exploration has ended or at the time limit. "
      "Robot 0 starts at the world's start, the others on a 0.3 m hexagonal lattice around it "
      "(nearest first, at least 0.15 m from any obstacle, reachable in a straight line). Scored "
      "every second against the truth (docs/metrics.md): the merged map is the robots' own grids "
      "summed in the world frame (one robot: its own map); overlap is the share of the merged "
      "map's explored cells that two or more robots' own grids explored; bytes are the radio "
      "payload every robot sent (heartbeats, membership, map deltas and acks).\n\n",
      kTemplate, kProfile, r.heartbeat_timeout_s);
  m += "Variants: `lossless` (the radio reaches everywhere, no loss); `master_killed` (the robot "
       "that is master at the failure time dies: stops moving and talking); `loss30` "
       "(`team.radio.loss_probability: 0.3` for the whole run); `robot_dead` (the last robot "
       "dies at the failure time).\n\nWorlds:\n\n";
  for (const auto& w : r.worlds)
    m += fmt::format("- **{}**: {}; time limit {:g} s, failures at {:g} s\n", w.world.name,
                     w.world.source, w.time_limit_s, w.fail_at_s);

  m += "\n## Targets (issue 12)\n\nMedians over seeds unless stated; the failure targets take the "
       "worst seed. A team that did not reach 90 % has no T90: a target on it is not met; when "
       "one robot did not reach 90 % within the limit, the ratio is bounded by T90(N) / limit.\n\n"
       "| world | target | figure | verdict |\n|---|---|---|---|\n";
  int met = 0, total = 0;
  for (const Verdict& v : verdicts(r)) {
    m += fmt::format("| {} | {} | {} | {} |\n", v.world, v.target, v.figure, v.verdict);
    ++total;
    met += v.verdict == "met";
  }
  m += fmt::format("\n{} of {} targets met.\n", met, total);

  m += "\n## Per cell (medians over seeds)\n\n"
       "| world | robots | variant | runs | T50 s | T90 s (reached) | explored | overlap | bytes "
       "per robot | map accuracy | collisions | ends |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Group& g : groups)
    m += fmt::format(
        "| {} | {} | {} | {} | {} | {} ({} of {}) | {:.3f} | {:.1f} % | {:.1f} kB | {:.3f} | {:g} "
        "| {} |\n",
        g.world, g.robots, g.variant, g.runs.size(), time_text(g.t50), time_text(g.t90),
        g.reached90, g.runs.size(), g.explored, 100 * g.overlap, g.bytes / 1000, g.accuracy,
        g.collisions, g.ends);

  m += "\n## Failures (every run)\n\n"
       "| world | robots | variant | seed | at s | detected after s | new master | elected after "
       "s (timeouts) | fused cells kept |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const TeamStudyRun& x : r.runs) {
    if (x.c.variant != "master_killed" && x.c.variant != "robot_dead") continue;
    m += fmt::format("| {} | {} | {} | {} | {:g} | {} | {} | {} | {} |\n", x.c.world, x.c.robots,
                     x.c.variant, x.c.seed, x.c.fail_at_s,
                     x.time_to_detect_s ? fmt::format("{:.2f}", *x.time_to_detect_s) : "-",
                     x.new_master.empty() ? "-" : x.new_master,
                     x.time_to_elect_s
                         ? fmt::format("{:.2f} ({:.2f})", *x.time_to_elect_s, *x.elect_timeouts)
                         : "-",
                     x.kept_fraction ? fmt::format("{} of {} ({:.2f} %)", x.fused_cells_kept,
                                                   x.fused_known_cells, 100 * *x.kept_fraction)
                                     : "-");
  }

  m += "\n## Every run\n\n"
       "| world | robots | variant | seed | T50 s | T90 s | explored | overlap | bytes per robot | "
       "lost | map accuracy | collisions | ends (alive robots) | sim s |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TeamStudyRun& x : r.runs)
    m += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {:.3f} | {:.1f} % | {:.1f} kB | {} | {:.3f} | {} | {} | "
        "{:.0f} |\n",
        x.c.world, x.c.robots, x.c.variant, x.c.seed,
        x.t50_s ? fmt::format("{:.0f}", *x.t50_s) : "-",
        x.t90_s ? fmt::format("{:.0f}", *x.t90_s) : "-", x.explored_fraction,
        100 * x.overlap_fraction, x.bytes_per_robot / 1000, x.radio_lost, x.map_accuracy,
        x.collisions, x.ends, x.sim_time_s);
  m += "\nPlots: `plots/t90_vs_robots.png` (median T90 of the merged map against the team size), "
       "`plots/bytes_vs_robots.png` (median bytes sent per robot). Files: study.csv (every run), "
       "coverage.csv (every run's merged explored fraction over time), timing.csv (wall times: "
       "the only file that changes between studies of the same options).\n";
  return m;
}

}  // namespace swarmmap::runner
