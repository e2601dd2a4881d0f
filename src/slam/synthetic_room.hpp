// Test fixture: synthetic rooms made of wall segments and an exact ray caster, to give the SLAM
// tests scans whose true poses are known. Header only; used by the slam tests.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "core/pose2.hpp"

namespace swarmmap::slam::synthetic {

struct Segment {
  Vec2 a, b;
};

inline std::optional<double> ray_hit(Vec2 o, Vec2 d, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double den = d.cross(e);
  if (std::abs(den) < 1e-12) return std::nullopt;
  const double t = (s.a - o).cross(e) / den, u = (s.a - o).cross(d) / den;
  if (t > 0 && u >= 0 && u <= 1) return t;
  return std::nullopt;
}

/// Range (m) along bearing (rad, in the pose's frame) to the nearest wall; max_range when none.
inline double cast(const std::vector<Segment>& walls, const Pose2& pose, double bearing,
                   double max_range) {
  const Vec2 d = Vec2::from_angle(pose.yaw + bearing);
  double best = max_range;
  for (const auto& s : walls)
    if (auto t = ray_hit(pose.position, d, s)) best = std::min(best, *t);
  return best;
}

/// Adds the four sides of an axis-aligned box.
inline void add_box(std::vector<Segment>& w, Vec2 lo, Vec2 hi) {
  w.push_back({{lo.x, lo.y}, {hi.x, lo.y}});
  w.push_back({{hi.x, lo.y}, {hi.x, hi.y}});
  w.push_back({{hi.x, hi.y}, {lo.x, hi.y}});
  w.push_back({{lo.x, hi.y}, {lo.x, lo.y}});
}

}  // namespace swarmmap::slam::synthetic
