// The coverage plot (issue 10, section 6): explored_fraction over time for one or several named
// maps (each robot's, the team's merged map), with the 50 % and 90 % levels drawn and each
// curve's t50 and t90 marked where it first reached them. The runner writes it as
// plots/coverage.png (docs/metrics.md, "Plots").
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "eval/map_score.hpp"
#include "report/figure.hpp"

namespace swarmmap::report {

/// One curve: explored_fraction (0..1) at times t_s (s, non-decreasing).
struct CoverageCurve {
  std::string name;
  std::vector<double> t_s;
  std::vector<double> explored_fraction;
  std::optional<double> t50_s, t90_s;  ///< first time at or above 0.5 / 0.9 (eval's rule)
};

/// The curve of a tracker's records, with its t50 and t90.
CoverageCurve coverage_curve(const eval::CoverageTracker& tracker);
/// A curve from plain (t_s, explored_fraction) pairs; t50/t90 by eval::CoverageTracker's rule
/// (Error when the times decrease or a fraction is outside [0, 1]).
CoverageCurve coverage_curve(const std::string& name,
                             const std::vector<std::pair<double, double>>& t_fraction);

/// Writes the coverage plot (y axis in %, x in s) of the curves to `path` (PNG, atomically).
/// Curve i takes colors::categorical(i). Returns the axes' data-to-pixel mapping (data: x = t in
/// s, y = explored in %). Error when there is no curve or no record.
PixelMapping plot_coverage(const std::vector<CoverageCurve>& curves, const std::string& title,
                           const std::string& path);

}  // namespace swarmmap::report
