// Small planar polygon operations on vertex lists (m): signed area, convex hull, point tests.
#pragma once

#include <vector>

#include "core/vec2.hpp"

namespace swarmmap::world {

/// Shoelace formula: positive for counter-clockwise vertices (m^2).
double signed_area(const std::vector<Vec2>& poly);
/// Convex hull, counter-clockwise, no collinear points (Andrew's monotone chain, 1979).
std::vector<Vec2> convex_hull(std::vector<Vec2> points);
/// Even-odd point-in-polygon test.
bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p);
/// Distance from p to the segment [a, b] (m).
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);
/// Distance from p to the boundary of a polygon (m), 0 when p is inside.
double distance_to_polygon(const std::vector<Vec2>& poly, Vec2 p);

}  // namespace swarmmap::world
