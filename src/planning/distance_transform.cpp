#include "planning/distance_transform.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace swarmmap::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 1D transform of f (length n) into d: d[q] = min_p (q - p)^2 + f[p] (F&H 2012, algorithm 1).
void transform_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                  std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    double s = 0;
    while (k >= 0) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

}  // namespace

Grid<double> squared_distance_to_occupied(const Grid<std::uint8_t>& occupancy) {
  Grid<double> out;
  DistanceTransformScratch scratch;
  squared_distance_to_occupied(occupancy, out, scratch);
  return out;
}

void squared_distance_to_occupied(const Grid<std::uint8_t>& occupancy, Grid<double>& out,
                                  DistanceTransformScratch& s) {
  const int w = occupancy.width(), h = occupancy.height();
  out.assign(w, h, kInf);
  const int n = std::max(w, h);
  if (s.v.size() < static_cast<std::size_t>(n + 1)) s.v.resize(n + 1);
  if (s.z.size() < static_cast<std::size_t>(n + 2)) s.z.resize(n + 2);
  // Columns first, then rows.
  s.f.resize(h);
  s.d.resize(h);
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) s.f[y] = occupancy(x, y) ? 0.0 : kInf;
    transform_1d(s.f, s.d, s.v, s.z);
    for (int y = 0; y < h; ++y) out(x, y) = s.d[y];
  }
  s.f.resize(w);
  s.d.resize(w);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) s.f[x] = out(x, y);
    transform_1d(s.f, s.d, s.v, s.z);
    for (int x = 0; x < w; ++x) out(x, y) = s.d[x];
  }
}

}  // namespace swarmmap::planning
