#include "mapping/map_config.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/config_table.hpp"
#include "core/kind_registry.hpp"
#include "mapping/map_registry.hpp"

namespace swarmmap::mapping {

namespace {
const ConfigTable<MapConfig>& table() {
  static const ConfigTable<MapConfig> t = [] {
    std::vector<std::pair<std::string, std::string>> subsets;
    for (const char* s : {"ds0", "ds024", "ds015", "front5", "all"}) subsets.emplace_back(s, s);
    ConfigTable<MapConfig> x;
    x.choice(
        "kind", [](auto& c) -> auto& { return c.kind; }, kind_choices(map_kinds()),
        "the map kind (see below)");
    x.choice(
        "sensors", [](auto& c) -> auto& { return c.sensors; }, subsets,
        "the distance sensors that make points (thesis subsets)");
    // Unset (NaN) = the profile's (ObstaclePointConfig); written back only when set, which
    // runner/scenario.cpp does when every robot's profile gives the same value.
    auto from_profile = [&x](const char* key, double ObstaclePointConfig::*field,
                             const char* meaning) {
      x.custom(
          key, "[0, 1]; default: the profile's", meaning,
          [key, field](ConfigNode& n, MapConfig& c) {
            if (!n.has(key)) return;
            c.points.*field = n.get_in_range(key, 0.0, 0.0, 1.0);
          },
          [key, field](const MapConfig& c, YAML::Node& n) {
            if (!std::isnan(c.points.*field)) n[key] = c.points.*field;
          });
    };
    from_profile("ring_radius_m", &ObstaclePointConfig::ring_radius_m,
                 "added to each sensor distance (m); unset: each sensor's mount distance from the "
                 "centre (0.08 on the thesis robot)");
    from_profile("correction_m", &ObstaclePointConfig::correction_m,
                 "subtracted from each distance (m); unset: the profile's point_correction_m "
                 "(the thesis profiles' 4 cm, 0 elsewhere)");
    x.flag(
        "skip_nothing_seen", [](auto& c) -> auto& { return c.points.skip_nothing_seen; },
        "a reading at the table's far end makes no point");
    x.number(
        "nothing_seen_margin_m", [](auto& c) -> auto& { return c.points.nothing_seen_margin_m; },
        0.0, 1.0, "\"nothing seen\" = distance >= table max - this (m)");
    x.integer(
        "every_steps", [](auto& c) -> auto& { return c.every_steps; }, 1, 1000000,
        "insert readings every N control steps");
    x.number(
        "cell_m", [](auto& c) -> auto& { return c.cell_m; }, 1e-3, 10.0,
        "the thesis workspace matrix's cell (m)");
    x.custom(
        "grid_cell_m", "> 0, <= 1",
        "kind occupancy_grid: the log-odds grid's cell edge (m; 0.025 for the 3pi+)",
        [](ConfigNode& n, MapConfig& c) {
          if (!n.has("grid_cell_m")) return;
          const ConfigNode v = n.at("grid_cell_m");
          const double d = v.as<double>();
          if (!(d > 0.0) || d > 1.0)
            throw v.error(fmt::format("grid_cell_m must be > 0 and <= 1 m, got {}", d));
          c.grid_cell_m = d;
        },
        [](const MapConfig& c, YAML::Node& n) { n["grid_cell_m"] = c.grid_cell_m; });
    x.flag(
        "footprint_free", [](auto& c) -> auto& { return c.footprint_free; },
        "kind occupancy_grid: the cells under the robot's body are marked free every step");
    return x;
  }();
  return t;
}
}  // namespace

MapConfig read_map_config(ConfigNode n) {
  MapConfig c = table().read_map(n);
  c.points.sensors = sensor_subset(c.sensors);
  return c;
}

YAML::Node to_yaml(const MapConfig& c) {
  return table().to_yaml(c);
}

std::string map_keys_markdown() {
  std::string md = table().markdown(MapConfig{}, "mapping.");
  md += "\nKinds:\n\n";
  for (const MapKind& k : map_kinds()) md += fmt::format("- `{}`: {}\n", k.name, k.meaning);
  return md;
}

}  // namespace swarmmap::mapping
