// Arc-length geometry of a polyline route (m): projection of a point, the point at an arc
// length. Shared by the controllers that track a reference along the route.
#pragma once

#include <vector>

#include "core/vec2.hpp"

namespace swarmmap::control {

class RouteGeometry {
 public:
  RouteGeometry() = default;
  explicit RouteGeometry(std::vector<Vec2> pts);
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  bool empty() const { return pts_.empty(); }
  /// The point at arc length s (clamped to [0, length]).
  Vec2 point_at(double s) const;
  /// Unit tangent at arc length s.
  Vec2 tangent_at(double s) const;
  /// Arc length of the point of the route nearest to p, searching segments from s_hint - back
  /// to s_hint + ahead (m), so that a route that comes back near itself is not cut short.
  double project(Vec2 p, double s_hint, double back_m, double ahead_m) const;
  /// Distance from p to the route (whole route).
  double distance_to(Vec2 p) const;
  const std::vector<Vec2>& points() const { return pts_; }

 private:
  std::vector<Vec2> pts_;
  std::vector<double> cumulative_;  ///< arc length at each vertex
};

}  // namespace swarmmap::control
