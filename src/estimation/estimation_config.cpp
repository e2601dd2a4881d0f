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
