#include "runner/run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "agent/agent.hpp"
#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "eval/recorder.hpp"
#include "mapping/workspace_csv.hpp"
#include "sim/simulator.hpp"
#include "world/load_world.hpp"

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

std::string num(double v) {
  return fmt::format("{:.6f}", v);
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
  std::vector<std::unique_ptr<agent::Agent>> agents;
  std::vector<std::string> names;
  for (const ScenarioRobot& r : s.robots) {
    const Pose2 p = start_pose(s, r, w);
    try {
      sim.add_robot(r.loaded.description, p);
    } catch (const Error& e) {
      throw Error(s.path, 0, "robot '" + r.name + "': " + e.message());
    }
    agents.push_back(std::make_unique<agent::Agent>(r.loaded.description, s.behaviour,
                                                    Rng::stream(s.seed, "agent/" + r.name)));
    names.push_back(r.name);
  }
  eval::Recorder rec(w, names,
                     {s.outputs.trajectory_every_steps, s.outputs.collision_episode_gap_s});
  const int n = static_cast<int>(agents.size());
  std::vector<Vec2> offsets;
  for (int i = 0; i < n; ++i) {
    // The thesis's offset: the GPS reading before the robot moves (the true start without GPS).
    const auto g = sim.gps(i);
    offsets.push_back(g ? *g : sim.true_pose(i).position);
    rec.set_start_offset(i, offsets.back());
  }

  LineFile traj(out("trajectory.csv"));
  LineFile events(out("events.jsonl"));
  traj.line("t_s,robot,true_x_m,true_y_m,true_yaw_rad,est_x_m,est_y_m,est_yaw_rad,gps_x_m,gps_y_m");
  std::size_t traj_written = 0;
  auto drain = [&] {
    const auto& t = rec.trajectory();
    for (; traj_written < t.size(); ++traj_written) {
      const eval::TrajectorySample& x = t[traj_written];
      traj.line(fmt::format("{},{},{},{},{},{},{},{},{},{}", num(x.time_s), names[x.robot],
                            num(x.truth.x()), num(x.truth.y()), num(x.truth.yaw),
                            num(x.estimate.x()), num(x.estimate.y()), num(x.estimate.yaw),
                            x.gps ? num(x.gps->x) : "", x.gps ? num(x.gps->y) : ""));
    }
    for (const eval::RecordedEvent& e : rec.take_new_events()) {
      const nlohmann::json j{{"t_s", e.time_s},    {"robot", names[e.robot]}, {"kind", e.kind},
                             {"detail", e.detail}, {"x_m", e.where.x},        {"y_m", e.where.y}};
      events.line(j.dump());
    }
  };

  const auto steps = static_cast<std::int64_t>(std::llround(s.duration_s / s.dt_s));
  const std::int64_t report_every = std::max<std::int64_t>(1, steps / 200);
  agent::Inbox inbox;
  agent::Outbox outbox;
  for (std::int64_t k = 0; k < steps; ++k) {
    const double t = sim.time_s();
    for (int i = 0; i < n; ++i) {
      agent::Agent& a = *agents[i];
      outbox.clear();
      const WheelCommand cmd = a.step(sim.frame(i), inbox, outbox);
      sim.set_command(i, cmd);
      const Pose2 truth = sim.true_pose(i);
      const auto gps = sim.gps(i);
      rec.record_step(i, k, t, truth, a.estimate(), gps);
      for (const agent::AgentEvent& e : a.events()) {
        switch (e.kind) {
          case agent::AgentEventKind::Node:
            rec.record_node(i, t, e.node, truth, e.estimate, gps,
                            fmt::format("turn {} deg ({}) ds_cm [{:.1f}]", 45 * e.turn_steps_45,
                                        e.detail, fmt::join(e.readings_cm, ", ")));
            break;
          case agent::AgentEventKind::EmergencyBrake:
            rec.record_event(i, t, "emergency_brake", e.detail, truth.position);
            break;
          case agent::AgentEventKind::MissionPhase:
            rec.record_event(i, t, "mission_phase", e.detail, truth.position);
            break;
        }
      }
    }
    sim.step();
    for (const sim::CollisionEvent& c : sim.collisions_this_step())
      rec.record_collision(c.robot, c.time_s, contact_name(c.kind), c.point);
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

  RunResult result;
  result.steps = steps;
  result.state_hash = sim.state_hash();
  result.metrics = rec.metrics(sim.time_s());
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.metrics.wall_time_s = wall;
  result.metrics.real_time_factor = wall > 0 ? result.metrics.sim_time_s / wall : 0.0;

  if (write) {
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
        std::string csv = "x_m,y_m\n";
        for (const Vec2& p : agents[i]->obstacle_points())
          csv += fmt::format("{},{}\n", num(p.x + offsets[i].x), num(p.y + offsets[i].y));
        write_file_atomic(out("points_" + names[i] + ".csv"), csv);
        mapping::write_workspace_csv(out("workspace_" + names[i] + ".csv"),
                                     agents[i]->workspace().cells);
      }
    }
    write_file_atomic(out("metrics.json"), to_json(result.metrics).dump(2) + "\n");
  }
  return result;
}

}  // namespace swarmmap::runner
