// The thesis workspace estimate (FACTS.md 1.5): obstacle points scaled to cells (factor 10, i.e.
// 0.1 m cells), shifted so the origin is the lower-left corner, kept as a 0/1 matrix with
// 1 = obstacle. Here cell (x, y) covers [origin.x + x*cell, origin.x + (x+1)*cell) and likewise
// in y, so row y = 0 is the SOUTH row (as world::SourceGrid). The CSV writer (workspace_csv)
// prints the north-most row first.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/grid.hpp"
#include "core/vec2.hpp"

namespace swarmmap::mapping {

struct WorkspaceMatrix {
  Grid<std::uint8_t> cells;  ///< 1 = obstacle, 0 = no point fell there
  double cell_m = 0.1;       ///< cell side (m)
  Vec2 origin;               ///< world position of the lower-left corner of cell (0, 0) (m)
  int dropped_points = 0;    ///< points outside the matrix (only with an explicit size)
};

struct WorkspaceSpec {
  double cell_m = 0.1;  ///< cell side (m), > 0
  /// Lower-left corner (m). None: the lower-left of the points' bounding box, snapped down to a
  /// whole cell (the thesis's shift to the origin).
  std::optional<Vec2> origin;
  /// Size in cells. None: just large enough for every point.
  std::optional<int> width_cells, height_cells;
};

/// Builds the matrix; an Error for a non-positive cell size or size.
WorkspaceMatrix build_workspace(const std::vector<Vec2>& points, const WorkspaceSpec& spec);

}  // namespace swarmmap::mapping
