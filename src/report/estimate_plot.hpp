// Estimate against truth: the true path, the estimated path and, at intervals, the estimate's
// 95 % position covariance ellipse (the region holding the true position with probability
// 0.95 if the filter is right: Mahalanobis distance^2 <= chi-square(2 dof, 0.95) = 5.991).
#pragma once

#include <string>
#include <vector>

#include "core/pose2.hpp"

namespace swarmmap::report {

/// One sample: true and estimated pose, and the estimate's position covariance (m^2).
struct EstimateSample {
  Pose2 truth;
  Pose2 estimate;
  double cov_xx = 0, cov_xy = 0, cov_yy = 0;
};

/// The ellipse {p : (p - c)^T C^-1 (p - c) <= chi2} of a 2x2 covariance C as a closed polygon of
/// `points` vertices (m), chi2 = 5.991 for 95 %. Semi-axes sqrt(chi2 lambda_i) along C's
/// eigenvectors. A degenerate covariance gives a degenerate (flat or point) polygon.
std::vector<Vec2> covariance_ellipse(Vec2 center, double cov_xx, double cov_xy, double cov_yy,
                                     double chi2 = 5.991, int points = 48);

/// Writes the plot as a PNG: truth (orange), estimate (blue), an ellipse every
/// `ellipse_every` samples (and at the last); the axes cover paths and ellipses. `subtitle`
/// carries figures such as the final error. An Error naming the path if it cannot be written.
void write_estimate_plot(const std::vector<EstimateSample>& samples, int ellipse_every,
                         const std::string& title, const std::string& subtitle,
                         const std::string& path);

}  // namespace swarmmap::report
