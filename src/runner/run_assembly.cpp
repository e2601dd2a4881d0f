#include "runner/run_assembly.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "core/error.hpp"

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

}  // namespace

RunAssembly::RunAssembly(world::LoadedWorld world, const Scenario& s)
    : loaded(std::move(world)), sim(loaded.world, {s.dt_s, s.seed}) {}

std::unique_ptr<RunAssembly> assemble_run(const Scenario& s, world::LoadedWorld loaded) {
  auto a = std::make_unique<RunAssembly>(std::move(loaded), s);
  const world::World& w = a->world();
  for (const ScenarioRobot& r : s.robots) {
    Pose2 p = start_pose(s, r, w);
    if (s.start_noise.position_m > 0 || s.start_noise.yaw_rad > 0) {
      Rng rng = Rng::stream(s.seed, "start/" + r.name);
      auto draw = [&](double sigma) { return std::clamp(rng.normal(), -2.0, 2.0) * sigma; };
      const double dx = draw(s.start_noise.position_m), dy = draw(s.start_noise.position_m);
      p = Pose2(p.x() + dx, p.y() + dy, p.yaw + draw(s.start_noise.yaw_rad));
    }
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
