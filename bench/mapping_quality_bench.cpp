// Not a timing benchmark: how good each profile's grid is on thesis map 1, the figures in
// docs/mapping.md ("Map quality per profile"). Random collision-free poses (seed 1) over the whole
// map, one SensorFrame each, read by the simulator's own devices (sim::DistanceSensor with its
// noise; the lidar ray-cast with the profile's range noise), inserted with the default
// RobotInverseModel at the true pose in the robot's frame, scored with eval::score_map.
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "core/rng.hpp"
#include "eval/map_score.hpp"
#include "mapping/inverse_sensor_model.hpp"
#include "sim/distance_sensor.hpp"
#include "sim/ray_caster.hpp"
#include "sim/robot_profile.hpp"
#include "sim/static_geometry.hpp"
#include "world/load_world.hpp"

using namespace swarmmap;

int main() {
  const world::World w =
      world::load_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml").world;
  const sim::StaticGeometry g(w);
  const sim::RayCaster caster(g, 0.25);
  const Vec2 start{-2.31867, -2.11749};  // the thesis start: the robot frame's origin
  std::printf("%-26s %6s %8s %9s %7s %8s %10s %10s\n", "profile", "frames", "accuracy", "precision",
              "recall", "explored", "false_free", "false_occ");
  for (const std::string prof :
       {"thesis-webots", "thesis-webots-sonar", "pololu-3pi-plus", "pololu-3pi-plus-nobound",
        "pololu-3pi-plus-lidar", "pololu-3pi-plus-lidar+tof"}) {
    const bool with_tof = prof == "pololu-3pi-plus-lidar+tof";
    // The ToF ring without the mean reading's forward bound (mean_cone_forward_bound off).
    const bool no_bound = prof == "pololu-3pi-plus-nobound";
    const RobotDescription d = sim::load_robot_profile_named(with_tof   ? "pololu-3pi-plus-lidar"
                                                             : no_bound ? "pololu-3pi-plus"
                                                                        : prof)
                                   .description;
    std::vector<sim::DistanceSensor> ds;
    for (const auto& s : d.distance_sensors) ds.emplace_back(s);
    for (int frames : {200, 2000}) {
      mapping::InverseModelConfig mc;
      mc.distance_sensors_with_lidar = with_tof;
      mc.mean_cone_forward_bound = !no_bound;
      // Independent random poses, each scan taken at one pose: nothing to compensate. With
      // deskew on, every scan (stamp 0) was cast from the first frame's pose.
      mc.lidar_deskew = false;
      mapping::RobotInverseModel model(d, mc);
      mapping::OccupancyGrid grid;
      Rng rng(1);
      for (int n = 0; n < frames;) {
        const Vec2 p{rng.uniform(-2.45, 2.45), rng.uniform(-2.45, 2.45)};
        if (g.overlapping_obstacle(p, d.body_radius_m + 0.02)) continue;
        const Pose2 pose(p, rng.uniform(-kPi, kPi));
        SensorFrame f;
        f.time_s = n;  // one second apart: every reading is a new sample
        for (const auto& s : ds)
          f.distance_values.push_back(s.measure(pose, caster, -1, rng).value);
        for (const LidarSpec& ls : d.lidars) {
          LidarScan sc;
          sc.angle_min_rad = -kPi;
          sc.angle_increment_rad = kTwoPi / ls.points_per_scan;
          sc.max_range_m = ls.max_range_m;
          sim::RayHit hit;
          for (int k = 0; k < ls.points_per_scan; ++k) {
            float r = std::numeric_limits<float>::infinity();
            const Vec2 dir =
                Vec2::from_angle(pose.yaw + sc.angle_min_rad + k * sc.angle_increment_rad);
            if (caster.cast(p, dir, ls.max_range_m, ls.height_m, -1, hit) &&
                hit.distance_m >= ls.min_range_m)
              r = static_cast<float>(
                  std::max(0.0, hit.distance_m + ls.range_noise_m * rng.normal() +
                                    ls.range_noise_rel * hit.distance_m * rng.normal()));
            sc.ranges_m.push_back(r);
          }
          f.lidar_scans.push_back(std::move(sc));
          f.lidar_fresh.push_back(true);
        }
        model.insert_frame(grid, Pose2(p - start, pose.yaw), f);
        ++n;
      }
      // The truth on the grid's lattice (anchored at the frame origin, `start` in the world).
      const eval::MapTruth truth =
          eval::make_map_truth(w, grid.cell_m(), std::vector<Vec2>{start}, start);
      const eval::MapScore s = eval::score_map(truth, grid.snapshot(), Pose2(start, 0.0));
      std::printf("%-26s %6d %8.4f %9.3f %7.3f %8.3f %10lld %10lld\n", prof.c_str(), frames,
                  s.map_accuracy, s.occupied_precision, s.occupied_recall, s.explored_fraction,
                  static_cast<long long>(s.false_free_cells),
                  static_cast<long long>(s.false_occupied_cells));
    }
  }
}
