// The swarmmap world format (YAML), documented key by key in docs/world-format.md: an arena,
// walls, boxes, polygons, discs, named sections, named starts and goal discs, in metres and
// radians (REP-103). Strictly read: an unknown key, a wrong type or an out-of-range value is an
// Error naming the file and line.
#pragma once

#include <string>

#include "core/config.hpp"
#include "world/world.hpp"

namespace swarmmap::world {

/// Reads a world file. Error(file, line, what) on any bad input.
World load_world_yaml(const std::string& path);
/// Reads a world from an already parsed root (the caller has checked that it is a world).
World read_world_yaml(ConfigNode root);
/// The world as YAML text in the same format (geometry, sections, starts, goals). Robots and
/// source grids are not part of the format: robots are written as their starts only.
std::string world_to_yaml(const World& world);

}  // namespace swarmmap::world
