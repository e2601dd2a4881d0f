// How far the way ahead is clear, from the distance sensors: each forward-looking sensor's hit
// point (its lookup table inverted, from its mount on the body) counts when it lies inside the
// corridor the body sweeps driving straight on (|lateral| <= half_width_m); the clearance is the
// nearest such point's forward distance from the robot centre. A side sensor seeing a wall that
// the robot passes beside does not stop it; one seeing a robot crossing in front does.
#pragma once

#include <optional>
#include <vector>

#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "mapping/distance_sensor_model.hpp"
#include "mapping/obstacle_points.hpp"

namespace swarmmap::agent {

class FrontClearance {
 public:
  /// half_width_m: half the swept corridor (m), the body radius plus a margin. A reading is
  /// "nothing seen" by the map's own rule (mapping::point_nothing_seen_margin_m of `points`,
  /// the brain's behaviour.mapping settings): the VL53L0X's 0.301 m, the thesis's 0.01 m.
  FrontClearance(const RobotDescription& description, double half_width_m,
                 const mapping::ObstaclePointConfig& points);
  /// Nearest obstacle ahead in the swept corridor (m from the robot centre), or nullopt when
  /// no forward sensor sees anything there (a reading at the table's far end is "nothing").
  std::optional<double> operator()(const SensorFrame& frame) const;

 private:
  struct Sensor {
    int index;
    Pose2 mount;
    mapping::DistanceSensorModel model;
    double nothing_seen_margin_m;
  };
  std::vector<Sensor> sensors_;
  double half_width_;
};

}  // namespace swarmmap::agent
