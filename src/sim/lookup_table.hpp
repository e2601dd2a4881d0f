// A Webots DistanceSensor lookupTable: rows (distance m, value, relative noise sigma). Value and
// sigma interpolate linearly between rows and clamp beyond the first and last rows (Webots
// reference manual, DistanceSensor, "Lookup Table"). The inverse maps a value back to a distance.
#pragma once

#include <optional>
#include <span>

#include "core/robot_description.hpp"

namespace swarmmap::sim {

/// Interpolated value (sensor units) at a distance (m); clamped outside the table.
double lookup_value(std::span<const LookupRow> table, double distance_m);
/// Interpolated relative noise sigma at a distance (m); clamped outside the table.
double lookup_noise(std::span<const LookupRow> table, double distance_m);
/// The distance (m) whose value is `value`: the first segment (in table order) whose value range
/// contains it, inverted linearly. A flat segment returns its first distance. Values outside
/// every segment clamp to the row with the nearest value. Nullopt for an empty table.
std::optional<double> lookup_distance(std::span<const LookupRow> table, double value);

}  // namespace swarmmap::sim
