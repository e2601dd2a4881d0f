#include "runner/run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "agent/agent.hpp"
#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "eval/recorder.hpp"
#include "mapping/workspace_csv.hpp"
#include "runner/navigation_tracker.hpp"
#include "runner/run_report.hpp"
#include "runner/viewer_recording.hpp"
#include "sim/simulator.hpp"
#include "team/fusion_centre.hpp"
#include "world/load_world.hpp"
#include "world/ros_map_writer.hpp"

namespace swarmmap::runner {

namespace fs = std::filesystem;

namespace {

const char* contact_name(sim::ContactKind k) {
  switch (k) {
    case sim::ContactKind::Wall:
      return "wall";
    case sim::ContactKind::Box:
      return "box";
    case sim::ContactKind::Obstacle:
      return "obstacle";
    case sim::ContactKind::Robot:
      return "robot";
  }
  return "?";
}

// A text file written line by line and flushed often, so an interrupted run leaves whole lines.
class LineFile {
 public:
  explicit LineFile(const std::string& path) {
    if (path.empty()) return;
    f_ = std::fopen(path.c_str(), "w");
    if (!f_) throw Error(path, 0, "cannot write");
  }
  ~LineFile() {
    if (f_) std::fclose(f_);
  }
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;
  void line(const std::string& s) {
    if (!f_) return;
    std::fputs(s.c_str(), f_);
    std::fputc('\n', f_);
  }
  void flush() {
    if (f_) std::fflush(f_);
  }

 private:
  std::FILE* f_ = nullptr;
};

Pose2 start_pose(const Scenario& s, const ScenarioRobot& r, const world::World& w) {
  if (r.start_pose) return *r.start_pose;
  const world::StartSet* set = w.find_start(r.start);
  if (!set) {
    std::vector<std::string> list;
    for (const auto& st : w.starts) list.push_back(st.name);
    const std::string names = fmt::format("{}", fmt::join(list, ", "));
    throw Error(s.path, 0,
                fmt::format("robot '{}': world '{}' has no start '{}' (it has: {})", r.name,
                            s.world, r.start, names.empty() ? "none" : names));
  }
  if (r.start_index >= static_cast<int>(set->poses.size()))
    throw Error(s.path, 0,
                fmt::format("robot '{}': start '{}' has {} poses, start_index {} is out of range",
                            r.name, r.start, set->poses.size(), r.start_index));
  return set->poses[r.start_index];
}

// The events.jsonl `kind` of a brain event (Node events are recorded as nodes).
const char* event_kind(agent::AgentEventKind k) {
  switch (k) {
    case agent::AgentEventKind::Node:
      return "node";
    case agent::AgentEventKind::EmergencyBrake:
      return "emergency_brake";
    case agent::AgentEventKind::MissionPhase:
      return "mission_phase";
    case agent::AgentEventKind::Route:
      return "route";
    case agent::AgentEventKind::Navigation:
      return "navigation_end";
    case agent::AgentEventKind::Share:
      return "share";
  }
  return "?";
}

struct ResolvedGoal {
  bool at_start = false;  ///< each robot's own start
  Vec2 center;            ///< world frame (m), when not at_start
  double radius_m = 0.2;
};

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

// Fixed, 6 decimals (micrometres, microseconds): the CSV number format. std::to_chars is
// several times cheaper than fmt here, and trajectory.csv is written all through a run.
void append_num(std::string& out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  out.append(buf, r.ptr);
}
// Obstacle points (world frame) as a ROS map over the world's bounds: a cell holding a point is
// occupied, every other cell unknown (these maps record obstacles only; free space is not
// estimated yet).
void write_point_map(const std::string& yaml_path, const std::vector<Vec2>& points,
                     const world::World& w, double cell_m) {
  const world::Bounds b = w.bounds();
  const int gw = std::max(1, static_cast<int>(std::ceil((b.max.x - b.min.x) / cell_m)));
  const int gh = std::max(1, static_cast<int>(std::ceil((b.max.y - b.min.y) / cell_m)));
  Grid<world::MapCell> g(gw, gh, world::MapCell::Unknown);
  for (const Vec2& p : points) {
    const int x = static_cast<int>(std::floor((p.x - b.min.x) / cell_m));
    const int y = static_cast<int>(std::floor((p.y - b.min.y) / cell_m));
    if (x >= 0 && y >= 0 && x < gw && y < gh) g(x, y) = world::MapCell::Occupied;
  }
  world::write_ros_map(yaml_path, g, cell_m, b.min);
}

std::string num(double v) {
  std::string s;
  append_num(s, v);
  return s;
}

// "x_m,y_m" then one line per point.
std::string points_csv(const std::vector<Vec2>& points) {
  std::string csv = "x_m,y_m\n";
  for (const Vec2& p : points) {
    append_num(csv, p.x);
    csv += ',';
    append_num(csv, p.y);
    csv += '\n';
  }
  return csv;
}

}  // namespace

RunResult run_scenario(const Scenario& s, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  const world::LoadedWorld loaded = world::load_world(s.world);
  const world::World& w = loaded.world;

  const bool write = !opt.out_dir.empty();
  if (write) {
    std::error_code ec;
    fs::create_directories(opt.out_dir, ec);
    if (ec) throw Error(opt.out_dir, 0, "cannot create the run directory: " + ec.message());
    write_file_atomic((fs::path(opt.out_dir) / "scenario.resolved.yaml").string(),
                      to_yaml_text(resolved_yaml(s)));
  }
  auto out = [&](const std::string& f) {
    return write ? (fs::path(opt.out_dir) / f).string() : std::string();
  };

  sim::Simulator sim(w, {s.dt_s, s.seed});
  std::vector<std::string> names;
  for (const ScenarioRobot& r : s.robots) {
    Pose2 p = start_pose(s, r, w);
    if (s.start_noise.position_m > 0 || s.start_noise.yaw_rad > 0) {
      Rng rng = Rng::stream(s.seed, "start/" + r.name);
      auto draw = [&](double sigma) { return std::clamp(rng.normal(), -2.0, 2.0) * sigma; };
      const double dx = draw(s.start_noise.position_m), dy = draw(s.start_noise.position_m);
      p = Pose2(p.x() + dx, p.y() + dy, p.yaw + draw(s.start_noise.yaw_rad));
    }
    try {
      sim.add_robot(r.loaded.description, p);
    } catch (const Error& e) {
      throw Error(s.path, 0, "robot '" + r.name + "': " + e.message());
    }
    names.push_back(r.name);
  }
  eval::Recorder rec(w, names,
                     {s.outputs.trajectory_every_steps, s.outputs.collision_episode_gap_s});
  const int n = static_cast<int>(names.size());
  std::vector<Vec2> offsets;
  for (int i = 0; i < n; ++i) {
    // The thesis's offset: the GPS reading before the robot moves (the true start without GPS).
    const auto g = sim.gps(i);
    offsets.push_back(g ? *g : sim.true_pose(i).position);
    rec.set_start_offset(i, offsets.back());
  }

  // The team: a fusion node (address n, after the robots) when the mission shares maps, and the
  // radio every message travels through.
  const agent::Mission mission_spec(s.behaviour.mission);
  const bool team = mission_spec.has(agent::MissionPhase::Share);
  const int fusion_id = team ? n : -1;
  const ResolvedGoal goal = resolve_goal(s, w);
  std::optional<team::FusionCentre> fusion;
  if (team) {
    team::FusionCentreConfig fc;
    fc.expected_robots = n;
    fc.merge_cell_m = s.team.merge_cell_m;
    fc.deadline_s = s.team.deadline_s;
    // The centre sends the mission goal with the merged map, as the thesis's supervisor sent
    // the checkpoint. With `goal: start` every robot goes back to its own start instead, so the
    // robots ignore the message's goal (use_team_goal below).
    fc.goal = {goal.center, goal.radius_m};
    fusion.emplace(fusion_id, fc);
  }
  const Vec2 fusion_pos = s.team.fusion_position.value_or((w.bounds().min + w.bounds().max) * 0.5);
  sim::RadioMedium radio(s.team.radio, Rng::stream(s.seed, "radio"));

  std::vector<std::unique_ptr<agent::Agent>> agents;
  std::vector<NavigationTracker> trackers;
  for (int i = 0; i < n; ++i) {
    agent::AgentDeployment d;
    d.node_id = i;
    d.fusion_node = fusion_id;
    d.start_offset_m = offsets[i];
    d.goal_world = goal.at_start ? offsets[i] : goal.center;
    d.goal_radius_m = goal.radius_m;
    d.use_team_goal = !goal.at_start;
    agents.push_back(std::make_unique<agent::Agent>(s.robots[i].loaded.description, s.behaviour,
                                                    Rng::stream(s.seed, "agent/" + names[i]), d));
    trackers.emplace_back(offsets[i]);
  }

  LineFile traj(out("trajectory.csv"));
  LineFile events(out("events.jsonl"));
  ViewerRecording viewer_rec(out("viewer.jsonl"), names, offsets, s.dt_s);
  traj.line("t_s,robot,true_x_m,true_y_m,true_yaw_rad,est_x_m,est_y_m,est_yaw_rad,gps_x_m,gps_y_m");
  std::size_t traj_written = 0;
  std::string line;
  auto drain = [&] {
    const auto& t = rec.trajectory();
    for (; traj_written < t.size(); ++traj_written) {
      const eval::TrajectorySample& x = t[traj_written];
      line.clear();
      append_num(line, x.time_s);
      line += ',';
      line += names[x.robot];
      for (double v : {x.truth.x(), x.truth.y(), x.truth.yaw, x.estimate.x(), x.estimate.y(),
                       x.estimate.yaw}) {
        line += ',';
        append_num(line, v);
      }
      line += ',';
      if (x.gps) append_num(line, x.gps->x);
      line += ',';
      if (x.gps) append_num(line, x.gps->y);
      traj.line(line);
    }
    for (const eval::RecordedEvent& e : rec.take_new_events()) {
      const nlohmann::json j{{"t_s", e.time_s},    {"robot", names[e.robot]}, {"kind", e.kind},
                             {"detail", e.detail}, {"x_m", e.where.x},        {"y_m", e.where.y}};
      events.line(j.dump());
    }
  };

  const auto steps = static_cast<std::int64_t>(std::llround(s.duration_s / s.dt_s));
  const std::int64_t report_every = std::max<std::int64_t>(1, steps / 200);
  std::vector<agent::Inbox> inboxes(static_cast<std::size_t>(n + (team ? 1 : 0)));
  std::vector<Vec2> node_positions(inboxes.size());
  agent::Outbox outbox;
  // A mission that plans ends the run when every robot is done (duration_s is then a limit);
  // an exploring run lasts its duration, as the thesis's timed runs did.
  const bool stop_when_done =
      mission_spec.has(agent::MissionPhase::Plan) || mission_spec.has(agent::MissionPhase::Follow);
  std::int64_t steps_run = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    if (stop_when_done && std::all_of(agents.begin(), agents.end(), [](const auto& a) {
          return a->phase() == agent::MissionPhase::Done;
        }))
      break;
    steps_run = k + 1;
    const double t = sim.time_s();
    // Messages due now reach their receivers (true positions: the radio is physics).
    for (int i = 0; i < n; ++i) node_positions[i] = sim.true_pose(i).position;
    if (team) node_positions[n] = fusion_pos;
    for (auto& in : inboxes) in.clear();
    radio.deliver(t, node_positions, inboxes);
    for (int i = 0; i < n; ++i) {
      agent::Agent& a = *agents[i];
      outbox.clear();
      const WheelCommand cmd = a.step(sim.frame(i), inboxes[i], outbox);
      for (const Message& m : outbox) radio.send(m, node_positions[i], t);
      sim.set_command(i, cmd);
      const Pose2 truth = sim.true_pose(i);
      const auto gps = sim.gps(i);
      rec.record_step(i, k, t, truth, a.estimate(), gps);
      trackers[i].observe(a, truth);
      for (const agent::AgentEvent& e : a.events()) {
        if (e.kind == agent::AgentEventKind::Node)
          rec.record_node(i, t, e.node, truth, e.estimate, gps,
                          fmt::format("turn {} deg ({}) ds_cm [{:.1f}]", 45 * e.turn_steps_45,
                                      e.detail, fmt::join(e.readings_cm, ", ")));
        else
          rec.record_event(i, t, event_kind(e.kind), e.detail, truth.position);
      }
    }
    if (fusion) {
      const bool was = fusion->answered();
      for (const Message& m : fusion->step(t, inboxes[n])) radio.send(m, fusion_pos, t);
      if (!was && fusion->answered())
        for (int i = 0; i < n; ++i)
          rec.record_event(
              i, t, "fusion",
              fmt::format("merged {} points from {} robots", fusion->merged().points.size(),
                          fusion->merged().contributors),
              fusion_pos);
    }
    viewer_rec.step(k, t, sim, agents);
    sim.step();
    for (const sim::CollisionEvent& c : sim.collisions_this_step()) {
      rec.record_collision(c.robot, c.time_s, contact_name(c.kind), c.point);
      trackers[c.robot].contact(*agents[c.robot], c.kind);
    }
    if (k % report_every == 0) {
      drain();
      if (k % (report_every * 20) == 0) {
        traj.flush();
        events.flush();
      }
      if (opt.progress) opt.progress(static_cast<double>(k) / steps);
    }
  }
  drain();
  traj.flush();
  events.flush();
  viewer_rec.finish(sim.time_s(), agents);

  RunResult result;
  result.steps = steps_run;
  result.state_hash = sim.state_hash();
  result.metrics = rec.metrics(sim.time_s());
  for (int i = 0; i < n; ++i)
    result.metrics.robots[i].navigation = trackers[i].finish(*agents[i], sim.true_pose(i));
  if (team) {
    const sim::RadioStats& r = radio.stats();
    result.metrics.radio = eval::RadioMetrics{r.sent, r.delivered, r.lost, r.out_of_range};
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.metrics.wall_time_s = wall;
  result.metrics.real_time_factor = wall > 0 ? result.metrics.sim_time_s / wall : 0.0;

  if (write) {
    std::vector<std::vector<Vec2>> points_world;       // each robot's obstacle points, world frame
    std::vector<mapping::WorkspaceMatrix> workspaces;  // the thesis matrix of each robot's points
    for (int i = 0; i < n; ++i) {
      points_world.push_back(trackers[i].to_world(agents[i]->obstacle_points()));
      workspaces.push_back(agents[i]->workspace());
    }
    for (int i = 0; i < n; ++i) {
      const eval::RobotMetrics& m = result.metrics.robots[i];
      if (s.outputs.node_series) {
        std::string csv =
            "node,t_s,est_arena_x_m,est_arena_y_m,ref_arena_x_m,ref_arena_y_m,thesis_error_pct,"
            "position_error_m,travelled_m,drift_pct\n";
        for (const eval::NodeMetrics& nd : m.node_series)
          csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", nd.node, num(nd.time_s),
                             num(nd.estimate_arena.x), num(nd.estimate_arena.y),
                             num(nd.reference_arena.x), num(nd.reference_arena.y),
                             nd.thesis_error_pct ? num(*nd.thesis_error_pct) : "",
                             num(nd.position_error_m), num(nd.travelled_m), num(nd.drift_pct));
        write_file_atomic(out("nodes_" + names[i] + ".csv"), csv);
      }
      if (s.outputs.workspace) {
        // Points in the world frame (brain frame + start offset), for plots against the map.
        write_file_atomic(out("points_" + names[i] + ".csv"), points_csv(points_world[i]));
        mapping::write_workspace_csv(out("workspace_" + names[i] + ".csv"), workspaces[i].cells);
      }
    }
    // Routes (world frame): the first planned, and the one followed at the end.
    for (int i = 0; i < n; ++i) {
      const agent::Agent& a = *agents[i];
      if (!a.navigation().planned) continue;
      std::string csv = "route,x_m,y_m\n";
      for (const Vec2& p : trackers[i].to_world(a.first_route().waypoints))
        csv += fmt::format("first,{},{}\n", num(p.x), num(p.y));
      for (const Vec2& p : trackers[i].to_world(a.route()))
        csv += fmt::format("last,{},{}\n", num(p.x), num(p.y));
      write_file_atomic(out("route_" + names[i] + ".csv"), csv);
    }
    if (s.outputs.maps) {
      for (int i = 0; i < n; ++i)
        write_point_map(out("map_" + names[i] + ".yaml"), points_world[i], w, s.outputs.map_cell_m);
      if (fusion && fusion->answered())
        write_point_map(out("map_team.yaml"), fusion->merged().points, w, s.outputs.map_cell_m);
    }
    if (fusion && fusion->answered())
      write_file_atomic(out("merged_points.csv"), points_csv(fusion->merged().points));
    write_file_atomic(out("metrics.json"), to_json(result.metrics).dump(2) + "\n");
    if (s.outputs.plots || s.outputs.report) {
      std::vector<RobotRunArtifacts> art;
      for (int i = 0; i < n; ++i) {
        const agent::Agent& ag = *agents[i];
        RobotRunArtifacts a;
        a.name = names[i];
        a.points_world = std::move(points_world[i]);
        a.workspace = std::move(workspaces[i]);
        if (ag.navigation().planned) {
          a.navigation = report::RobotNavigationView{
              names[i],
              trackers[i].to_world(ag.first_route().waypoints),
              trackers[i].to_world(ag.route()),
              trackers[i].driven(),
              result.metrics.robots[i].navigation &&
                  result.metrics.robots[i].navigation->goal_reached,
              result.metrics.robots[i].navigation ? result.metrics.robots[i].navigation->end_reason
                                                  : ""};
          a.navigation_map_world = trackers[i].to_world(ag.navigation_points());
          a.goal = {ag.goal() + offsets[i], ag.goal_radius_m()};
        }
        art.push_back(std::move(a));
      }
      std::optional<TeamRunArtifacts> team_art;
      if (fusion && fusion->answered())
        team_art = TeamRunArtifacts{fusion->merged().points,
                                    {fusion->merged().goal.center, fusion->merged().goal.radius_m}};
      write_run_report(opt.out_dir, s, w, rec, result.metrics, art, team_art);
    }
  }
  return result;
}

}  // namespace swarmmap::runner
