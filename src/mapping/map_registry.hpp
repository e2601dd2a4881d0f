// Every map kind by name. A new kind is one file (a class implementing Map) plus one line in
// map_registry.cpp; behaviour.mapping.kind then accepts its name.
#pragma once

#include <memory>
#include <vector>

#include "core/robot_description.hpp"
#include "mapping/map.hpp"
#include "mapping/map_config.hpp"

namespace swarmmap::mapping {

struct MapKind {
  const char* name;
  const char* meaning;  ///< one line for the docs
  std::unique_ptr<Map> (*make)(const RobotDescription& description, const MapConfig& config);
};

/// The kinds in docs order; the first is the default.
const std::vector<MapKind>& map_kinds();
/// The map config.kind names (an Error for an unknown kind).
std::unique_ptr<Map> make_map(const RobotDescription& description, const MapConfig& config);

}  // namespace swarmmap::mapping
