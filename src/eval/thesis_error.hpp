// The thesis's "accumulated error %" (FACTS.md section 4), kept for comparison with its figures:
// with positions measured from the arena's lower-left corner (its GPS + 2.5 m on the 5 m arena),
//   e = | ||p_est|| - ||p_gps|| | / ||p_gps|| * 100.
// It compares distances from the corner, not positions: an estimate on the right circle around
// the corner scores 0 % however far off it is. The real metrics sit beside it (position error in
// m, drift % of the distance travelled, ATE).
#pragma once

#include <optional>

#include "core/vec2.hpp"

namespace swarmmap::eval {

/// The thesis error (%) of an estimate against a reference, both measured from the corner (m).
/// None when the reference is at the corner itself (the ratio is undefined).
inline std::optional<double> thesis_error_pct(Vec2 estimate_from_corner,
                                              Vec2 reference_from_corner) {
  const double ref = reference_from_corner.norm();
  if (!(ref > 1e-12)) return std::nullopt;
  return std::abs(estimate_from_corner.norm() - ref) / ref * 100.0;
}

}  // namespace swarmmap::eval
