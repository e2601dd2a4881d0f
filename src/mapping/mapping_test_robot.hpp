// Test fixture: the thesis robot's six laser distance sensors (FACTS.md section 2), built in code
// so the mapping tests do not depend on the profile loaders.
#pragma once

#include "core/angle.hpp"
#include "core/robot_description.hpp"

namespace swarmmap::mapping::testing {

inline RobotDescription thesis_robot() {
  RobotDescription d;
  d.name = "thesis-test";
  d.point_correction_m = 0.04;  // the thesis profiles' point_correction_m
  const double deg[6] = {0, -45, -90, 180, 90, 45};
  for (int k = 0; k < 6; ++k) {
    DistanceSensorSpec s;
    s.name = "ds_" + std::to_string(k);
    s.mount = Pose2(Vec2::from_angle(deg2rad(deg[k])) * 0.08, deg2rad(deg[k]));
    s.lookup_table = {{0.0, 0.0, 0.0}, {2.0, 200.0, 0.0}};
    s.type = DistanceSensorType::Laser;
    d.distance_sensors.push_back(s);
  }
  return d;
}

}  // namespace swarmmap::mapping::testing
