// The World of a Webots .wbt file. Understood (Webots R2023a reference manual semantics):
// WorldInfo.coordinateSystem ("ENU"; "NUE" and pre-R2022a files converted to ENU),
// RectangleArena, Wall, WoodenBox, Solid (obstacle = its boundingObject: Box, Cylinder, Sphere,
// Capsule, or Shape/Transform/Pose/Group of them), Transform/Pose/Group nesting, DEF/USE, Robot
// (-> World::robots and a start per robot; see wbt_robot.hpp). Visual-only nodes (Viewpoint,
// backgrounds, lights, Shapes outside a boundingObject) are skipped silently; everything else not
// understood is skipped with a warning "file:line: what", never guessed.
#pragma once

#include <string>
#include <vector>

#include "world/wbt_parser.hpp"
#include "world/world.hpp"

namespace swarmmap::world {

World read_wbt_world(const wbt::Document& doc, std::vector<std::string>& warnings);
World load_wbt_world(const std::string& path, std::vector<std::string>& warnings);

}  // namespace swarmmap::world
