// Turning a Webots DistanceSensor value back into a distance, as a brain does with the sensor's
// lookup table (RobotDescription). Webots maps distance -> value by linear interpolation between
// lookupTable rows, clamped beyond the first and last rows (FACTS.md section 6); the inverse here
// interpolates the same rows the other way. The thesis table [0 0 0; 2 200 0] makes value = cm.
#pragma once

#include <optional>
#include <vector>

#include "core/robot_description.hpp"

namespace swarmmap::mapping {

class DistanceSensorModel {
 public:
  /// Needs a table of at least two rows whose values are strictly monotonic (increasing or
  /// decreasing); an Error otherwise (the description is bad input).
  explicit DistanceSensorModel(const DistanceSensorSpec& spec);

  /// The distance (m) from the sensor's own position that produces this value, clamped to the
  /// table's distance range.
  double distance_m(double value) const;
  /// True when the value means "at or beyond the table's far end minus margin_m" (the thesis's
  /// 199 cm "nothing seen" rule with margin 0.01 m on a 2 m table).
  bool nothing_seen(double value, double margin_m) const;
  double max_range_m() const { return rows_.back().distance_m; }

 private:
  std::vector<LookupRow> rows_;
};

}  // namespace swarmmap::mapping
