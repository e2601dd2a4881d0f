#include "mapping/map_registry.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/kind_registry.hpp"
#include "mapping/occupancy_grid_map.hpp"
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
      {"occupancy_grid",
       "a log-odds occupancy grid (grid_cell_m cells) fed by the robot's inverse sensor models, "
       "free space included; unknown plans as free, occupied is blocked",
       [](const RobotDescription& d, const MapConfig& c) -> std::unique_ptr<Map> {
         OccupancyGridConfig g;
         g.cell_m = c.grid_cell_m;
         return std::make_unique<OccupancyGridMap>(d, g, InverseModelConfig{},
                                                   c.footprint_free ? d.body_radius_m : 0.0);
       }},
  };
  return kinds;
}

std::unique_ptr<Map> make_map(const RobotDescription& d, const MapConfig& c) {
  return kind_named(map_kinds(), c.kind, "mapping").make(d, c);
}

}  // namespace swarmmap::mapping
