#include "mapping/map_registry.hpp"

#include "core/kind_registry.hpp"
#include "mapping/point_map.hpp"

namespace swarmmap::mapping {

const std::vector<MapKind>& map_kinds() {
  static const std::vector<MapKind> kinds{
      {"points",
       "the thesis's obstacle points: one point per reading at the estimated pose, no free space",
       [](const RobotDescription& d, const MapConfig& c) -> std::unique_ptr<Map> {
         ObstaclePointConfig p = c.points;
         p.sensors = sensor_subset(c.sensors);
         return std::make_unique<PointMap>(d, p);
       }},
  };
  return kinds;
}

std::unique_ptr<Map> make_map(const RobotDescription& d, const MapConfig& c) {
  return kind_named(map_kinds(), c.kind, "mapping").make(d, c);
}

}  // namespace swarmmap::mapping
