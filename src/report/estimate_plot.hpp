// The estimate-vs-truth plot (issue 10, section 4): a robot's true and estimated paths in the
// world frame over the faint world, with the 95 % ellipse of the estimate's position covariance
// drawn at intervals (every N samples or every so many metres of true path) and a line from the
// true to the estimated position at each. The ellipse: the covariance's eigenvectors as axes,
// semi-axes sqrt(chi2 * eigenvalue) with chi2 = 5.991, the 0.95 quantile of the chi-square
// distribution with 2 degrees of freedom (the region holding 95 % of a 2-D Gaussian).
// The runner writes it as plots/estimate_<robot>.png (docs/metrics.md, "Plots").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "report/figure.hpp"
#include "world/world.hpp"

namespace swarmmap::report {

/// chi2 quantile, 2 degrees of freedom, p = 0.95 (= -2 ln 0.05).
inline constexpr double kChi2TwoDof95 = 5.991;

/// A symmetric 2x2 position covariance (m^2).
struct PositionCovariance {
  double xx = 0.0, xy = 0.0, yy = 0.0;
};

/// One sample: truth and estimate in the world frame (the estimate already moved by the start
/// offset, docs/metrics.md "Frames"), with the estimate's position covariance.
struct EstimateSample {
  double t_s = 0.0;
  Pose2 truth;
  Pose2 estimate;
  PositionCovariance cov;
};

struct CovarianceEllipse {
  double semi_major_m = 0.0, semi_minor_m = 0.0;
  double angle_rad = 0.0;  ///< of the major axis from +x, in (-pi/2, pi/2]
};

/// The ellipse {p : p^T cov^-1 p <= chi2} from cov's eigen-decomposition. Error when cov is not
/// finite or not positive semi-definite (an eigenvalue below -1e-12 m^2).
CovarianceEllipse covariance_ellipse(const PositionCovariance& cov, double chi2 = kChi2TwoDof95);

/// Where ellipses go: sample 0, then every `every_samples`-th sample when > 0, else each sample at
/// which the true path has run at least `every_m` (> 0) metres since the last ellipse.
struct EllipseSpacing {
  int every_samples = 0;
  double every_m = 0.0;
};
/// The indices of the samples that get an ellipse. Error when neither spacing is > 0.
std::vector<std::size_t> ellipse_samples(const std::vector<EstimateSample>& samples,
                                         const EllipseSpacing& spacing);

/// Writes the plot to `path` (PNG, atomically); returns the world-frame-to-pixel mapping. The
/// axes span the world and the samples with their ellipses. Error when there is no sample.
PixelMapping plot_estimate(const world::World& world, const std::vector<EstimateSample>& samples,
                           const EllipseSpacing& spacing, const std::string& robot_name,
                           const std::string& path);

}  // namespace swarmmap::report
