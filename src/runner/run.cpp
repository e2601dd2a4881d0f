#include "runner/run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "eval/recorder.hpp"
#include "runner/estimate_track.hpp"
#include "runner/map_coverage.hpp"
#include "runner/navigation_tracker.hpp"
#include "runner/run_assembly.hpp"
#include "runner/run_writer.hpp"
#include "runner/step_loop.hpp"
#include "runner/team_network.hpp"
#include "runner/viewer_recording.hpp"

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
    case agent::AgentEventKind::ExplorationEnd:
      return "exploration_end";
    case agent::AgentEventKind::ExplorationGoal:
      return "exploration_goal";
    case agent::AgentEventKind::ExplorationWait:
      return "exploration_wait";
  }
  return "?";
}

// One step of a scenario run: the radio delivers, every brain steps on its frame and inbox and
// its messages go out, the fusion node steps; after the simulator, the collisions are recorded
// and the line files are brought up to date now and then.
class MissionDriver final : public StepDriver {
 public:
  MissionDriver(const Scenario& s, RunAssembly& run, TeamNetwork& net, eval::Recorder& rec,
                std::vector<NavigationTracker>& trackers, RunWriter& writer,
                ViewerRecording& viewer, const RunOptions& opt, std::int64_t steps,
                MapCoverage& coverage, EstimateTrack& estimates)
      : run_(run),
        net_(net),
        rec_(rec),
        trackers_(trackers),
        writer_(writer),
        viewer_(viewer),
        opt_(opt),
        steps_(steps),
        coverage_(coverage),
        estimates_(estimates),
        report_every_(std::max<std::int64_t>(1, steps / 200)),
        pacer_(opt.pace, opt.unpace) {
    // A mission that plans ends the run when every robot is done (duration_s is then a limit);
    // an exploring run lasts its duration, as the thesis's timed runs did.
    const agent::Mission mission(s.behaviour.mission);
    stop_when_done_ = opt.stop_when_done || mission.has(agent::MissionPhase::Plan) ||
                      mission.has(agent::MissionPhase::Follow);
  }

  bool drive(std::int64_t k, double t) override {
    pacer_.wait(t);
    if (stop_when_done_ && std::all_of(run_.agents.begin(), run_.agents.end(), [](const auto& a) {
          return a->phase() == agent::MissionPhase::Done;
        }))
      return false;
    sim::Simulator& sim = run_.sim;
    // Messages due now reach their receivers (true positions: the radio is physics).
    // Failures injected (team.failures) take effect before anything is delivered.
    for (const TeamNetwork::FailureEvent& f : net_.apply_failures(t, run_))
      for (int i = 0; i < run_.robots(); ++i)
        if (f.robot < 0 || f.robot == i)
          rec_.record_event(i, t, f.kind, f.detail, sim.true_pose(i).position);
    net_.deliver(t, sim);
    for (int i = 0; i < run_.robots(); ++i) {
      agent::Agent& a = *run_.agents[i];
      // A dead robot stands still: no brain step, nothing sent or heard.
      const bool dead = net_.dead(i);
      WheelCommand cmd{0.0, 0.0};
      if (!dead) {
        outbox_.clear();
        cmd = a.step(sim.frame(i), net_.inbox(i), outbox_);
        net_.send(i, outbox_, t);
      }
      if (net_.dsct() && !dead)
        for (const team::DsctEvent& e : net_.step_team(i, t, a))
          rec_.record_event(i, t, fmt::format("team_{}", team::event_name(e.kind)),
                            fmt::format("other {} term {}", e.other, e.term),
                            sim.true_pose(i).position);
      for (const team::CoordinationEvent& e : net_.take_coordination_events(i))
        rec_.record_event(i, t,
                          e.kind == team::CoordinationEvent::Kind::Coordinated
                              ? "exploration_coordinated"
                              : "exploration_alone",
                          fmt::format("master {}", e.master), sim.true_pose(i).position);
      // Alignment attempts (team.unknown_start_poses): the index and the transform.
      if (net_.dsct() && !dead)
        for (const team::MergeEvent& e : net_.take_merge_events(i, run_))
          rec_.record_event(
              i, t, e.accepted ? "team_merge_accepted" : "team_merge_rejected",
              fmt::format("{} of {} omega {:.4f}{}", e.inherited ? "inherited fused grid" : "grid",
                          run_.names[e.robot], e.omega, e.accepted ? "" : " (" + e.reason + ")"),
              sim.true_pose(i).position,
              EventData()
                  .text("robot", run_.names[e.robot])
                  .num("omega", e.omega)
                  .integer("overlap_cells", e.overlap_cells)
                  .num("x_m", e.transform.position.x)
                  .num("y_m", e.transform.position.y)
                  .num("yaw_rad", e.transform.yaw));
      sim.set_command(i, cmd);
      const Pose2 truth = sim.true_pose(i);
      const auto gps = sim.gps(i);
      rec_.record_step(i, k, t, truth, a.estimate(), gps);
      estimates_.record(i, k, t, truth, a);
      trackers_[i].observe(a, truth);
      if (dead) continue;  // its events are of its last step alive, recorded then
      for (const agent::AgentEvent& e : a.events()) {
        if (e.thesis_node)
          rec_.record_node(
              i, t, e.thesis_node->node, truth, e.estimate, gps,
              fmt::format("turn {} deg ({}) ds_cm [{:.1f}]", 45 * e.thesis_node->turn_steps_45,
                          e.detail, fmt::join(e.thesis_node->readings_cm, ", ")));
        else
          rec_.record_event(i, t, event_kind(e.kind), e.detail, truth.position, e.data);
      }
    }
    if (net_.step_fusion(t)) {
      const team::MergedMapMsg& m = net_.fusion()->merged();
      for (int i = 0; i < run_.robots(); ++i)
        rec_.record_event(
            i, t, "fusion",
            fmt::format("merged {} points from {} robots", m.points.size(), m.contributors),
            net_.fusion_position());
      viewer_.merged(t, m.points);
    }
    viewer_.step(k, t, sim, run_.agents, rec_);
    return true;
  }

  void stepped(std::int64_t k) override {
    coverage_.sample(run_.sim.time_s(), run_);
    for (const sim::CollisionEvent& c : run_.sim.collisions_this_step()) {
      rec_.record_collision(c.robot, c.time_s, contact_name(c.kind), c.point);
      trackers_[c.robot].contact(*run_.agents[c.robot], c.kind);
    }
    if (k % report_every_ == 0) {
      writer_.drain(rec_, run_.names);
      if (k % (report_every_ * 20) == 0) writer_.flush();
      if (opt_.progress) opt_.progress(static_cast<double>(k) / steps_);
    }
  }

 private:
  RunAssembly& run_;
  TeamNetwork& net_;
  eval::Recorder& rec_;
  std::vector<NavigationTracker>& trackers_;
  RunWriter& writer_;
  ViewerRecording& viewer_;
  const RunOptions& opt_;
  std::int64_t steps_;
  MapCoverage& coverage_;
  EstimateTrack& estimates_;
  std::int64_t report_every_;
  bool stop_when_done_ = false;
  agent::Outbox outbox_;
  Pacer pacer_;
};

}  // namespace

double estimated_run_cost(const Scenario& s) {
  // A thesis step without sensors (physics, brain, recorder) costs about as much as 16 rays
  // (profiled 2026-12-16: a 60-minute run with 6 one-ray sonars against 6 five-ray ones).
  constexpr double kStepCostInRays = 16.0;
  double rays = 0.0;
  for (const ScenarioRobot& r : s.robots) {
    rays += kStepCostInRays;
    for (const DistanceSensorSpec& d : r.loaded.description.distance_sensors)
      rays += d.type == DistanceSensorType::Laser ? 1 : std::max(1, d.number_of_rays);
    for (const LidarSpec& l : r.loaded.description.lidars)
      rays += l.points_per_scan * l.rate_hz * s.dt_s;
  }
  return s.dt_s > 0 ? s.duration_s / s.dt_s * rays : 0.0;
}

RunResult run_scenario(const Scenario& s, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunWriter::check_out_dir(opt.out_dir, opt.replace_run);
  world::LoadedWorld loaded = world::load_world(s.world, s.world_load);
  // Everything that can reject the scenario (the world, the starts, the goal, the brains, the
  // map truth) comes before the run directory exists: bad input leaves nothing half-written.
  const std::unique_ptr<RunAssembly> run = assemble_run(s, std::move(loaded));
  const int n = run->robots();
  if (s.outputs.maps && !opt.out_dir.empty()) {
    // The output maps' size is bounded before the run, not found too big after it.
    const world::Bounds b = run->world().bounds();
    const double cells = std::ceil((b.max.x - b.min.x) / s.outputs.map_cell_m) *
                         std::ceil((b.max.y - b.min.y) / s.outputs.map_cell_m);
    if (!(cells <= kMaxOutputMapCells)) {
      int line = 0;
      if (s.source["outputs"] && s.source["outputs"]["map_cell_m"])
        line = s.source["outputs"]["map_cell_m"].Mark().line + 1;
      throw Error(s.path, line,
                  fmt::format("outputs.map_cell_m {:g} over the world's {:.1f} x {:.1f} m makes "
                              "{:.3g} map cells, more than the limit of {:g} (docs/limits.md): "
                              "choose a larger cell or outputs.maps: false",
                              s.outputs.map_cell_m, b.max.x - b.min.x, b.max.y - b.min.y, cells,
                              kMaxOutputMapCells));
    }
  }
  const auto steps = static_cast<std::int64_t>(std::llround(s.duration_s / s.dt_s));
  // The trajectory's sampling, bounded (outputs.trajectory_max_samples): a long run of a big
  // team keeps a bounded number of samples in memory and in trajectory.csv.
  const int trajectory_every = trajectory_period_steps(s.outputs, steps, n);
  eval::RecorderConfig rec_config;
  rec_config.trajectory_every_steps = trajectory_every;
  rec_config.collision_episode_gap_s = s.outputs.collision_episode_gap_s;
  eval::Recorder rec(run->world(), run->names, rec_config);
  std::vector<NavigationTracker> trackers;
  for (int i = 0; i < n; ++i) {
    rec.set_start_offset(i, run->offsets[i]);
    trackers.emplace_back(run->offsets[i]);
  }
  TeamNetwork net(s, *run);
  MapCoverage coverage(*run);  // robots with an occupancy grid only
  // Robots whose estimator keeps a covariance (the EKF), at the trajectory's sampling.
  EstimateTrack estimates(run->offsets, trajectory_every);
  RunWriter writer(opt.out_dir, s);
  // From here on a failure (a write, or anything the run throws) removes what the run wrote:
  // a failed command leaves no run directory behind.
  struct DiscardUnlessDone {
    RunWriter& writer;
    bool done = false;
    ~DiscardUnlessDone() {
      if (!done) writer.discard();
    }
  } guard{writer};
  writer.open_lines();

  ViewerRecording viewer(
      opt.out_dir.empty() || !opt.viewer_file ? std::string()
                                              : (fs::path(opt.out_dir) / "viewer.jsonl").string(),
      run->names, run->offsets, s.dt_s,
      {s.team.radio.range_m, run->team, net.fusion_position(), n + (run->team ? 1 : 0) > 1},
      opt.live);
  MissionDriver driver(s, *run, net, rec, trackers, writer, viewer, opt, steps, coverage,
                       estimates);
  const auto loop_start = std::chrono::steady_clock::now();
  const std::int64_t steps_run = run_steps(run->sim, steps, driver);
  const auto loop_end = std::chrono::steady_clock::now();
  writer.drain(rec, run->names);
  writer.close_lines();
  viewer.finish(run->sim.time_s(), run->agents, rec);
  coverage.finish(run->sim.time_s(), *run);

  RunResult result;
  result.steps = steps_run;
  result.state_hash = run->sim.state_hash();
  result.metrics = rec.metrics(run->sim.time_s());
  for (int i = 0; i < n; ++i)
    result.metrics.robots[i].navigation =
        trackers[i].finish(*run->agents[i], run->sim.true_pose(i));
  for (int i = 0; i < n; ++i)
    if (const agent::ScanToMapStats* st = run->agents[i]->scan_to_map_stats()) {
      eval::ScanToMapMetrics& m = result.metrics.robots[i].scan_to_map.emplace();
      m.windows = st->windows;
      m.accepted = st->accepted;
      m.few_returns = st->few_returns;
      m.no_map = st->no_map;
      m.poor_score = st->poor_score;
      m.degenerate = st->degenerate;
      m.gated = st->gated;
      m.mean_returns = st->windows > 0 ? double(st->returns) / double(st->windows) : 0.0;
      m.mean_constrained = st->accepted > 0 ? double(st->constrained) / double(st->accepted) : 0.0;
      m.mean_innovation_m =
          st->gate_tests > 0 ? st->innovation_m_sum / double(st->gate_tests) : 0.0;
    }
  result.metrics.radio = net.metrics();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.metrics.wall_time_s = wall;
  result.metrics.real_time_factor = wall > 0 ? result.metrics.sim_time_s / wall : 0.0;
  for (const MapCoverage::Robot& r : coverage.robots()) {
    RobotMapResult m;
    m.robot = r.index;
    m.score = r.last;
    m.coverage = r.coverage;
    if (const auto& e = run->agents[r.index]->exploration_end()) {
      m.end_reason = e->reason;
      m.end_detail = e->detail;
    } else {
      // The thesis explorer reports no end of its own: its phase ends by its time.
      m.end_reason = "time_up";
      m.end_detail = run->agents[r.index]->phase() == agent::MissionPhase::Explore
                         ? "the run ended while exploring"
                         : "the explore phase ended by its time (the explorer reports no end)";
    }
    result.maps.push_back(std::move(m));
  }
  if (const auto& team = coverage.team())
    result.team_map = TeamMapResult{team->last, team->coverage, team->overlap};
  result.failures = net.failure_metrics(*run);
  writer.finish(s, *run, rec, result.metrics, trackers, net, coverage, estimates);
  guard.done = true;
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  result.setup_wall_s = seconds(wall_start, loop_start);
  result.simulation_wall_s = seconds(loop_start, loop_end);
  result.outputs_wall_s = seconds(loop_end, std::chrono::steady_clock::now());
  return result;
}

}  // namespace swarmmap::runner
