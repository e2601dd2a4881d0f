#include "eval/recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "eval/relative_pose_error.hpp"
#include "eval/thesis_error.hpp"

namespace swarmmap::eval {

Recorder::Recorder(const world::World& world, std::vector<std::string> robot_names,
                   RecorderConfig config)
    : world_(world), names_(std::move(robot_names)), config_(config) {
  if (config_.trajectory_every_steps < 1) throw Error("recorder: trajectory_every_steps >= 1");
  if (!(config_.collision_episode_gap_s >= 0)) throw Error("recorder: episode gap must be >= 0");
  // The thesis measures from the arena's lower-left corner; a world without an arena uses the
  // lower-left of its bounds.
  corner_ = world_.arena ? world_.arena->inner().min : world_.bounds().min;
  robots_.resize(names_.size());
  for (PerRobot& r : robots_) {
    r.entered.assign(world_.sections.size(), false);
    r.dithering = DitheringDetector(config_.dithering);
  }
  // Bounding boxes first: the polygon test then runs only for the section a robot is near.
  for (const world::Region& s : world_.sections) {
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (const Vec2& p : s.polygon) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    section_boxes_.push_back({lo, hi});
  }
}

void Recorder::set_start_offset(int robot, Vec2 offset_m) {
  robots_.at(robot).offset = offset_m;
}

Vec2 Recorder::to_world(int robot, const Pose2& e) const {
  // The estimate frame is the world frame shifted: the compass gives world headings.
  return robots_[robot].offset + e.position;
}

void Recorder::record_step(int robot, std::int64_t step, double time_s, const Pose2& truth,
                           const Pose2& estimate_robot_frame, std::optional<Vec2> gps) {
  PerRobot& r = robots_.at(robot);
  if (r.last_truth) {
    const double d = distance(*r.last_truth, truth.position);
    r.travelled_m += d;
    if (r.last_step_s && time_s > *r.last_step_s) r.speed_m_s = d / (time_s - *r.last_step_s);
  }
  r.last_truth = truth.position;
  r.last_step_s = time_s;
  // The open collision episode becomes a crash when the body loses its progress.
  if (r.episode_open && !r.episode_crash && r.last_contact_s &&
      time_s <= *r.last_contact_s + config_.crash_window_s &&
      r.episode_speed_before >= config_.crash_min_speed_m_s &&
      r.speed_m_s < config_.crash_speed_fraction * r.episode_speed_before)
    r.episode_crash = true;
  const Vec2 est = to_world(robot, estimate_robot_frame);
  const double err = distance(est, truth.position);
  r.sq_error_sum += err * err;
  ++r.samples;
  r.error_max = std::max(r.error_max, err);
  r.error_last = err;
  for (std::size_t s = 0; s < world_.sections.size(); ++s) {
    const auto& [lo, hi] = section_boxes_[s];
    const Vec2 p = truth.position;
    if (r.entered[s] || p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y) continue;
    if (world_.sections[s].contains(p)) {
      r.entered[s] = true;
      r.sections.push_back({world_.sections[s].name, time_s});
      events_.push_back(
          {time_s, robot, "section_entered", world_.sections[s].name, truth.position, {}});
    }
  }
  if (step % config_.trajectory_every_steps == 0)
    trajectory_.push_back({time_s, robot, truth, Pose2(est, estimate_robot_frame.yaw), gps});
}

void Recorder::record_node(int robot, double time_s, std::int64_t node, const Pose2& truth,
                           const Pose2& estimate_robot_frame, std::optional<Vec2> gps,
                           const std::string& detail) {
  PerRobot& r = robots_.at(robot);
  NodeMetrics n;
  n.node = node;
  n.time_s = time_s;
  const Vec2 est = to_world(robot, estimate_robot_frame);
  n.estimate_arena = est - corner_;
  n.reference_arena = (gps ? *gps : truth.position) - corner_;
  n.thesis_error_pct = thesis_error_pct(n.estimate_arena, n.reference_arena);
  n.position_error_m = distance(est, truth.position);
  n.travelled_m = r.travelled_m;
  n.drift_pct = r.travelled_m > 0 ? n.position_error_m / r.travelled_m * 100.0 : 0.0;
  r.nodes.push_back(n);
  events_.push_back({time_s, robot, "node", detail, truth.position, {}});
  // Dithering is judged on the true node positions: an evaluator's finding, not the brain's.
  if (const auto c = r.dithering.node(time_s, truth.position)) {
    EventData data;
    data.num("since_s", c->start_s).num("last_node_s", c->last_s).integer("nodes", c->nodes);
    if (c->kind == DitheringChange::Kind::Started)
      events_.push_back(
          {time_s, robot, "dithering_start",
           fmt::format("{} nodes within {:g} m of ({:.3f}, {:.3f}) since {:.3f} s", c->nodes,
                       config_.dithering.radius_m, c->where.x, c->where.y, c->start_s),
           c->where, std::move(data)});
    else
      events_.push_back({time_s, robot, "dithering_end",
                         fmt::format("left after {:.3f} s and {} nodes at ({:.3f}, {:.3f})",
                                     c->last_s - c->start_s, c->nodes, c->where.x, c->where.y),
                         c->where, std::move(data)});
  }
}

void Recorder::record_collision(int robot, double time_s, const std::string& with, Vec2 point) {
  PerRobot& r = robots_.at(robot);
  ++r.contacts;
  if (!r.last_contact_s || time_s - *r.last_contact_s >= config_.collision_episode_gap_s) {
    ++r.collisions;
    if (r.episode_open) ++(r.episode_crash ? r.crashes : r.grazes);
    // The last recorded step is the one before this contact's physics step.
    r.episode_open = true;
    r.episode_crash = false;
    r.episode_speed_before = r.speed_m_s;
  }
  r.last_contact_s = time_s;
  events_.push_back({time_s, robot, "collision", with, point, {}});
}

void Recorder::record_event(int robot, double time_s, const std::string& kind,
                            const std::string& detail, Vec2 where, EventData data) {
  events_.push_back({time_s, robot, kind, detail, where, std::move(data)});
}

std::vector<RecordedEvent> Recorder::take_new_events() {
  std::vector<RecordedEvent> out(events_.begin() + static_cast<std::ptrdiff_t>(events_taken_),
                                 events_.end());
  events_taken_ = events_.size();
  return out;
}

RunMetrics Recorder::metrics(double sim_time_s) const {
  RunMetrics m;
  m.sim_time_s = sim_time_s;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const PerRobot& r = robots_[i];
    RobotMetrics rm;
    rm.name = names_[i];
    rm.distance_m = r.travelled_m;
    rm.nodes = static_cast<std::int64_t>(r.nodes.size());
    rm.collisions = r.collisions;
    rm.collision_contacts = r.contacts;
    rm.grazes = r.grazes + (r.episode_open && !r.episode_crash ? 1 : 0);
    rm.crashes = r.crashes + (r.episode_open && r.episode_crash ? 1 : 0);
    rm.sections_entered = r.sections;
    for (const NodeMetrics& n : r.nodes)
      if (n.thesis_error_pct)
        rm.thesis_error_pct_max = std::max(rm.thesis_error_pct_max, *n.thesis_error_pct);
    rm.position_error_m_max = r.error_max;
    rm.position_error_m_final = r.error_last;
    rm.drift_pct = r.travelled_m > 0 ? r.error_last / r.travelled_m * 100.0 : 0.0;
    rm.ate_rmse_m = r.samples ? std::sqrt(r.sq_error_sum / r.samples) : 0.0;
    // RPE over the kept trajectory samples (every trajectory_every_steps steps): segments start
    // at kept samples and their true length is measured along kept samples.
    std::vector<PoseSample> samples;
    for (const TrajectorySample& t : trajectory_)
      if (t.robot == static_cast<int>(i)) samples.push_back({t.truth, t.estimate});
    const RelativePoseError rpe = relative_pose_error(samples, kRpeSegmentM);
    if (rpe.segments > 0) {
      rm.rpe_m_per_m = rpe.rpe_m_per_m;
      rm.rpe_rad_per_m = rpe.rpe_rad_per_m;
    }
    rm.node_series = r.nodes;
    rm.dithering_s = r.dithering.dithering_s();
    rm.dithering_episodes = r.dithering.episodes();
    m.robots.push_back(std::move(rm));
  }
  return m;
}

}  // namespace swarmmap::eval
