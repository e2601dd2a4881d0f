// A Webots Robot node as a PlacedRobot: its pose in the world and a RobotDescription (body
// radius, wheels, distance sensors, compass, GPS) in the REP-103 body frame (x forward, y left).
//
// Forward direction: Webots does not define one. A wheel on a HingeJoint with axis a (robot
// frame) turning at positive speed rolls the robot along a x up, so that is taken as forward
// (the thesis robot: axis (1, 0, 0), forward = -y, FACTS.md section 2). Without hinge wheels the
// Webots body +x is forward. Body radius: the largest horizontal reach of the vertical Cylinder
// and Box bounding objects of the robot and its non-joint Solids (the thesis robot: 0.078 m).
#pragma once

#include <string>
#include <vector>

#include "world/affine3.hpp"
#include "world/wbt_fields.hpp"
#include "world/world.hpp"

namespace swarmmap::world {

/// `world_from_robot` is the Robot node's full transform into the ENU world.
PlacedRobot read_wbt_robot(const wbt::Node& robot, const Affine3& world_from_robot,
                           const wbt::Conventions& conv, std::vector<std::string>& warnings);

}  // namespace swarmmap::world
