#include "estimation/slam_estimator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "estimation/wheel_odometry.hpp"
#include "slam/graph_slam.hpp"

namespace swarmmap::estimation {

namespace {
// Odometry kept for deskewing: a scan turn (0.18 s at 5.5 Hz) and the step it arrives in, with
// room to spare.
constexpr double kHistoryS = 0.5;

Pose2 lerp(const Pose2& a, const Pose2& b, double t) {
  return {a.position + (b.position - a.position) * t,
          wrap_angle(a.yaw + t * wrap_angle(b.yaw - a.yaw))};
}
}  // namespace

slam::SlamOptions slam_options_for(const EstimationConfig& c, const RobotDescription* robot) {
  slam::SlamOptions o;
  if (robot && !robot->lidars.empty()) {
    // The laser's datasheet range noise bounds how well one match can place the robot.
    o.match_floor_m = robot->lidars.front().range_noise_m;
    o.match_floor_rel = robot->lidars.front().range_noise_rel;
  }
  if (robot) {
    // One scan's odometry is known to an encoder count of wheel travel (r q: 0.28 mm on the
    // 3pi+, 358.3 counts a turn), not to the replay's 1 mm.
    const double q =
        ekf_config_for(*robot, c.ekf_wheel_travel_variance_m2_per_m).encoder_resolution_rad;
    if (q > 0) o.prior_floor_m = robot->wheel_radius_m * q;
  }
  o.resolution_m = c.slam_resolution_m;
  o.keyframe_distance_m = c.slam_keyframe_distance_m;
  o.keyframe_angle_rad = c.slam_keyframe_angle_rad;
  o.submap_keyframes = c.slam_submap_keyframes;
  o.optimize_every_n_nodes = c.slam_optimize_every_n_nodes;
  o.loop_closure = c.slam_loop_closure;
  o.odometry_prior = c.slam_odometry_prior;
  o.kalman_prior = true;
  o.loop_match_information = true;
  o.local_window.linear_m = c.slam_search_window_m;
  o.local_window.angular_rad = c.slam_search_window_rad;
  o.odometry_translation_noise = c.slam_odometry_translation_noise;
  o.odometry_rotation_noise = c.slam_odometry_rotation_noise;
  return o;
}

SlamEstimator::SlamEstimator(const RobotDescription& d, const EstimationConfig& c)
    : config_(c),
      description_(d),
      lidars_(d.lidars),
      // The odometry's own belief of wheel travel noise; the compass is not fused in it.
      odo_(ekf_config_for(d, c.ekf_wheel_travel_variance_m2_per_m)),
      slam_(std::make_unique<slam::GraphSlam>(slam_options_for(c, &d))),
      wheel_step_(d.wheel_radius_m),
      compass_sigma_rad_(std::max(d.compass.noise, kEkfCompassSigmaFloorRad)) {
  if (lidars_.empty())
    throw Error(fmt::format("estimation kind slam needs a lidar; profile '{}' has none", d.name));
}

SlamEstimator::~SlamEstimator() = default;

void SlamEstimator::reset(const Pose2& pose, const std::array<double, 2>& wheel_angle_rad) {
  odo_.reset(pose, Eigen::Matrix3d::Zero(), wheel_angle_rad);
  slam_ = std::make_unique<slam::GraphSlam>(slam_options_for(config_, &description_));
  wheel_step_.reset(wheel_angle_rad);
  history_.clear();
  have_scan_ = false;
  compass_seen_ = false;
  sin_sum_ = cos_sum_ = delta_ = 0.0;
  keyframes_.clear();
  keyframe_scan_index_.clear();
  reference_.clear();
  reach_m_.clear();
  ++revision_;
}

void SlamEstimator::predict(const MotionInput& m) {
  const double dt = wheel_step_.step(m);
  odo_.predict(m.wheel_angle_rad, dt, dt > 0 ? m.gyro_z_rad_s : std::nullopt);
  if (!history_.empty() && m.time_s < history_.back().first) history_.clear();
  history_.emplace_back(m.time_s, odo_.pose());
  std::size_t drop = 0;
  while (drop + 2 < history_.size() && history_[drop + 1].first < m.time_s - kHistoryS) ++drop;
  if (drop > 0)
    history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(drop));
}

Pose2 SlamEstimator::odometry_at(double t) const {
  if (history_.empty()) return odo_.pose();
  if (t <= history_.front().first) return history_.front().second;
  for (std::size_t i = 1; i < history_.size(); ++i) {
    const auto& [t1, p1] = history_[i];
    if (t > t1) continue;
    const auto& [t0, p0] = history_[i - 1];
    return lerp(p0, p1, t1 > t0 ? (t - t0) / (t1 - t0) : 1.0);
  }
  return history_.back().second;
}

Pose2 SlamEstimator::to_robot(const Pose2& g) const {
  return Pose2(0.0, 0.0, delta_).compose(t0_.compose(g));
}

Pose2 SlamEstimator::undelta_pose() const {
  return t0_.compose(graph_last_.compose(odo_last_scan_.inverse().compose(odo_.pose())));
}

Pose2 SlamEstimator::pose() const {
  if (!have_scan_) return odo_.pose();
  return Pose2(0.0, 0.0, delta_).compose(undelta_pose());
}

void SlamEstimator::update_heading(const HeadingReading& h) {
  // A heading derived from odometry says nothing about the graph's frame.
  if (!h.from_compass) return;
  if (config_.slam_odometry_compass) {
    odo_.update_compass(h.heading_rad, compass_sigma_rad_);
    compass_seen_ = true;
  }
  if (!have_scan_) return;
  const double offset = wrap_angle(h.heading_rad - undelta_pose().yaw);
  sin_sum_ += std::sin(offset);
  cos_sum_ += std::cos(offset);
  delta_ = std::atan2(sin_sum_, cos_sum_);
}

void SlamEstimator::update_frame(const SensorFrame& frame) {
  const int n =
      std::min<int>(static_cast<int>(lidars_.size()), static_cast<int>(frame.lidar_scans.size()));
  // The first lidar only: GraphSlam matches one sensor's scans.
  if (n > 0 && !frame.lidar_fresh.empty() && frame.lidar_fresh[0]) {
    add_scan(frame.lidar_scans[0], 0);
    refresh_keyframes();
  }
}

void SlamEstimator::add_scan(const LidarScan& scan, int lidar) {
  const LidarSpec& spec = lidars_[static_cast<std::size_t>(lidar)];
  const int beams = static_cast<int>(scan.ranges_m.size());
  const double max_range = scan.max_range_m > 0 ? scan.max_range_m : spec.max_range_m;
  // The control steps that read the scan: from the first at or after the first beam's time to
  // the first at or after the stamp. Their odometry, in the frame of the stamp's, are the knots.
  const double period = spec.rate_hz > 0 && beams > 0 ? 1.0 / (spec.rate_hz * beams) : 0.0;
  const double t_first = scan.stamp_s - period * std::max(0, beams - 1);
  constexpr double kEps = 1e-9;
  std::size_t i0 = 0;
  while (i0 + 1 < history_.size() && history_[i0].first < t_first - kEps) ++i0;
  std::size_t i1 = i0;
  while (i1 + 1 < history_.size() && history_[i1].first < scan.stamp_s - kEps) ++i1;
  const Pose2 at_stamp = history_.empty() ? odo_.pose() : history_[i1].second;
  const Pose2 inv = at_stamp.inverse();
  knots_.clear();
  for (std::size_t i = i0; i <= i1 && i < history_.size(); ++i)
    knots_.emplace_back(history_[i].first, inv.compose(history_[i].second));
  if (knots_.empty()) knots_.emplace_back(scan.stamp_s, Pose2{});
  // A scan read during a fast turn (the 3pi+ turns on the spot at up to 7 rad/s: 1.2 rad in one
  // 0.18 s turn of the lidar) is smeared by every error of its deskewing; skip it.
  if (config_.slam_max_scan_turn_rad > 0 &&
      std::abs(knots_.front().second.yaw) > config_.slam_max_scan_turn_rad) {
    ++skipped_scans_;
    return;
  }
  points_.clear();
  double reach = 0.0;
  std::size_t j = 0;
  for (int k = 0; k < beams; ++k) {
    const double r = scan.ranges_m[static_cast<std::size_t>(k)];
    const double tb = t_first + k * period;
    while (j + 1 < knots_.size() && knots_[j].first < tb - kEps) ++j;
    if (!std::isfinite(r) || r < spec.min_range_m || r >= max_range) continue;
    const Vec2 p = Vec2::from_angle(scan.angle_min_rad + k * scan.angle_increment_rad) * r;
    points_.push_back(knots_[j].second.compose(spec.mount).transform(p));
    reach = std::max(reach, r);
  }
  // Voxel filter (the mean of the returns in each voxel, in voxel order): the 1450 returns of a
  // turn lie millimetres apart near the robot; the matcher needs their shape, not their number.
  if (config_.slam_voxel_m > 0 && !points_.empty()) {
    const double v = config_.slam_voxel_m;
    voxels_.clear();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const std::int64_t ix = static_cast<std::int64_t>(std::floor(points_[i].x / v));
      const std::int64_t iy = static_cast<std::int64_t>(std::floor(points_[i].y / v));
      voxels_.emplace_back(ix * 2000003 + iy, static_cast<std::int64_t>(i));
    }
    // By voxel, then by beam: the order a stable sort gives, without its buffer.
    std::sort(voxels_.begin(), voxels_.end());
    filtered_.clear();
    for (std::size_t i = 0; i < voxels_.size();) {
      std::size_t j = i;
      Vec2 sum;
      while (j < voxels_.size() && voxels_[j].first == voxels_[i].first)
        sum += points_[static_cast<std::size_t>(voxels_[j++].second)];
      filtered_.push_back(sum / double(j - i));
      i = j;
    }
    points_.swap(filtered_);
  }
  const long keyframes_before = slam_->stats().keyframes;
  // A compass-referenced odometry's yaw is absolute: the graph gets it as a prior per keyframe,
  // with the odometry's own standard deviation.
  const double yaw_sigma = compass_seen_ ? std::sqrt(std::max(odo_.covariance()(2, 2), 0.0)) : 0.0;
  slam_->add_scan(at_stamp, points_, yaw_sigma);
  if (!have_scan_) {
    have_scan_ = true;
    t0_ = at_stamp;
  }
  odo_last_scan_ = at_stamp;
  graph_last_ = slam_->scan_pose(slam_->scans() - 1);
  if (slam_->stats().keyframes > keyframes_before) {
    KeyframeScan kf;
    kf.pose = to_robot(graph_last_);
    kf.lidar = lidar;
    kf.scan = scan;
    kf.knots = knots_;
    keyframes_.push_back(std::move(kf));
    keyframe_scan_index_.push_back(slam_->scans() - 1);
    reference_.push_back(keyframes_.back().pose);
    reach_m_.push_back(reach);
  }
}

void SlamEstimator::refresh_keyframes() {
  // Every keyframe at the current solution; the map is stale when one moved, at its farthest
  // return, by more than the tolerance since the map was built.
  double worst = 0.0;
  for (std::size_t i = 0; i < keyframes_.size(); ++i) {
    const Pose2 p = to_robot(slam_->scan_pose(keyframe_scan_index_[i]));
    keyframes_[i].pose = p;
    const double moved = (p.position - reference_[i].position).norm() +
                         std::abs(wrap_angle(p.yaw - reference_[i].yaw)) * reach_m_[i];
    worst = std::max(worst, moved);
  }
  if (worst > config_.slam_map_tolerance_m) {
    ++revision_;
    for (std::size_t i = 0; i < keyframes_.size(); ++i) reference_[i] = keyframes_[i].pose;
  }
}

double SlamEstimator::end_segment() {
  return wheel_step_.end_segment();
}

}  // namespace swarmmap::estimation
