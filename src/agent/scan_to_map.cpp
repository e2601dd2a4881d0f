#include "agent/scan_to_map.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "mapping/inverse_sensor_model.hpp"
#include "slam/likelihood_grid.hpp"
#include "slam/scan_matcher.hpp"

namespace swarmmap::agent {

namespace {

// The likelihood field's std, in cells: two cells keep the bilinear field smooth across a cell
// (the refinement's gradient) and reach a return a few cells off its wall, yet stay under the
// search's half-width so that two walls a corridor apart stay two ridges.
constexpr double kFieldSigmaCells = 2.0;
// A return farther than this many field sigmas from every occupied cell has no support in the
// map (the field is 0 there up to its byte quantum): it is left out of the score and the
// curvature (a wall seen for the first time, a person, a door that opened).
constexpr double kSupportSigmas = 3.0;
// Variance (m^2) given to a direction the match does not constrain: 100 m sigma, so the EKF's
// gain along it is nil.
constexpr double kUnconstrainedVariance = 1e4;
// Chi-square gate of the innovation, 3 degrees of freedom, 99.9 %.
constexpr double kGateChi2 = 16.27;
// The nothing-seen margin in sigmas of the range noise at the table's far end, as the inverse
// sensor model's default (mapping::InverseModelConfig::nothing_seen_sigmas).
constexpr double kNothingSeenSigmas = 3.0;

}  // namespace

ScanToMap::ScanToMap(const RobotDescription& d, const estimation::ScanToMapConfig& c, double cell_m)
    : config_(c), cell_m_(cell_m) {
  for (const DistanceSensorSpec& spec : d.distance_sensors)
    sensors_.push_back({spec.mount, mapping::DistanceSensorModel(spec), spec,
                        mapping::nothing_seen_margin_m(spec, kNothingSeenSigmas), -1});
  // A window's returns: every sensor once per sampling period (at most once per 10 ms step).
  std::size_t per_window = 0;
  for (const Sensor& s : sensors_)
    per_window += static_cast<std::size_t>(
        std::ceil(c.window_s / std::max(s.spec.sampling_period_s, 0.01)) + 2);
  window_.reserve(per_window);
  points_.reserve(per_window);
  sigmas_.reserve(per_window);
}

void ScanToMap::step(const SensorFrame& frame, estimation::Estimator& est,
                     const mapping::Map& map) {
  const Pose2 e = est.pose();
  if (!started_) {
    started_ = true;
    odom_ = e;
    window_start_s_ = frame.time_s;
    reference_ = map.clone();
  } else {
    // The estimator's motion since the end of the previous step (its own scan-to-map update
    // excluded): the odometry frame stays smooth across corrections.
    odom_ = odom_.compose(last_post_.inverse().compose(e));
  }
  last_post_ = e;

  const int n = std::min<int>(static_cast<int>(sensors_.size()),
                              static_cast<int>(frame.distance_values.size()));
  for (int k = 0; k < n; ++k) {
    Sensor& s = sensors_[static_cast<std::size_t>(k)];
    const double v = frame.distance_values[static_cast<std::size_t>(k)];
    if (!std::isfinite(v)) continue;
    if (s.spec.sampling_period_s > 0) {
      // A held value is not a new reading.
      const auto sample =
          static_cast<long long>(std::floor(frame.time_s / s.spec.sampling_period_s + 1e-9));
      if (sample == s.last_sample) continue;
      s.last_sample = sample;
    }
    if (s.table.nothing_seen(v, s.margin_m)) continue;
    const double r = s.table.distance_m(v);
    const double sigma = mapping::distance_sigma_m(s.spec, r);
    if (window_.size() < window_.capacity())
      window_.push_back({odom_.transform(s.mount.transform(Vec2(r, 0.0))),
                         std::sqrt(sigma * sigma + cell_m_ * cell_m_ / 12.0)});
  }

  if (frame.time_s - window_start_s_ < config_.window_s - 1e-9) return;
  ++stats_.windows;
  stats_.returns += static_cast<std::int64_t>(window_.size());
  if (static_cast<int>(window_.size()) < config_.min_returns) {
    ++stats_.few_returns;
  } else {
    points_.clear();
    sigmas_.clear();
    for (const Return& r : window_) {
      points_.push_back(odom_.inverse_transform(r.odom));
      sigmas_.push_back(r.sigma_m);
    }
    const auto cov = est.covariance();
    const ScanMatch m =
        match(points_, sigmas_, e, cov ? *cov : estimation::Covariance3{}, *reference_);
    switch (m.verdict) {
      case ScanMatch::Verdict::Accepted:
        ++stats_.accepted;
        stats_.constrained += m.constrained;
        if (config_.fuse) est.update_pose(m.pose, m.covariance);
        break;
      case ScanMatch::Verdict::FewReturns:
        ++stats_.few_returns;
        break;
      case ScanMatch::Verdict::NoMap:
        ++stats_.no_map;
        break;
      case ScanMatch::Verdict::PoorScore:
        ++stats_.poor_score;
        break;
      case ScanMatch::Verdict::Degenerate:
        ++stats_.degenerate;
        break;
      case ScanMatch::Verdict::Gated:
        ++stats_.gated;
        break;
    }
    if (m.verdict == ScanMatch::Verdict::Accepted || m.verdict == ScanMatch::Verdict::Gated) {
      ++stats_.gate_tests;
      stats_.innovation_m_sum += (m.pose.position - e.position).norm();
    }
  }
  window_.clear();
  window_start_s_ = frame.time_s;
  last_post_ = est.pose();
  // The next window is matched against the map as it is now: none of its own readings are in
  // it, so a match cannot just confirm the poses its readings were mapped at.
  reference_ = map.clone();
}

ScanMatch ScanToMap::match(const std::vector<Vec2>& points, const std::vector<double>& sigmas,
                           const Pose2& prediction, const estimation::Covariance3& pcov,
                           const mapping::Map& map) {
  ScanMatch out;
  out.pose = prediction;
  if (static_cast<int>(points.size()) < config_.min_returns) return out;
  const double s = kFieldSigmaCells * cell_m_;
  double rmax = 0.0, r2 = 0.0;
  mapping::MapBox box;
  for (const Vec2& p : points) {
    rmax = std::max(rmax, p.norm());
    r2 += p.norm() * p.norm();
    box.add(prediction.transform(p));
  }
  const double margin = config_.search_linear_m + rmax * config_.search_angular_rad +
                        (kSupportSigmas + 1.0) * s + 2.0 * cell_m_;
  mapping::MapGeometry g;
  g.cell_m = cell_m_;
  g.origin_m = {std::floor((box.min.x - margin) / cell_m_) * cell_m_,
                std::floor((box.min.y - margin) / cell_m_) * cell_m_};
  g.width = static_cast<int>(std::ceil((box.max.x + margin - g.origin_m.x) / cell_m_));
  g.height = static_cast<int>(std::ceil((box.max.y + margin - g.origin_m.y) / cell_m_));
  map.occupancy(g, occupied_);

  // The field from the occupied cells (allocated per match, once per window: a grid of a few
  // metres square).
  slam::LikelihoodGrid field(cell_m_, s);
  field.reserve(g.origin_m, g.center(g.width - 1, g.height - 1));
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (occupied_(x, y)) field.add_return(g.center(x, y));
  if (field.returns() == 0) {
    out.verdict = ScanMatch::Verdict::NoMap;
    return out;
  }

  // Only the returns near a wall of the map at the prediction take part: a return of a wall the
  // map does not hold yet (seen for the first time in this window) would otherwise be dragged
  // onto whatever wall lies nearest and pull the match off. Near = within the support radius,
  // wider than the search window, so every return that the search could align is kept.
  const double m_min = std::exp(-0.5 * kSupportSigmas * kSupportSigmas);
  std::vector<Vec2>& kept = kept_;
  std::vector<double>& kept_sigma = kept_sigma_;
  kept.clear();
  kept_sigma.clear();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (field.interpolate(prediction.transform(points[i])) > m_min) {
      kept.push_back(points[i]);
      kept_sigma.push_back(sigmas[i]);
    }
  if (static_cast<int>(kept.size()) < config_.min_returns) {
    out.verdict = ScanMatch::Verdict::NoMap;
    return out;
  }

  const slam::SearchWindow window{config_.search_linear_m, config_.search_angular_rad, 0.0};
  const slam::MatchResult coarse = slam::match_correlative(field, kept, prediction, window);
  const slam::RefineResult fine = slam::refine(field, kept, coarse.pose);
  const Pose2 x0 = fine.pose;

  // Support and score at the refined pose.
  int supported = 0;
  double score = 0.0, d2_sum = 0.0;
  for (const Vec2& p : kept) {
    const double m = field.interpolate(x0.transform(p));
    if (m > m_min) {
      ++supported;
      score += m;
      d2_sum += -2.0 * s * s * std::log(m);
    }
  }
  if (supported < config_.min_returns) {
    out.verdict = ScanMatch::Verdict::NoMap;
    return out;
  }
  out.score = score / supported;
  if (out.score < config_.min_score) {
    out.verdict = ScanMatch::Verdict::PoorScore;
    return out;
  }

  // The curvature of L = 1/2 sum d_i^2 / sigma_i^2 at x0 in the coordinates (x, y, L yaw).
  const double L = std::max(cell_m_, std::sqrt(r2 / static_cast<double>(points.size())));
  const auto nll = [&](const Eigen::Vector3d& u) {
    const Pose2 t(x0.position + Vec2(u(0), u(1)), x0.yaw + u(2) / L);
    double f = 0.0;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const double m = field.interpolate(t.transform(kept[i]));
      if (m <= m_min) continue;  // unsupported: no information (and constant)
      const double d2 = -2.0 * s * s * std::log(m);
      f += d2 / (kept_sigma[i] * kept_sigma[i]);
    }
    return 0.5 * f;
  };
  const double h = 0.5 * cell_m_;
  Eigen::Matrix3d info;
  const double f0 = nll(Eigen::Vector3d::Zero());
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      Eigen::Vector3d ea = Eigen::Vector3d::Zero(), eb = Eigen::Vector3d::Zero();
      ea(a) = h;
      eb(b) = h;
      double v;
      if (a == b)
        v = (nll(ea) - 2.0 * f0 + nll(-ea)) / (h * h);
      else
        v = (nll(ea + eb) - nll(ea - eb) - nll(-ea + eb) + nll(-ea - eb)) / (4.0 * h * h);
      info(a, b) = info(b, a) = v;
    }
  // The a-posteriori variance factor (chi^2 / (n - 3) at the match, at least 1): when the
  // returns sit farther from the map's walls than their sigmas say (the cone's width on a slanted
  // wall, a wall the map holds a cell off), the information is scaled down by as much.
  const double factor = std::max(1.0, 2.0 * f0 / std::max(1, supported - 3));
  info /= factor;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(info);
  const double lambda_min = 1.0 / (config_.max_std_m * config_.max_std_m);
  // No direction is known better than the cell (cell / sqrt 12), nor better than the returns'
  // RMS distance from the map's walls at the match: the returns' misfits are not independent
  // (a wall the map holds a cell off, the cone's width on a slanted wall move many returns
  // alike), and a misfit shared by all of them would move the match by that much.
  const double rms_d2 = d2_sum / supported;
  const double lambda_max = 1.0 / std::max(cell_m_ * cell_m_ / 12.0, rms_d2);
  Eigen::Vector3d var;
  Eigen::Matrix3d constrained_projector = Eigen::Matrix3d::Zero();
  int constrained = 0;
  for (int k = 0; k < 3; ++k) {
    const double lambda = eig.eigenvalues()(k);
    if (lambda >= lambda_min) {
      var(k) = 1.0 / std::min(lambda, lambda_max);
      const Eigen::Vector3d v = eig.eigenvectors().col(k);
      constrained_projector += v * v.transpose();
      ++constrained;
    } else {
      var(k) = kUnconstrainedVariance;
    }
  }
  out.constrained = constrained;
  if (constrained == 0) {
    out.verdict = ScanMatch::Verdict::Degenerate;
    return out;
  }
  // The measurement keeps the prediction along the unconstrained directions.
  const Eigen::Vector3d du(x0.x() - prediction.x(), x0.y() - prediction.y(),
                           wrap_angle(x0.yaw - prediction.yaw) * L);
  const Eigen::Vector3d dz = constrained_projector * du;
  out.pose =
      Pose2(prediction.x() + dz(0), prediction.y() + dz(1), wrap_angle(prediction.yaw + dz(2) / L));
  const Eigen::Matrix3d cov_u =
      eig.eigenvectors() * var.asDiagonal() * eig.eigenvectors().transpose();
  const Eigen::Matrix3d D_inv = Eigen::Vector3d(1.0, 1.0, 1.0 / L).asDiagonal();
  const Eigen::Matrix3d cov = D_inv * cov_u * D_inv;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.covariance[static_cast<std::size_t>(r * 3 + c)] = cov(r, c);

  // Gate: the innovation against the prediction's covariance plus the match's.
  Eigen::Matrix3d P;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) P(r, c) = pcov[static_cast<std::size_t>(r * 3 + c)];
  const Eigen::Vector3d y(dz(0), dz(1), dz(2) / L);
  out.mahalanobis2 = y.dot((P + cov).ldlt().solve(y));
  out.verdict =
      out.mahalanobis2 <= kGateChi2 ? ScanMatch::Verdict::Accepted : ScanMatch::Verdict::Gated;
  return out;
}

}  // namespace swarmmap::agent
