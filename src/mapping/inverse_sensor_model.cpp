#include "mapping/inverse_sensor_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "mapping/grid_ray.hpp"

namespace swarmmap::mapping {

namespace {

constexpr double kHitBeyondSurfaceM = 1e-6;

// The table segment [rows[i-1], rows[i]] that holds distance d (the first or last beyond them).
std::size_t segment_of(const std::vector<LookupRow>& rows, double d) {
  std::size_t i = 1;
  while (i + 1 < rows.size() && d > rows[i].distance_m) ++i;
  return i;
}

// Metres per value unit on segment i (0 on a flat segment, which no value can resolve).
double slope_m_per_value(const std::vector<LookupRow>& rows, std::size_t i) {
  const double dv = std::abs(rows[i].value - rows[i - 1].value);
  return dv > 0 ? (rows[i].distance_m - rows[i - 1].distance_m) / dv : 0.0;
}

}  // namespace

void add_ray_reading(ScanUpdate& scan, Vec2 origin, double angle_rad, double range_m,
                     bool nothing_seen, double free_stop_m) {
  if (!std::isfinite(range_m) || range_m < 0) return;
  const Vec2 dir = Vec2::from_angle(angle_rad);
  if (nothing_seen) {
    scan.free.push_back({origin, origin + dir * range_m});
    return;
  }
  // The surface is at range_m and the obstacle beyond it: a hit 1 um further puts a surface that
  // lies on a cell boundary (an axis-aligned wall) in the obstacle's cell, not the free one.
  scan.hits.push_back(origin + dir * (range_m + kHitBeyondSurfaceM));
  const double free_m = range_m - free_stop_m;
  if (free_m > 0) scan.free.push_back({origin, origin + dir * free_m});
}

void add_cone_reading(ScanUpdate& scan, Vec2 origin, double axis_rad, double aperture_rad,
                      double range_m, bool nothing_seen, double free_stop_m, double cell_m,
                      double free_fraction, double hit_fraction, double hit_beyond_m) {
  if (!std::isfinite(range_m) || range_m < 0) return;
  // Ends at most half a cell apart along the arc: every cell the arc crosses gets a ray end.
  const int n =
      std::max(2, static_cast<int>(std::ceil(aperture_rad * range_m / (0.5 * cell_m))) + 1);
  const double step = aperture_rad / (n - 1);
  const double free_half = 0.5 * aperture_rad * free_fraction + 1e-12;
  const double hit_half = 0.5 * aperture_rad * hit_fraction + 1e-12;
  const double free_m = nothing_seen ? range_m : range_m - free_stop_m;
  for (int i = 0; i < n; ++i) {
    const double off = -0.5 * aperture_rad + i * step;
    const Vec2 dir = Vec2::from_angle(axis_rad + off);
    if (!nothing_seen && std::abs(off) <= hit_half)
      scan.hits.push_back(origin + dir * (range_m + hit_beyond_m + kHitBeyondSurfaceM));
    if (std::abs(off) <= free_half && free_m > 0)
      scan.free.push_back({origin, origin + dir * free_m});
  }
  // The axis always clears (with an even ray count no fanned ray lies on it).
  if (free_fraction < 1.0 && free_m > 0)
    scan.free.push_back({origin, origin + Vec2::from_angle(axis_rad) * free_m});
  if (hit_fraction < 1.0 && hit_fraction >= 0.0 && !nothing_seen)
    scan.hits.push_back(origin +
                        Vec2::from_angle(axis_rad) * (range_m + hit_beyond_m + kHitBeyondSurfaceM));
}

double distance_sigma_m(const DistanceSensorSpec& spec, double d) {
  const auto& rows = spec.lookup_table;
  if (rows.size() < 2) return 0.0;
  const std::size_t i = segment_of(rows, d);
  const LookupRow& a = rows[i - 1];
  const LookupRow& b = rows[i];
  const double t = std::clamp((d - a.distance_m) / (b.distance_m - a.distance_m), 0.0, 1.0);
  const double value = a.value + t * (b.value - a.value);
  const double noise = a.noise + t * (b.noise - a.noise);
  return std::abs(noise * value) * slope_m_per_value(rows, i);
}

double nothing_seen_margin_m(const DistanceSensorSpec& spec, double sigmas) {
  const auto& rows = spec.lookup_table;
  if (rows.size() < 2) return 0.0;
  const double quantum =
      spec.resolution > 0 ? spec.resolution * slope_m_per_value(rows, rows.size() - 1) : 0.0;
  return sigmas * distance_sigma_m(spec, rows.back().distance_m) + quantum;
}

double lidar_sigma_m(const LidarSpec& spec, double r) {
  return std::hypot(spec.range_noise_m, spec.range_noise_rel * r);
}

void add_lidar_scan(ScanUpdate& scan, const Pose2& sensor_pose, const LidarScan& lidar,
                    const LidarSpec& spec, const InverseModelConfig& config,
                    const std::vector<Pose2>* beam_poses) {
  const auto& r = lidar.ranges_m;
  const int n = static_cast<int>(r.size());
  if (n == 0) return;
  const double max_range = lidar.max_range_m > 0 ? lidar.max_range_m : spec.max_range_m;
  const double clear_m =
      std::max(0.0, max_range - config.nothing_seen_sigmas * lidar_sigma_m(spec, max_range));
  const double open_m = config.lidar_open_fraction * max_range;
  const bool per_beam = beam_poses && static_cast<int>(beam_poses->size()) == n;
  auto origin = [&](int k) {
    return per_beam ? (*beam_poses)[static_cast<std::size_t>(k)].position : sensor_pose.position;
  };
  auto angle = [&](int k) {
    const double yaw = per_beam ? (*beam_poses)[static_cast<std::size_t>(k)].yaw : sensor_pose.yaw;
    return yaw + lidar.angle_min_rad + k * lidar.angle_increment_rad;
  };
  auto finite = [&](int k) { return std::isfinite(r[k]) && r[k] >= 0; };

  for (int k = 0; k < n; ++k)
    if (finite(k))
      add_ray_reading(scan, origin(k), angle(k), r[k], false,
                      config.free_stop_sigmas * lidar_sigma_m(spec, r[k]));

  // Runs of beams with no return, in scan order; a full turn wraps round.
  const bool full_turn =
      std::abs(n * lidar.angle_increment_rad) >= kTwoPi - 1.5 * std::abs(lidar.angle_increment_rad);
  int first_finite = -1;
  for (int k = 0; k < n && first_finite < 0; ++k)
    if (finite(k)) first_finite = k;
  if (first_finite < 0) {
    for (int k = 0; k < n; ++k) add_ray_reading(scan, origin(k), angle(k), clear_m, true, 0.0);
    return;
  }
  auto open = [&](int k) { return finite(k) && r[k] >= open_m; };
  // Walk from just after a finite beam (wrapping on a full turn) so no run is cut in two.
  const int start = full_turn ? first_finite + 1 : 0;
  const int count = full_turn ? n - 1 : n;
  int i = 0;
  while (i < count) {
    const int k = (start + i) % n;
    if (finite(k)) {
      ++i;
      continue;
    }
    int len = 0;
    while (i + len < count && !finite((start + i + len) % n)) ++len;
    const int before = k - 1, after = k + len;  // unwrapped indices of the bounding beams
    const bool has_before = full_turn || before >= 0;
    const bool has_after = full_turn || after < n;
    const bool open_run =
        (!has_before || open(((before % n) + n) % n)) && (!has_after || open(after % n));
    if (open_run)
      for (int j = 0; j < len; ++j)
        add_ray_reading(scan, origin((k + j) % n), angle((k + j) % n), clear_m, true, 0.0);
    i += len;
  }
}

RobotInverseModel::RobotInverseModel(const RobotDescription& description, InverseModelConfig config)
    : config_(config), lidars_(description.lidars) {
  if (!(config_.free_stop_sigmas >= 0) || !(config_.nothing_seen_sigmas >= 0) ||
      !(config_.lidar_open_fraction >= 0 && config_.lidar_open_fraction <= 1) ||
      !(config_.cone_free_fraction >= 0 && config_.cone_free_fraction <= 1) ||
      !(config_.mean_cone_hit_fraction >= 0 && config_.mean_cone_hit_fraction <= 1) ||
      !(config_.sonar_hit_fraction >= 0 && config_.sonar_hit_fraction <= 1) ||
      !(config_.mean_cone_hit_shift_sigmas >= 0) ||
      !(config_.mean_cone_free_share > 0 && config_.mean_cone_free_share <= 1) ||
      !(config_.mean_cone_block_log_odds >= 0) || !(config_.mean_cone_block_range_m >= 0))
    throw Error(
        "inverse sensor model: free_stop_sigmas, nothing_seen_sigmas and "
        "mean_cone_hit_shift_sigmas must be >= 0, "
        "cone_free_fraction, mean_cone_hit_fraction, sonar_hit_fraction and "
        "lidar_open_fraction in [0, 1], mean_cone_free_share in (0, 1], "
        "mean_cone_block_log_odds and mean_cone_block_range_m >= 0");
  for (const DistanceSensorSpec& spec : description.distance_sensors) {
    Sensor s{spec, DistanceSensorModel(spec), false, 0.0, -1, {}, {}, 0};
    s.cone = spec.type != DistanceSensorType::Laser && spec.number_of_rays > 1;
    s.margin_m = mapping::nothing_seen_margin_m(spec, config_.nothing_seen_sigmas);
    // The simulator's ray pattern (docs/sensors.md, Webots; sim/ray_pattern.cpp, which mapping/
    // cannot include): n rays evenly over the aperture, edges included, weights
    // exp(-(t / (aperture gaussian_width))^2) normalised to sum 1.
    const int n = std::max(1, spec.number_of_rays);
    const double width = spec.aperture_rad * spec.gaussian_width;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double t = n == 1 ? 0.0 : -0.5 * spec.aperture_rad + spec.aperture_rad * i / (n - 1);
      const double w = n == 1 ? 1.0 : (width > 0 ? std::exp(-(t / width) * (t / width)) : 1.0);
      s.ray_rad.push_back(t);
      s.ray_weight.push_back(w);
      sum += w;
      if (std::abs(t) < std::abs(s.ray_rad[static_cast<std::size_t>(s.axis_ray)])) s.axis_ray = i;
    }
    for (double& w : s.ray_weight) w /= sum;
    sensors_.push_back(std::move(s));
  }
}

Pose2 RobotInverseModel::pose_at(double t) const {
  // Linear between the two poses around t (the yaw along the shorter arc); clamped at the ends.
  if (history_.empty()) return {};
  if (t <= history_.front().first) return history_.front().second;
  for (std::size_t i = 1; i < history_.size(); ++i) {
    const auto& [t1, p1] = history_[i];
    if (t > t1) continue;
    const auto& [t0, p0] = history_[i - 1];
    const double a = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    return Pose2(p0.position + (p1.position - p0.position) * a,
                 wrap_angle(p0.yaw + a * wrap_angle(p1.yaw - p0.yaw)));
  }
  return history_.back().second;
}

bool RobotInverseModel::mixed_reading(const Sensor& s, const Pose2& sensor, double reach_m,
                                      const OccupancyGrid& known) const {
  // The sensor's own rays (docs/sensors.md: n rays evenly over the aperture, edges included).
  const int n = s.spec.number_of_rays;
  if (n < 2 || reach_m <= 0) return false;
  const double inv = 1.0 / known.cell_m();
  const Vec2 a = sensor.position * inv;
  for (int i = 0; i < n; ++i) {
    const double off = -0.5 * s.spec.aperture_rad + i * s.spec.aperture_rad / (n - 1);
    if (std::abs(off) < 1e-9) continue;  // the axis: where the hit would go
    const Vec2 b = a + Vec2::from_angle(sensor.yaw + off) * (reach_m * inv);
    bool occupied = false;
    traverse_cells(a, b, [&](int x, int y) {
      if (!occupied && known.state(x, y) == CellState::Occupied) occupied = true;
    });
    if (occupied) return true;
  }
  return false;
}

double RobotInverseModel::axis_bound_m(const Sensor& s, const Pose2& sensor, double d,
                                       const OccupancyGrid& known) const {
  const double range = s.table.max_range_m();
  const double c = known.cell_m(), inv = 1.0 / c;
  const Vec2 o = sensor.position;
  double others = 0.0;  // sum over the other rays of w_i f_i
  for (std::size_t i = 0; i < s.ray_rad.size(); ++i) {
    if (static_cast<int>(i) == s.axis_ray) continue;
    const Vec2 dir = Vec2::from_angle(sensor.yaw + s.ray_rad[i]);
    // f_i: where the ray enters the first cell the map does not hold Free (the entry is at least
    // the centre's projection less the cell's half extent along the ray), or the range.
    const double half_extent = 0.5 * c * (std::abs(dir.x) + std::abs(dir.y));
    double f = range;
    traverse_cells_until(o * inv, (o + dir * range) * inv, [&](int x, int y) {
      if (known.state(x, y) == CellState::Free) return false;
      const Vec2 centre{(x + 0.5) * c - o.x, (y + 0.5) * c - o.y};
      f = std::clamp(centre.dot(dir) - half_extent, 0.0, range);
      return true;
    });
    others += s.ray_weight[i] * f;
  }
  return (d - others) / s.ray_weight[static_cast<std::size_t>(s.axis_ray)];
}

bool RobotInverseModel::clip_free_at_surfaces(ScanUpdate& scan, std::size_t from,
                                              const OccupancyGrid& known) const {
  const int block = config_.mean_cone_block_log_odds;
  const double c = known.cell_m(), inv = 1.0 / c;
  const double range2 = config_.mean_cone_block_range_m * config_.mean_cone_block_range_m;
  bool cut = false;
  for (std::size_t k = from; k < scan.free.size(); ++k) {
    const Vec2 p = scan.free[k].from, q = scan.free[k].to;
    const Vec2 d = q - p;
    bool found = false;
    int bx = 0, by = 0;
    traverse_cells(p * inv, q * inv, [&](int x, int y) {
      if (found || known.log_odds(x, y) < block) return;
      const Vec2 centre{(x + 0.5) * c - p.x, (y + 0.5) * c - p.y};
      if (centre.x * centre.x + centre.y * centre.y > range2) return;
      found = true;
      bx = x;
      by = y;
    });
    if (!found) continue;
    cut = true;
    // Where the segment enters cell (bx, by): the larger of the two slabs' entry parameters.
    double t_enter = 0.0;
    for (int axis = 0; axis < 2; ++axis) {
      const double o = axis == 0 ? p.x : p.y, v = axis == 0 ? d.x : d.y;
      const double lo = (axis == 0 ? bx : by) * c, hi = lo + c;
      if (std::abs(v) < 1e-12) continue;
      t_enter = std::max(t_enter, std::min((lo - o) / v, (hi - o) / v));
    }
    const double len = d.norm();
    const double keep = len > 0 ? t_enter - 1e-6 / len : 0.0;
    // Blocked in the sensor's own cell: nothing of the segment is free (dropped below).
    scan.free[k].to = keep > 0 ? p + d * keep : p;
    if (keep <= 0) scan.free[k].from = Vec2{std::nan(""), 0.0};
  }
  if (cut)
    scan.free.erase(
        std::remove_if(scan.free.begin() + static_cast<std::ptrdiff_t>(from), scan.free.end(),
                       [](const ScanUpdate::Segment& g) { return std::isnan(g.from.x); }),
        scan.free.end());
  return cut;
}

void RobotInverseModel::add_frame(ScanUpdate& scan, const Pose2& robot_pose,
                                  const SensorFrame& frame, double cell_m,
                                  const OccupancyGrid* known) {
  if (config_.lidar_deskew && !lidars_.empty()) {
    // Keep the poses of the longest scan turn (plus a step); older ones are not needed.
    double keep_s = 0.0;
    for (const LidarSpec& l : lidars_)
      keep_s = std::max(keep_s, l.rate_hz > 0 ? 1.0 / l.rate_hz : 0.0);
    if (!history_.empty() && frame.time_s < history_.back().first) history_.clear();
    history_.emplace_back(frame.time_s, robot_pose);
    std::size_t drop = 0;
    while (drop + 2 < history_.size() && history_[drop + 1].first < frame.time_s - keep_s - 0.05)
      ++drop;
    if (drop > 0)
      history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  const int n = !lidars_.empty() && !config_.distance_sensors_with_lidar
                    ? 0
                    : std::min<int>(static_cast<int>(sensors_.size()),
                                    static_cast<int>(frame.distance_values.size()));
  for (int k = 0; k < n; ++k) {
    Sensor& s = sensors_[k];
    const double v = frame.distance_values[k];
    if (!std::isfinite(v)) continue;
    if (s.spec.sampling_period_s > 0) {
      const long long sample =
          static_cast<long long>(std::floor(frame.time_s / s.spec.sampling_period_s + 1e-9));
      if (sample == s.last_sample) continue;
      s.last_sample = sample;
    }
    const Pose2 sensor = robot_pose.compose(s.spec.mount);
    const bool nothing = s.table.nothing_seen(v, s.margin_m);
    double d = nothing ? std::max(0.0, s.table.max_range_m() - s.margin_m) : s.table.distance_m(v);
    const double stop = nothing ? 0.0 : config_.free_stop_sigmas * distance_sigma_m(s.spec, d);
    if (nothing && s.spec.type == DistanceSensorType::Sonar && !config_.sonar_clears_nothing_seen)
      continue;
    const bool sonar = s.spec.type == DistanceSensorType::Sonar;
    if (s.cone) {
      // A mean-reading cone whose off-axis rays meet a known wall short of the reading is a mix:
      // free space only (mean_cone_consistency).
      const bool mixed = !sonar && !nothing && known && config_.mean_cone_consistency &&
                         mixed_reading(s, sensor, d - stop - cell_m, *known);
      // A slanted surface reads long: the free space ends at a share of the reading
      // (mean_cone_free_share) as well as the free stop short of it.
      double cone_stop = sonar || nothing ? stop : stop + (1.0 - config_.mean_cone_free_share) * d;
      if (!sonar && known && config_.mean_cone_forward_bound && s.ray_rad.size() > 1) {
        // The forward bound: the axis's surface lies at most u out; free space stops the free
        // stop's sigmas of u's noise short of it (mean_cone_forward_bound). A "nothing seen"
        // reading too (its value, not the range it clears to): the axis may
        // meet a wall end while the rays beside it see nothing.
        const double read = nothing ? s.table.distance_m(v) : d;
        const double u = axis_bound_m(s, sensor, read, *known);
        const double margin = config_.free_stop_sigmas * distance_sigma_m(s.spec, read) /
                              s.ray_weight[static_cast<std::size_t>(s.axis_ray)];
        // The bound limits free space only; the reading's hit stays. Dropping the hits of
        // readings certainly beyond u (u + margin < reading) was measured and is not done: the
        // map's Free cells that make the bound are the ToF map's own, some of them inside walls
        // (false free), which lowers u, drops the walls' hits and lets the next readings clear
        // more of them; on map 1 every ToF run got stuck in the section-1 corridor at 0.04
        // explored, its side walls Free (docs/mapping.md, "Cone: the forward bound").
        if (nothing)
          d = std::clamp(u - margin, 0.0, d);
        else
          cone_stop = std::max(cone_stop, d - (u - margin));
      }
      const double beyond =
          sonar || nothing ? 0.0 : config_.mean_cone_hit_shift_sigmas * distance_sigma_m(s.spec, d);
      const std::size_t free_from = scan.free.size(), hits_from = scan.hits.size();
      add_cone_reading(
          scan, sensor.position, sensor.yaw, s.spec.aperture_rad, d, nothing, cone_stop, cell_m,
          sonar ? config_.cone_free_fraction
                : std::min(config_.cone_free_fraction, config_.mean_cone_hit_fraction),
          sonar ? config_.sonar_hit_fraction : (mixed ? -1.0 : config_.mean_cone_hit_fraction),
          beyond);
      // A confirmed surface close by, nearer than the reading's free space: the reading
      // overshoots it (mean_cone_block_log_odds); free space up to the surface only, no hit.
      if (!sonar && known && config_.mean_cone_block_log_odds > 0 &&
          clip_free_at_surfaces(scan, free_from, *known))
        scan.hits.resize(hits_from);
    } else
      add_ray_reading(scan, sensor.position, sensor.yaw, d, nothing, stop);
  }
  const int nl =
      std::min<int>(static_cast<int>(lidars_.size()), static_cast<int>(frame.lidar_scans.size()));
  for (int i = 0; i < nl; ++i) {
    if (i >= static_cast<int>(frame.lidar_fresh.size()) || !frame.lidar_fresh[i]) continue;
    const LidarSpec& spec = lidars_[i];
    const LidarScan& ls = frame.lidar_scans[i];
    const int beams = static_cast<int>(ls.ranges_m.size());
    if (config_.lidar_deskew && beams > 1 && spec.rate_hz > 0 && history_.size() > 1) {
      // Beam k was taken (beams - 1 - k) beam periods before the stamp (the last beam's time).
      const double period = 1.0 / (spec.rate_hz * beams);
      beam_poses_.resize(static_cast<std::size_t>(beams));
      for (int k = 0; k < beams; ++k)
        beam_poses_[static_cast<std::size_t>(k)] =
            pose_at(ls.stamp_s - (beams - 1 - k) * period).compose(spec.mount);
      add_lidar_scan(scan, robot_pose.compose(spec.mount), ls, spec, config_, &beam_poses_);
    } else {
      add_lidar_scan(scan, robot_pose.compose(spec.mount), ls, spec, config_);
    }
  }
}

void RobotInverseModel::insert_frame(OccupancyGrid& grid, const Pose2& robot_pose,
                                     const SensorFrame& frame) {
  scratch_.clear();
  add_frame(scratch_, robot_pose, frame, grid.cell_m(), &grid);
  grid.insert(scratch_);
}

}  // namespace swarmmap::mapping
