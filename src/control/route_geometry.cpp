#include "control/route_geometry.hpp"

#include <algorithm>
#include <limits>

namespace swarmmap::control {

RouteGeometry::RouteGeometry(std::vector<Vec2> pts) : pts_(std::move(pts)) {
  cumulative_.resize(pts_.size(), 0.0);
  for (std::size_t i = 1; i < pts_.size(); ++i)
    cumulative_[i] = cumulative_[i - 1] + distance(pts_[i - 1], pts_[i]);
}

Vec2 RouteGeometry::point_at(double s) const {
  if (pts_.empty()) return {};
  if (s <= 0) return pts_.front();
  if (s >= length()) return pts_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin());  // s < cum[i]
  const double seg = cumulative_[i] - cumulative_[i - 1];
  const double t = seg > 0 ? (s - cumulative_[i - 1]) / seg : 0.0;
  return pts_[i - 1] + (pts_[i] - pts_[i - 1]) * t;
}

Vec2 RouteGeometry::tangent_at(double s) const {
  if (pts_.size() < 2) return {1, 0};
  std::size_t i = 1;
  while (i + 1 < pts_.size() && cumulative_[i] <= s) ++i;
  // Skip zero-length segments.
  std::size_t j = i;
  while (j < pts_.size() && distance(pts_[j], pts_[j - 1]) <= 0) ++j;
  if (j >= pts_.size()) j = pts_.size() - 1;
  return (pts_[j] - pts_[j - 1]).normalized();
}

double RouteGeometry::project(Vec2 p, double s_hint, double back_m, double ahead_m) const {
  if (pts_.size() < 2) return 0.0;
  const double lo = s_hint - back_m, hi = s_hint + ahead_m;
  double best_s = std::clamp(s_hint, 0.0, length());
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < pts_.size(); ++i) {
    if (cumulative_[i] < lo || cumulative_[i - 1] > hi) continue;
    const Vec2 a = pts_[i - 1], b = pts_[i];
    const Vec2 ab = b - a;
    const double l2 = ab.squared_norm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    const double d = distance(p, a + ab * t);
    if (d < best_d) {
      best_d = d;
      best_s = cumulative_[i - 1] + t * (cumulative_[i] - cumulative_[i - 1]);
    }
  }
  return best_s;
}

double RouteGeometry::distance_to(Vec2 p) const {
  if (pts_.empty()) return std::numeric_limits<double>::infinity();
  if (pts_.size() == 1) return distance(p, pts_[0]);
  return distance(p, point_at(project(p, 0.0, 0.0, length())));
}

}  // namespace swarmmap::control
