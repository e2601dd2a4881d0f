#include "estimation/estimation_config.hpp"

#include "core/config_table.hpp"
#include "core/kind_registry.hpp"
#include "estimation/estimator_registry.hpp"

namespace swarmmap::estimation {

namespace {
const ConfigTable<ScanToMapConfig>& scan_table() {
  static const ConfigTable<ScanToMapConfig> t = [] {
    ConfigTable<ScanToMapConfig> x;
    x.flag(
        "enabled", [](auto& c) -> auto& { return c.enabled; },
        "match the recent range readings against the robot's own map and fuse the pose");
    x.number(
        "window_s", [](auto& c) -> auto& { return c.window_s; }, 0.05, 10.0,
        "readings gathered (odometry frame) into one local scan, matched once per window (s)");
    x.integer(
        "min_returns", [](auto& c) -> auto& { return c.min_returns; }, 3, 100000,
        "a window with fewer returns is not matched");
    x.number(
        "search_linear_m", [](auto& c) -> auto& { return c.search_linear_m; }, 0.0, 2.0,
        "half-width of the correlative search in x and y (m)");
    x.number(
        "search_angular_rad", [](auto& c) -> auto& { return c.search_angular_rad; }, 0.0, 1.0,
        "half-width of the correlative search in yaw (rad)");
    x.number(
        "min_score", [](auto& c) -> auto& { return c.min_score; }, 0.0, 1.0,
        "least mean likelihood of the returns at the refined match");
    x.number(
        "max_std_m", [](auto& c) -> auto& { return c.max_std_m; }, 1e-4, 10.0,
        "a pose direction is constrained when the match's sigma along it is at most this (m; "
        "yaw scaled by the returns' RMS range); the others are left to the EKF");
    x.flag(
        "fuse", [](auto& c) -> auto& { return c.fuse; },
        "false: matches are made and counted (metrics.json) but not fused into the EKF");
    return x;
  }();
  return t;
}

const ConfigTable<EstimationConfig>& table() {
  static const ConfigTable<EstimationConfig> t = [] {
    ConfigTable<EstimationConfig> x;
    x.choice(
        "kind", [](auto& c) -> auto& { return c.kind; }, kind_choices(estimator_kinds()),
        "the estimator (see the kinds below)");
    x.choice(
        "dead_reckoning", [](auto& c) -> auto& { return c.dead_reckoning; },
        std::vector<std::pair<std::string, DeadReckoningMode>>{
            {"segment", DeadReckoningMode::Segment}, {"continuous", DeadReckoningMode::Continuous}},
        "kind thesis: apply the equations at each node (the text) or every step");
    // The EKF's settings are written back only for kind ekf, so the resolved file of the other
    // kinds stays as it was.
    auto ekf_number = [&x](const char* key, double EstimationConfig::*member, double lo, double hi,
                           const char* meaning) {
      x.custom(
          key, fmt::format("[{}, {}]", lo, hi), meaning,
          [key, member, lo, hi](ConfigNode& n, EstimationConfig& c) {
            // Read strictly: an EKF setting on another kind would be silently ignored.
            if (n.has(key) && c.kind != "ekf")
              throw n.at(key).error(fmt::format("applies to kind ekf only (kind is '{}')", c.kind));
            c.*member = n.get_in_range(key, c.*member, lo, hi);
          },
          [key, member](const EstimationConfig& c, YAML::Node& n) {
            if (c.kind == "ekf") n[key] = c.*member;
          });
    };
    ekf_number("ekf_wheel_travel_variance_m2_per_m",
               &EstimationConfig::ekf_wheel_travel_variance_m2_per_m, 0.0, 1.0,
               "kind ekf: the variance the brain believes each wheel's travel has per metre "
               "rolled (m^2/m)");
    ekf_number("ekf_compass_sigma_rad", &EstimationConfig::ekf_compass_sigma_rad, 0.0, 3.2,
               "kind ekf: the compass heading's sigma (rad); 0 = the profile's compass noise, "
               "at least 0.0087 rad");
    x.custom(
        "scan_to_map", "a map (keys below)",
        "kind ekf: pose updates from matching the recent range readings against the robot's map "
        "(docs/estimation.md)",
        [](ConfigNode& n, EstimationConfig& c) {
          if (!n.has("scan_to_map")) return;
          ConfigNode s = n.at("scan_to_map");
          if (c.kind != "ekf")
            throw s.error(fmt::format("applies to kind ekf only (kind is '{}')", c.kind));
          c.scan_to_map = scan_table().read_map(s, c.scan_to_map);
        },
        [](const EstimationConfig& c, YAML::Node& n) {
          if (c.kind == "ekf") n["scan_to_map"] = scan_table().to_yaml(c.scan_to_map);
        });
    // The SLAM settings, read strictly the same way, written back only for kind slam.
    auto only_slam = [](ConfigNode& n, const EstimationConfig& c, const char* key) {
      if (n.has(key) && c.kind != "slam")
        throw n.at(key).error(fmt::format("applies to kind slam only (kind is '{}')", c.kind));
    };
    auto slam_number = [&x, only_slam](const char* key, double EstimationConfig::*member, double lo,
                                       double hi, const char* meaning) {
      x.custom(
          key, fmt::format("[{}, {}]", lo, hi), meaning,
          [key, member, lo, hi, only_slam](ConfigNode& n, EstimationConfig& c) {
            only_slam(n, c, key);
            c.*member = n.get_in_range(key, c.*member, lo, hi);
          },
          [key, member](const EstimationConfig& c, YAML::Node& n) {
            if (c.kind == "slam") n[key] = c.*member;
          });
    };
    auto slam_integer = [&x, only_slam](const char* key, int EstimationConfig::*member, int lo,
                                        int hi, const char* meaning) {
      x.custom(
          key, fmt::format("{} .. {}", lo, hi), meaning,
          [key, member, lo, hi, only_slam](ConfigNode& n, EstimationConfig& c) {
            only_slam(n, c, key);
            c.*member = n.get_int_in_range(key, c.*member, lo, hi);
          },
          [key, member](const EstimationConfig& c, YAML::Node& n) {
            if (c.kind == "slam") n[key] = c.*member;
          });
    };
    slam_number("slam_resolution_m", &EstimationConfig::slam_resolution_m, 0.005, 0.5,
                "kind slam: cell of the submaps scans are matched against (m)");
    slam_number("slam_voxel_m", &EstimationConfig::slam_voxel_m, 0.0, 0.5,
                "kind slam: a scan's returns are averaged per square voxel of this edge before "
                "matching (m); 0 = every return");
    slam_number("slam_keyframe_distance_m", &EstimationConfig::slam_keyframe_distance_m, 0.01, 10.0,
                "kind slam: a keyframe (graph node, map input) after this much travel (m)");
    slam_number("slam_keyframe_angle_rad", &EstimationConfig::slam_keyframe_angle_rad, 0.01, 3.2,
                "kind slam: ... or after this much turning (rad)");
    slam_number("slam_search_window_m", &EstimationConfig::slam_search_window_m, 0.0, 2.0,
                "kind slam: half-width in x and y of each scan's correlative search around the "
                "odometry's prediction (m); 0 = refinement from the prediction only");
    slam_number("slam_search_window_rad", &EstimationConfig::slam_search_window_rad, 0.0, 3.2,
                "kind slam: ... and in yaw (rad)");
    slam_integer("slam_submap_keyframes", &EstimationConfig::slam_submap_keyframes, 2, 100000,
                 "kind slam: keyframes per submap");
    slam_integer("slam_optimize_every_n_nodes", &EstimationConfig::slam_optimize_every_n_nodes, 1,
                 100000, "kind slam: the pose graph is optimised every this many keyframes");
    slam_number("slam_odometry_translation_noise",
                &EstimationConfig::slam_odometry_translation_noise, 0.0, 1.0,
                "kind slam: std of the odometry's travel per metre, a fraction (the graph's "
                "odometry edges)");
    slam_number("slam_odometry_rotation_noise", &EstimationConfig::slam_odometry_rotation_noise,
                0.0, 1.0, "kind slam: std of the odometry's yaw per radian turned, a fraction");
    slam_number(
        "slam_max_scan_turn_rad", &EstimationConfig::slam_max_scan_turn_rad, 0.0, 7.0,
        "kind slam: a scan during which the robot turned more than this (rad) is "
        "neither matched nor kept; the odometry carries the pose across it; 0 = every scan");
    x.custom(
        "slam_odometry_prior", "true | false",
        "kind slam: fuse each scan's match with the odometry's prediction by their information "
        "(false: the match alone, as the replay)",
        [only_slam](ConfigNode& n, EstimationConfig& c) {
          only_slam(n, c, "slam_odometry_prior");
          c.slam_odometry_prior = n.get<bool>("slam_odometry_prior", c.slam_odometry_prior);
        },
        [](const EstimationConfig& c, YAML::Node& n) {
          if (c.kind == "slam") n["slam_odometry_prior"] = c.slam_odometry_prior;
        });
    x.custom(
        "slam_odometry_compass", "true | false",
        "kind slam: the odometry under the graph fuses the compass (an EKF as kind ekf); "
        "false: wheels and gyro only",
        [only_slam](ConfigNode& n, EstimationConfig& c) {
          only_slam(n, c, "slam_odometry_compass");
          c.slam_odometry_compass = n.get<bool>("slam_odometry_compass", c.slam_odometry_compass);
        },
        [](const EstimationConfig& c, YAML::Node& n) {
          if (c.kind == "slam") n["slam_odometry_compass"] = c.slam_odometry_compass;
        });
    x.custom(
        "slam_loop_closure", "true | false",
        "kind slam: search older submaps for loop closures (false: local SLAM and odometry)",
        [only_slam](ConfigNode& n, EstimationConfig& c) {
          only_slam(n, c, "slam_loop_closure");
          c.slam_loop_closure = n.get<bool>("slam_loop_closure", c.slam_loop_closure);
        },
        [](const EstimationConfig& c, YAML::Node& n) {
          if (c.kind == "slam") n["slam_loop_closure"] = c.slam_loop_closure;
        });
    slam_number("slam_map_tolerance_m", &EstimationConfig::slam_map_tolerance_m, 0.0, 1.0,
                "kind slam: keyframes moved by more than this at their farthest return (m) make "
                "the robot's map stale: it is rebuilt from the keyframes at their new poses");
    return x;
  }();
  return t;
}
}  // namespace

EstimationConfig read_estimation_config(ConfigNode n) {
  return table().read_map(n);
}

YAML::Node to_yaml(const EstimationConfig& c) {
  return table().to_yaml(c);
}

std::string estimation_keys_markdown() {
  std::string md = table().markdown(EstimationConfig{}, "estimation.");
  md += "\nKinds:\n\n";
  for (const EstimatorKind& k : estimator_kinds())
    md += fmt::format("- `{}`: {}\n", k.name, k.meaning);
  return md;
}

std::string scan_to_map_keys_markdown() {
  return scan_table().markdown(ScanToMapConfig{}, "estimation.scan_to_map.");
}

}  // namespace swarmmap::estimation
