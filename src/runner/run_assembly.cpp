#include "runner/run_assembly.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "sim/static_geometry.hpp"

namespace swarmmap::runner {

namespace {

Pose2 start_pose(const Scenario& s, const ScenarioRobot& r, const world::World& w) {
  if (r.start_pose) return *r.start_pose;
  const world::StartSet* set = w.find_start(r.start);
  if (!set) {
    std::vector<std::string> list;
    for (const auto& st : w.starts) list.push_back(st.name);
    const std::string names = fmt::format("{}", fmt::join(list, ", "));
    throw Error(s.path, r.start_line,
                fmt::format("robot '{}': world '{}' has no start '{}' (it has: {})", r.name,
                            s.world, r.start, names.empty() ? "none" : names));
  }
  if (r.start_index >= static_cast<int>(set->poses.size()))
    throw Error(s.path, r.start_line,
                fmt::format("robot '{}': start '{}' has {} poses, start_index {} is out of range",
                            r.name, r.start, set->poses.size(), r.start_index));
  return set->poses[r.start_index];
}

// behaviour.goal against the world: `start`, a goal of the world, or a disc given in metres.
ResolvedGoal resolve_goal(const Scenario& s, const world::World& w) {
  const agent::GoalSpec& g = s.behaviour.goal;
  ResolvedGoal r;
  if (g.center) {
    r.center = *g.center;
    r.radius_m = g.radius_m.value_or(0.2);
    return r;
  }
  if (g.name == "start") {
    r.at_start = true;
    r.radius_m = g.radius_m.value_or(0.2);
    return r;
  }
  const world::Goal* found = w.find_goal(g.name);
  if (!found) {
    std::vector<std::string> list;
    for (const auto& x : w.goals) list.push_back(x.name);
    throw Error(s.path, g.line,
                fmt::format("behaviour.goal: world '{}' has no goal '{}' (it has: {}; or use "
                            "`start` or {{center: [x, y], radius: r}})",
                            s.world, g.name,
                            list.empty() ? "none" : fmt::format("{}", fmt::join(list, ", "))));
  }
  r.center = found->center;
  r.radius_m = g.radius_m.value_or(found->radius);
  return r;
}

// The goal disc must lie in the world and hold a place a robot's body fits: refused otherwise,
// at the goal's line (behaviour.goal), before the run starts rather than after a time-out.
// "In the world": it overlaps the arena's inside, else the grid's picture, else the box around
// the obstacles and the robots' starts. "Reachable": some point of the disc (sampled on rings
// closer than the smallest body radius) lets a body of that radius overlap no obstacle.
void check_goal(const Scenario& s, const world::World& w, const ResolvedGoal& goal,
                const std::vector<Pose2>& starts) {
  if (goal.at_start) return;
  const agent::GoalSpec& g = s.behaviour.goal;
  const std::string what = g.center
                               ? fmt::format("behaviour.goal {{center: [{}, {}], radius: {}}}",
                                             goal.center.x, goal.center.y, goal.radius_m)
                               : fmt::format(
                                     "behaviour.goal '{}' (world '{}', centre ({}, "
                                     "{}), radius {} m)",
                                     g.name, w.name, goal.center.x, goal.center.y, goal.radius_m);
  const sim::StaticGeometry geometry(w);
  world::Bounds in;
  const char* inside = "";
  if (w.arena) {
    in = w.arena->inner();
    inside = "the arena";
  } else if (w.source_grid) {
    const auto& sg = *w.source_grid;
    in = {sg.origin, sg.origin + Vec2{sg.occupied.width() * sg.resolution_m,
                                      sg.occupied.height() * sg.resolution_m}};
    inside = "the map";
  } else {
    bool first = true;
    auto add = [&](Vec2 p) {
      if (first) in = {p, p};
      in.min = {std::min(in.min.x, p.x), std::min(in.min.y, p.y)};
      in.max = {std::max(in.max.x, p.x), std::max(in.max.y, p.y)};
      first = false;
    };
    for (const auto& sg : geometry.segments()) {
      add(sg.a);
      add(sg.b);
    }
    for (const auto& k : geometry.circles()) {
      add(k.center - Vec2{k.radius, k.radius});
      add(k.center + Vec2{k.radius, k.radius});
    }
    for (const Pose2& p : starts) add(p.position);
    if (first) return;  // nothing in the world to be outside of
    inside = "the box around the world's obstacles and starts";
  }
  const Vec2 c = goal.center;
  const double dx = std::max({in.min.x - c.x, 0.0, c.x - in.max.x});
  const double dy = std::max({in.min.y - c.y, 0.0, c.y - in.max.y});
  const double gap = std::hypot(dx, dy);
  if (gap >= goal.radius_m)
    throw Error(
        s.path, g.line,
        fmt::format("{} lies outside the world: {:.3f} m beyond {} [{}, {}] x [{}, {}]", what,
                    gap - goal.radius_m, inside, in.min.x, in.max.x, in.min.y, in.max.y));
  double body = std::numeric_limits<double>::infinity();
  for (const ScenarioRobot& r : s.robots) body = std::min(body, r.loaded.description.body_radius_m);
  const double step = std::max(body, goal.radius_m / 64);
  const int rings = static_cast<int>(std::ceil(goal.radius_m / step));
  for (int k = 0; k <= rings; ++k) {
    const double rho = goal.radius_m * k / std::max(rings, 1);
    const int n =
        k == 0 ? 1 : std::max(6, static_cast<int>(std::ceil(2 * std::numbers::pi * rho / step)));
    for (int j = 0; j < n; ++j) {
      const double a = 2 * std::numbers::pi * j / n;
      const Vec2 p = c + Vec2{rho * std::cos(a), rho * std::sin(a)};
      if (in.contains(p) && !geometry.overlapping_obstacle(p, body)) return;
    }
  }
  const auto o = geometry.overlapping_obstacle(c, 0.0);
  throw Error(
      s.path, g.line,
      fmt::format("{} cannot be reached: no place in it where a body of radius {} m "
                  "overlaps no obstacle{}",
                  what, body,
                  o ? fmt::format(" (its centre is inside '{}')", geometry.obstacles()[*o].name)
                    : std::string()));
}

}  // namespace

RunAssembly::RunAssembly(world::LoadedWorld world, const Scenario& s)
    : loaded(std::move(world)), sim(loaded.world, {s.dt_s, s.seed}) {}

std::unique_ptr<RunAssembly> assemble_run(const Scenario& s, world::LoadedWorld loaded) {
  auto a = std::make_unique<RunAssembly>(std::move(loaded), s);
  const world::World& w = a->world();
  std::vector<Pose2> starts;
  for (const ScenarioRobot& r : s.robots) {
    Pose2 p = start_pose(s, r, w);
    if (s.start_noise.position_m > 0 || s.start_noise.yaw_rad > 0) {
      Rng rng = Rng::stream(s.seed, "start/" + r.name);
      auto draw = [&](double sigma) { return std::clamp(rng.normal(), -2.0, 2.0) * sigma; };
      const double dx = draw(s.start_noise.position_m), dy = draw(s.start_noise.position_m);
      p = Pose2(p.x() + dx, p.y() + dy, p.yaw + draw(s.start_noise.yaw_rad));
    }
    // Two starts too close: the line of this robot's start, and the other robot by name.
    for (std::size_t j = 0; j < starts.size(); ++j) {
      const ScenarioRobot& o = s.robots[j];
      const double need = r.loaded.description.body_radius_m + o.loaded.description.body_radius_m;
      const double apart = distance(p.position, starts[j].position);
      if (apart < need)
        throw Error(s.path, r.start_line,
                    fmt::format("robot '{}': start ({}, {}) overlaps robot '{}' (start at line {}):"
                                " centres {:.3f} m apart, the two bodies need {:.3f} m",
                                r.name, p.x(), p.y(), o.name, o.start_line, apart, need));
    }
    starts.push_back(p);
    try {
      a->sim.add_robot(r.loaded.description, p);
    } catch (const Error& e) {
      throw Error(s.path, r.start_line, "robot '" + r.name + "': " + e.message());
    }
    a->names.push_back(r.name);
  }
  const int n = a->robots();
  for (int i = 0; i < n; ++i) {
    // The thesis's offset: the GPS reading before the robot moves (the true start without GPS).
    const auto g = a->sim.gps(i);
    a->offsets.push_back(g ? *g : a->sim.true_pose(i).position);
  }
  a->team = agent::Mission(s.behaviour.mission).has(agent::MissionPhase::Share);
  a->fusion_id = a->team ? n : -1;
  a->goal = resolve_goal(s, w);
  check_goal(s, w, a->goal, starts);
  for (int i = 0; i < n; ++i) {
    agent::AgentDeployment d;
    d.node_id = i;
    d.fusion_node = a->fusion_id;
    d.start_offset_m = a->offsets[i];
    d.goal_world = a->goal.at_start ? a->offsets[i] : a->goal.center;
    d.goal_radius_m = a->goal.radius_m;
    d.use_team_goal = !a->goal.at_start;
    a->agents.push_back(std::make_unique<agent::Agent>(s.robots[i].loaded.description, s.behaviour,
                                                       Rng::stream(s.seed, "agent/" + a->names[i]),
                                                       d));
  }
  return a;
}

}  // namespace swarmmap::runner
