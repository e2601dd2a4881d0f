// Inverse sensor models: what one reading says about the cells around the sensor, as hits and
// free segments of a ScanUpdate (map frame, m). After Thrun, Burgard & Fox, Probabilistic
// Robotics, sec. 9.2 and table 9.2: cells nearer than the reading are free, the cells at the
// reading are occupied, cells beyond are not touched. Here free space stops free_stop_m short of
// the reading (the caller passes k sigma of the range noise) so that noise does not wipe out the
// wall it measured, and the occupied part is the reading's cell (a ray) or arc (a cone).
//
// "Nothing seen" (the reading at the far end of the sensor's range, or a lidar beam with no
// return) clears free space out to the range less a margin and marks nothing occupied.
#pragma once

#include <utility>
#include <vector>

#include "core/pose2.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "mapping/distance_sensor_model.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::mapping {

/// A single ray (the thesis's lasers, one lidar beam) from `origin` along `angle_rad` (map frame).
/// A hit at range_m: the cell there is a hit, the segment to range_m - free_stop_m is free.
/// nothing_seen: the segment to range_m is free and nothing is hit (the caller has already taken
/// the margin off range_m).
void add_ray_reading(ScanUpdate& scan, Vec2 origin, double angle_rad, double range_m,
                     bool nothing_seen, double free_stop_m);

/// A cone (sonar, VL53L0X/VL53L1X time of flight) of full angle aperture_rad about axis_rad: rays
/// fanned over the aperture so that their ends lie at most half a cell apart at range_m; each
/// ray's end is a hit (together: the occupied arc), and the rays within free_fraction of the
/// aperture (plus the axis) are free up to range_m - free_stop_m. nothing_seen: the same rays
/// free to range_m, no hit. hit_fraction: only the rays within that share of the aperture (and
/// the axis) put a hit: the occupied arc narrows to where the reading places the surface; a
/// negative hit_fraction puts no hit at all (free space only). hit_beyond_m: the hits lie that
/// far beyond range_m (the free space still ends at range_m - free_stop_m).
void add_cone_reading(ScanUpdate& scan, Vec2 origin, double axis_rad, double aperture_rad,
                      double range_m, bool nothing_seen, double free_stop_m, double cell_m,
                      double free_fraction = 1.0, double hit_fraction = 1.0,
                      double hit_beyond_m = 0.0);

struct InverseModelConfig {
  /// Free space ends this many sigma of the range noise before a reading (Thrun et al.'s alpha/2):
  /// at 2 sigma a reading longer than the truth clears the surface's cell only 2.3 % of the time.
  double free_stop_sigmas = 2.0;
  /// "Nothing seen" margin: this many sigma of the range noise at the sensor's largest range
  /// (issue 14 item 10: 3 sigma at the table's maximum).
  double nothing_seen_sigmas = 3.0;
  /// A lidar run of beams with no return is "nothing seen" only when the returns on both sides
  /// of it reach at least this share of the maximum range (open space going on into the run).
  /// Otherwise it is taken for an obstacle under the minimum range (an RPLidar reads nothing
  /// under 0.15 m: a wall beside the robot, a wall's end, a box corner) and not cleared.
  double lidar_open_fraction = 0.5;
  /// Share of a cone's aperture whose rays clear free space (the occupied arc keeps the whole
  /// aperture; the axis always clears). A multi-ray generic sensor (the VL53L0X ring) reads the
  /// Gaussian-weighted MEAN of its rays (docs/sensors.md), not the nearest, so a wall nearer than
  /// the reading at the cone's edge is possible; clearing only the middle half keeps the cone
  /// from erasing it (docs/mapping.md has the measured effect). A mean-reading cone (below)
  /// clears no wider than its occupied arc, min(this, mean_cone_hit_fraction): its hits and its
  /// misses fall on the same rays, so a thin wall its outer rays graze is not erased by rays
  /// that never hit it (docs/exploration.md, "Measured").
  double cone_free_fraction = 0.5;
  /// Share of a mean-reading cone's aperture (a generic or infra-red sensor with several rays,
  /// the VL53L0X ring; not a sonar) whose ray ends are the occupied arc. Such a sensor's reading
  /// is the Gaussian-weighted mean of its rays' distances, so it places a surface at the reading
  /// only near the axis; at the cone's edges the surface may lie anywhere nearer or farther (a
  /// wall seen at a slant, a corner), and a full 25 deg arc lays walls across open space (a
  /// 0.33 m corridor's free band pinched shut for the explorer). 0.25 is the central ray's share
  /// of the VL53L0X profile's fan (5 rays, 4 gaps: the rays half a gap either side of the axis).
  /// A sonar's arc is sonar_hit_fraction.
  double mean_cone_hit_fraction = 0.25;
  /// Whether a mean-reading cone's occupied arc is checked against the map it is added to
  /// (RobotInverseModel::add_frame given the grid). The reading is the weighted mean of the
  /// fan's ray distances; if one of the sensor's off-axis rays meets a cell the map already holds
  /// Occupied nearer than the reading (less the free stop and one cell), that ray's distance is
  /// shorter than the reading, so the other rays' are longer: the reading is a mix (a corridor's
  /// side walls at the fan's edges and open space on the axis: the mean lies in mid-corridor)
  /// and puts no hit. Its free space along the axis stays (the axis reads at least as far).
  bool mean_cone_consistency = true;
  /// A mean-reading cone's hit is put this many sigma of its range noise (distance_sigma_m)
  /// beyond the reading; its free space still ends free_stop_sigmas short of the reading. The
  /// short readings of a noisy cone otherwise lay hits in front of the surface where almost no
  /// free ray reaches (free space stops 2 sigma short), a band as thick as the noise (3-5 % of
  /// the range for the VL53L0X); one sigma beyond puts the mean hit on the surface's far side
  /// of the reading. Measured on thesis map 1 (docs/exploration.md, "Measured"): without it the
  /// ToF return to start reached the start in 1 of 5 seeds, with it 3 of 5. 0 = at the reading.
  double mean_cone_hit_shift_sigmas = 1.0;
  /// A mean-reading cone's free space ends at this share of its reading, less the free stop
  /// (1 = only the free stop). The reading is the weighted mean of the fan's rays; on a surface
  /// seen at a slant the far half of the fan reads longer than the near half shortens (1/cos),
  /// so the mean lies beyond the axis's surface: by 9 % at 60 deg of incidence and 27 % at 70
  /// deg for the VL53L0X profile's 5 rays. On thesis map 1 (ToF seed 4, every recorded reading)
  /// the axis free ray of 17 % of the readings with a hit passed the true surface, three in four
  /// of those at 60-80 deg, and their misses cleared the 0.08 m walls through (docs/mapping.md,
  /// "Cone").
  double mean_cone_free_share = 1.0;
  /// A mean-reading cone's free rays stop at a cell of the map (the grid add_frame is given)
  /// that holds at least this log-odds (hundredths; 0 = off) and lies within
  /// mean_cone_block_range_m of the sensor, and such a reading puts no hit: a wall end on the
  /// axis with open space beside it reads the rays' mean, far beyond it, and its misses erase
  /// the end the robot is about to pass. Limited to short range because at any range a false
  /// hit the front cone lays down a corridor (a mixed reading before the side walls are known)
  /// reaches the threshold within two readings and then shadowed the corridor for good
  /// (measured unlimited at 170: every map-1 seed ended `explored` at 0.027).
  int mean_cone_block_log_odds = 0;
  double mean_cone_block_range_m = 0.3;
  /// A mean-reading cone's free space is bounded by what its reading allows the axis, given the
  /// map add_frame is handed (the forward model of the mean reading). The reading is
  /// d = sum_i w_i d_i over the sensor's own rays and weights (docs/sensors.md: Webots
  /// `generic`, a ray that hits nothing counting as the table's range), and every ray reads at
  /// least as far as the map already holds it Free (f_i), so the axis ray's surface lies at most
  /// at u = (d - sum_{i != axis} w_i f_i) / w_axis. The free rays stop free_stop_sigmas sigma of
  /// u's noise (sigma(d) / w_axis) short of u when that is nearer than the usual free stop (a
  /// wall end or a thin wall seen at a slant on the axis, far floor beside it: the mean reads
  /// beyond the axis's surface). A "nothing seen" reading is bounded the same way (from its
  /// value). Only free space is limited; the hit stays. Nothing is assumed about rays the map
  /// does not know (f_i = 0), so on a fresh map the cone is as without the bound.
  /// docs/mapping.md, "Cone: the forward bound".
  bool mean_cone_forward_bound = true;
  /// Whether a sonar's "nothing seen" clears its cone. Off by default: a sonar whose echo is lost
  /// (incidence above 22.5 deg, docs/sensors.md) reads exactly what "nothing there" reads, so
  /// clearing on it erases every wall seen obliquely.
  bool sonar_clears_nothing_seen = false;
  /// Share of a sonar cone's aperture whose ray ends are its occupied arc (1 = the whole arc).
  /// A sonar reads the nearest echo within 22.5 deg of incidence, so its surface touches the
  /// arc at one ray; the whole 15 deg arc lays hits sideways into free space wherever the cone
  /// sweeps past a wall's end or a box corner (streaks that close the way back to the start:
  /// docs/mapping.md, "The sonar return to start"). 0.25 is the central ray's share of a 5-ray
  /// fan, the same rule as mean_cone_hit_fraction.
  double sonar_hit_fraction = 0.25;
  /// Whether a robot with a lidar also maps with its distance sensors. Off by default: on thesis
  /// map 1 the VL53L0X cones' errors cost the lidar's map more than they add (docs/mapping.md).
  bool distance_sensors_with_lidar = false;
  /// Motion compensation of lidar scans: each beam is cast from the robot's pose at the time
  /// it was taken (the beam's time from the scan's stamp, rate_hz and points_per_scan; the pose
  /// interpolated between the poses add_frame was given), not all from the pose at the scan's
  /// end. An RPLidar turn lasts 0.18 s; a 3pi+ turning at 5 rad/s meanwhile turns 52 deg, and a
  /// scan cast from one pose then lays its walls across open space (docs/exploration.md).
  bool lidar_deskew = true;
};

/// Sigma (m) of a distance sensor's reading at distance d (m): the table's relative noise times
/// the value at d, turned into distance by the slope of the table segment holding d (Webots:
/// value * (1 + noise * N(0, 1))).
double distance_sigma_m(const DistanceSensorSpec& spec, double d);
/// The "nothing seen" margin (m) of a distance sensor: `sigmas` sigma at the table's largest
/// distance plus one value quantum (resolution) turned into distance. VL53L0X table of the
/// pololu-3pi-plus profile: 3 x 5 % x 2 m = 0.30 m; thesis sonar 0.03 m; thesis lasers 0 (no
/// noise), 0.01 m on ds_4 (resolution 1 cm).
double nothing_seen_margin_m(const DistanceSensorSpec& spec, double sigmas);
/// Sigma (m) of a lidar range r: the simulator's r + abs N + rel r N, sqrt(abs^2 + (rel r)^2).
double lidar_sigma_m(const LidarSpec& spec, double r);

/// A whole LidarScan taken at sensor_pose (map frame; the scan's angles are in the sensor frame).
/// Finite ranges are hits. A run of beams with no return is cleared to max_range - 3 sigma
/// (config.nothing_seen_sigmas) when the beams bounding it returned at least
/// lidar_open_fraction x max_range (or when no beam returned at all), else left alone.
/// `beam_poses`, when given (one per range), are the sensor poses at each beam's time (motion
/// compensation); sensor_pose is then unused.
void add_lidar_scan(ScanUpdate& scan, const Pose2& sensor_pose, const LidarScan& lidar,
                    const LidarSpec& spec, const InverseModelConfig& config = {},
                    const std::vector<Pose2>* beam_poses = nullptr);

/// The inverse models of a robot's sensors, from its RobotDescription: each distance sensor by
/// its type (a laser, or one ray, as a ray; a sonar or a generic/infra-red sensor with several
/// rays as a cone of its aperture) through its lookup table, and each lidar.
class RobotInverseModel {
 public:
  /// Errors when a lookup table cannot be inverted (see DistanceSensorModel) or a config value is
  /// negative.
  explicit RobotInverseModel(const RobotDescription& description, InverseModelConfig config = {});

  /// Adds one frame's readings taken at robot_pose (map frame) to `scan` (which it does not
  /// clear). A distance sensor's value is used at most once per sampling period (a held value is
  /// not new evidence), and not at all on a robot with a lidar unless distance_sensors_with_lidar;
  /// a lidar scan when its lidar_fresh flag is set. cell_m sets the cone's ray density.
  /// `known`, when given, is the map the scan goes into, as it stands before this frame: the
  /// mean-reading cones' consistency check (mean_cone_consistency) reads it.
  void add_frame(ScanUpdate& scan, const Pose2& robot_pose, const SensorFrame& frame, double cell_m,
                 const OccupancyGrid* known = nullptr);
  /// add_frame into an internal ScanUpdate, then grid.insert(): one scan, one update per cell.
  void insert_frame(OccupancyGrid& grid, const Pose2& robot_pose, const SensorFrame& frame);

  /// The "nothing seen" margin of distance sensor k (m), see nothing_seen_margin_m().
  double nothing_seen_margin_m(int k) const { return sensors_[k].margin_m; }
  int distance_sensor_count() const { return static_cast<int>(sensors_.size()); }

 private:
  struct Sensor {
    DistanceSensorSpec spec;
    DistanceSensorModel table;
    bool cone = false;
    double margin_m = 0.0;
    long long last_sample = -1;  ///< sampling period index last used
    /// The sensor's rays (offsets from its axis, rad) and their normalised weights, as the
    /// simulator spreads them (docs/sensors.md), and the ray nearest the axis.
    std::vector<double> ray_rad, ray_weight;
    int axis_ray = 0;
  };
  InverseModelConfig config_;
  std::vector<Sensor> sensors_;
  std::vector<LidarSpec> lidars_;
  ScanUpdate scratch_;
  // Recent (time, robot pose) pairs given to add_frame, oldest first, for motion compensation.
  std::vector<std::pair<double, Pose2>> history_;
  std::vector<Pose2> beam_poses_;
  Pose2 pose_at(double t_s) const;
  bool mixed_reading(const Sensor& s, const Pose2& sensor, double reach_m,
                     const OccupancyGrid& known) const;
  /// The forward bound of a mean reading d (mean_cone_forward_bound): the farthest the axis
  /// ray's surface can lie (m from the sensor) given how far `known` holds each other ray Free.
  double axis_bound_m(const Sensor& s, const Pose2& sensor, double d,
                      const OccupancyGrid& known) const;
  /// Cuts the free segments scan.free[from..] at the first cell of `known` within
  /// mean_cone_block_range_m of their start holding >= mean_cone_block_log_odds; true when one
  /// was cut.
  bool clip_free_at_surfaces(ScanUpdate& scan, std::size_t from, const OccupancyGrid& known) const;
};

}  // namespace swarmmap::mapping
