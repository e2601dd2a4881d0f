// The map-error plot (issue 10, section 6): a robot's (or the team's merged) trinary map placed in
// the world by map_to_world and drawn over the truth raster in the world frame, each truth cell
// coloured by eval::compare_cell (the rule eval::score_map counts by): correct free, correct
// occupied, unknown (darker where the truth is a wall), FALSE FREE (the dangerous error, strong
// red) and false occupied (orange). The legend, right of the axes, gives each class's count.
// The runner writes it as plots/map_errors_<robot>.png (docs/metrics.md, "Plots").
#pragma once

#include <cstdint>
#include <string>

#include "core/pose2.hpp"
#include "eval/map_score.hpp"
#include "mapping/map_geometry.hpp"
#include "report/figure.hpp"

namespace swarmmap::report {

namespace map_error_colors {
inline constexpr Color correct_free{0.80, 0.91, 0.80}, correct_occupied{0.20, 0.20, 0.24},
    unknown_free{0.95, 0.95, 0.95}, unknown_wall{0.72, 0.72, 0.74}, false_free{0.90, 0.0, 0.10},
    false_occupied{1.0, 0.62, 0.0};
}  // namespace map_error_colors

/// Truth cells per class (they sum to the truth raster's cell count).
struct MapErrorCounts {
  std::int64_t correct_free = 0, correct_occupied = 0, unknown = 0, false_free = 0,
               false_occupied = 0;
};

struct MapErrorPlot {
  MapErrorCounts counts;
  PixelMapping pixels;  ///< world frame (m) to image pixels
};

/// Writes the map-error plot of `map` (its own frame) placed by `map_to_world` against `truth` to
/// `path` (PNG, atomically). The dashed outline is the map's window in the world.
MapErrorPlot plot_map_errors(const eval::MapTruth& truth, const mapping::CellStateGrid& map,
                             const Pose2& map_to_world, const std::string& map_name,
                             const std::string& path);

}  // namespace swarmmap::report
