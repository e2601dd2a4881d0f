#include "sim/lookup_table.hpp"

#include <cmath>

namespace swarmmap::sim {
namespace {
template <typename Field>
double interpolate(std::span<const LookupRow> t, double d, Field field) {
  if (t.empty()) return 0.0;
  if (d <= t.front().distance_m) return field(t.front());
  if (d >= t.back().distance_m) return field(t.back());
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (d <= t[i].distance_m) {
      const LookupRow& a = t[i - 1];
      const LookupRow& b = t[i];
      const double span = b.distance_m - a.distance_m;
      if (span <= 0.0) return field(b);
      const double f = (d - a.distance_m) / span;
      return field(a) + f * (field(b) - field(a));
    }
  }
  return field(t.back());
}
}  // namespace

double lookup_value(std::span<const LookupRow> table, double distance_m) {
  return interpolate(table, distance_m, [](const LookupRow& r) { return r.value; });
}

double lookup_noise(std::span<const LookupRow> table, double distance_m) {
  return interpolate(table, distance_m, [](const LookupRow& r) { return r.noise; });
}

std::optional<double> lookup_distance(std::span<const LookupRow> table, double value) {
  if (table.empty()) return std::nullopt;
  if (table.size() == 1) return table.front().distance_m;
  for (std::size_t i = 1; i < table.size(); ++i) {
    const LookupRow& a = table[i - 1];
    const LookupRow& b = table[i];
    const double lo = std::min(a.value, b.value), hi = std::max(a.value, b.value);
    if (value < lo || value > hi) continue;
    if (a.value == b.value) return a.distance_m;
    return a.distance_m + (value - a.value) / (b.value - a.value) * (b.distance_m - a.distance_m);
  }
  // Outside every segment: the row whose value is nearest (first such row).
  std::size_t best = 0;
  for (std::size_t i = 1; i < table.size(); ++i)
    if (std::abs(table[i].value - value) < std::abs(table[best].value - value)) best = i;
  return table[best].distance_m;
}

}  // namespace swarmmap::sim
