#include "planning/costmap.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "planning/distance_transform.hpp"

namespace swarmmap::planning {

void check_inflation_params(const InflationParams& p) {
  if (!(p.cell_size_m > 0)) throw Error("costmap: cell_size_m must be positive");
  if (!(p.inscribed_radius_m >= 0)) throw Error("costmap: inscribed_radius_m must be >= 0");
  if (!(p.inflation_radius_m >= p.inscribed_radius_m))
    throw Error("costmap: inflation_radius_m must be >= inscribed_radius_m");
  if (!(p.cost_scaling_factor >= 0)) throw Error("costmap: cost_scaling_factor must be >= 0");
}

std::uint8_t inflation_cost(double d2, const InflationParams& p) {
  if (d2 == 0) return kLethalCost;
  const double d = std::sqrt(d2) * p.cell_size_m;
  if (d <= p.inscribed_radius_m) return kInscribedCost;
  if (d <= p.inflation_radius_m) {
    const double c =
        kMaxNonLethalCost * std::exp(-p.cost_scaling_factor * (d - p.inscribed_radius_m));
    return static_cast<std::uint8_t>(std::lround(c));
  }
  return 0;
}

Grid<std::uint8_t> inflate(const Grid<std::uint8_t>& occupancy, const InflationParams& p) {
  Grid<std::uint8_t> cost;
  InflationScratch scratch;
  inflate_into(occupancy, p, cost, scratch);
  return cost;
}

namespace {

// Beyond the bounded transform's reach (cells) the exact one is cheaper than the row minima.
constexpr int kMaxBoundedReach = 64;

bool same_params(const InflationParams& a, const InflationParams& b) {
  return a.cell_size_m == b.cell_size_m && a.inscribed_radius_m == b.inscribed_radius_m &&
         a.inflation_radius_m == b.inflation_radius_m &&
         a.cost_scaling_factor == b.cost_scaling_factor;
}

// The costs from the exact transform (F&H 2012) over the whole grid.
void inflate_exact(const Grid<std::uint8_t>& occupancy, const InflationParams& p,
                   Grid<std::uint8_t>& cost, InflationScratch& scratch, double far2) {
  squared_distance_to_occupied(occupancy, scratch.squared_distance, scratch.transform);
  const Grid<double>& d2 = scratch.squared_distance;
  for (std::size_t i = 0; i < cost.size(); ++i)
    if (d2[i] <= far2) cost[i] = inflation_cost(d2[i], p);
}

}  // namespace

void inflate_into(const Grid<std::uint8_t>& occupancy, const InflationParams& p,
                  Grid<std::uint8_t>& cost, InflationScratch& scratch) {
  check_inflation_params(p);
  const int w = occupancy.width(), h = occupancy.height();
  cost.assign(w, h, 0);
  // Beyond (ceil(r_inflation / cell) + 1) cells the cost is 0 for certain: no square root there.
  const double far = std::ceil(p.inflation_radius_m / p.cell_size_m) + 1;
  const double far2 = far * far;
  if (w == 0 || h == 0) return;
  if (!(far <= kMaxBoundedReach)) {
    inflate_exact(occupancy, p, cost, scratch, far2);
    return;
  }
  // The bounded transform. Only squared distances d2 <= far^2 give a cost, and an obstacle that
  // close lies within R = far cells on both axes. So: per cell the distance along its column to
  // the nearest obstacle, capped at C = R + 1 (an obstacle farther up or down is farther than
  // far); then per cell the minimum over the 2R + 1 columns around it of dx^2 + column^2. Where
  // the true d2 <= far^2 its obstacle is within the box and this minimum is d2 exactly; where it
  // is larger (or there is no obstacle) the minimum is larger than far^2 too: cost 0 both ways.
  // Squared distances are whole numbers, so the costs come from a table of inflation_cost.
  const int R = static_cast<int>(far), C = R + 1;
  const int f2 = static_cast<int>(far2);
  if (scratch.table.size() != static_cast<std::size_t>(f2) + 1 ||
      !same_params(scratch.table_params, p)) {
    scratch.table.resize(static_cast<std::size_t>(f2) + 1);
    for (int d2 = 0; d2 <= f2; ++d2) scratch.table[d2] = inflation_cost(d2, p);
    scratch.table_params = p;
  }
  const std::size_t n = static_cast<std::size_t>(w) * h;
  scratch.column.resize(n);
  scratch.row_near.assign(static_cast<std::size_t>(h), 0);
  std::int32_t* col = scratch.column.data();
  // Down the columns (row by row, so that memory is read in order), then back up.
  for (int x = 0; x < w; ++x) col[x] = occupancy(x, 0) ? 0 : C;
  for (int y = 1; y < h; ++y) {
    const std::uint8_t* o = &occupancy(0, y);
    const std::int32_t* up = col + static_cast<std::size_t>(y - 1) * w;
    std::int32_t* c = col + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) c[x] = o[x] ? 0 : std::min(up[x] + 1, C);
  }
  for (int y = h - 2; y >= 0; --y) {
    const std::int32_t* dn = col + static_cast<std::size_t>(y + 1) * w;
    std::int32_t* c = col + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) c[x] = std::min(c[x], dn[x] + 1);
  }
  // A row with every column distance at the cap has no obstacle within R rows: all 0.
  for (int y = 0; y < h; ++y) {
    const std::int32_t* c = col + static_cast<std::size_t>(y) * w;
    std::int32_t lo = C;
    for (int x = 0; x < w; ++x) lo = std::min(lo, c[x]);
    scratch.row_near[static_cast<std::size_t>(y)] = lo < C;
  }
  // Along the rows: a row of squared column distances padded with R capped cells on each side.
  scratch.padded.assign(static_cast<std::size_t>(w) + 2 * R, C * C);
  std::int32_t* pad = scratch.padded.data() + R;
  const std::uint8_t* table = scratch.table.data();
  for (int y = 0; y < h; ++y) {
    if (!scratch.row_near[static_cast<std::size_t>(y)]) continue;
    const std::int32_t* c = col + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) pad[x] = c[x] * c[x];
    // The row's result goes into its own column buffer (no longer needed): best squared distance.
    std::int32_t* best = col + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) best[x] = pad[x];
    for (int dx = 1; dx <= R; ++dx) {
      const std::int32_t dd = dx * dx;
      const std::int32_t* left = pad - dx;
      const std::int32_t* right = pad + dx;
      for (int x = 0; x < w; ++x) best[x] = std::min(best[x], std::min(left[x], right[x]) + dd);
    }
    std::uint8_t* out = &cost(0, y);
    for (int x = 0; x < w; ++x)
      if (best[x] <= f2) out[x] = table[best[x]];
  }
}

Grid<std::uint8_t> inflated_occupancy(const Grid<std::uint8_t>& costmap) {
  Grid<std::uint8_t> occ(costmap.width(), costmap.height(), 0);
  for (std::size_t i = 0; i < occ.size(); ++i) occ[i] = costmap[i] >= kInscribedCost ? 1 : 0;
  return occ;
}

}  // namespace swarmmap::planning
