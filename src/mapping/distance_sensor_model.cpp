#include "mapping/distance_sensor_model.hpp"

#include "core/error.hpp"

namespace swarmmap::mapping {

DistanceSensorModel::DistanceSensorModel(const DistanceSensorSpec& spec)
    : rows_(spec.lookup_table) {
  if (rows_.size() < 2)
    throw Error("distance sensor '" + spec.name + "': lookup table needs at least two rows");
  // Monotonic in value (plateaus allowed, e.g. a sonar's flat first rows), strictly increasing
  // in distance, and not constant: a value on a plateau maps to its nearest distance.
  const bool increasing = rows_.back().value > rows_.front().value;
  bool ok = rows_.back().value != rows_.front().value;
  for (std::size_t i = 1; i < rows_.size(); ++i) {
    const double dv = rows_[i].value - rows_[i - 1].value;
    ok = ok && (increasing ? dv >= 0 : dv <= 0) && rows_[i].distance_m > rows_[i - 1].distance_m;
  }
  if (!ok)
    throw Error("distance sensor '" + spec.name +
                "': lookup table must be monotonic in value and increasing in distance to be "
                "inverted");
}

double DistanceSensorModel::distance_m(double value) const {
  const bool increasing = rows_.back().value > rows_.front().value;
  auto before = [&](double a, double b) { return increasing ? a <= b : a >= b; };
  if (before(value, rows_.front().value)) return rows_.front().distance_m;
  if (before(rows_.back().value, value)) return rows_.back().distance_m;
  for (std::size_t i = 1; i < rows_.size(); ++i) {
    if (before(value, rows_[i].value)) {
      const LookupRow& a = rows_[i - 1];
      const LookupRow& b = rows_[i];
      const double t = (value - a.value) / (b.value - a.value);
      return a.distance_m + t * (b.distance_m - a.distance_m);
    }
  }
  return rows_.back().distance_m;
}

bool DistanceSensorModel::nothing_seen(double value, double margin_m) const {
  return distance_m(value) >= max_range_m() - margin_m - 1e-9;
}

}  // namespace swarmmap::mapping
