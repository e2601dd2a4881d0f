#include "report/estimate_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "report/run_plots.hpp"

namespace swarmmap::report {

CovarianceEllipse covariance_ellipse(const PositionCovariance& c, double chi2) {
  if (!std::isfinite(c.xx) || !std::isfinite(c.xy) || !std::isfinite(c.yy) || !(chi2 > 0))
    throw Error(fmt::format("covariance ellipse: non-finite covariance ({}, {}, {}) or chi2 {}",
                            c.xx, c.xy, c.yy, chi2));
  // Eigenvalues of [[xx, xy], [xy, yy]]: mean +- sqrt(half-difference^2 + xy^2).
  const double mean = 0.5 * (c.xx + c.yy), half = 0.5 * (c.xx - c.yy);
  const double r = std::hypot(half, c.xy);
  const double l1 = mean + r, l2 = mean - r;
  if (l2 < -1e-12)
    throw Error(
        fmt::format("covariance ellipse: ({}, {}, {}) is not positive semi-definite "
                    "(eigenvalue {})",
                    c.xx, c.xy, c.yy, l2));
  CovarianceEllipse e;
  e.semi_major_m = std::sqrt(chi2 * std::max(l1, 0.0));
  e.semi_minor_m = std::sqrt(chi2 * std::max(l2, 0.0));
  // The major eigenvector's angle: 0.5 atan2(2 xy, xx - yy).
  e.angle_rad = 0.5 * std::atan2(2.0 * c.xy, c.xx - c.yy);
  return e;
}

std::vector<std::size_t> ellipse_samples(const std::vector<EstimateSample>& s,
                                         const EllipseSpacing& sp) {
  if (!(sp.every_samples > 0) && !(sp.every_m > 0))
    throw Error(
        fmt::format("estimate plot: ellipse spacing needs every_samples > 0 or every_m > 0 "
                    "(got {} and {})",
                    sp.every_samples, sp.every_m));
  std::vector<std::size_t> out;
  if (s.empty()) return out;
  out.push_back(0);
  double run = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (sp.every_samples > 0) {
      if (i % static_cast<std::size_t>(sp.every_samples) == 0) out.push_back(i);
      continue;
    }
    run += (s[i].truth.position - s[i - 1].truth.position).norm();
    if (run >= sp.every_m - 1e-9) {
      out.push_back(i);
      run = 0.0;
    }
  }
  return out;
}

namespace {
std::vector<Vec2> ellipse_points(Vec2 c, const CovarianceEllipse& e) {
  std::vector<Vec2> pts;
  const int n = 96;
  const double ca = std::cos(e.angle_rad), sa = std::sin(e.angle_rad);
  for (int k = 0; k <= n; ++k) {
    const double t = 2 * M_PI * k / n;
    const double u = e.semi_major_m * std::cos(t), v = e.semi_minor_m * std::sin(t);
    pts.push_back({c.x + ca * u - sa * v, c.y + sa * u + ca * v});
  }
  return pts;
}
}  // namespace

PixelMapping plot_estimate(const world::World& world, const std::vector<EstimateSample>& samples,
                           const EllipseSpacing& spacing, const std::string& robot_name,
                           const std::string& path) {
  if (samples.empty()) throw Error(path, 0, "estimate plot: no sample to draw");
  const std::vector<std::size_t> at = ellipse_samples(samples, spacing);
  std::vector<std::vector<Vec2>> ellipses;
  for (std::size_t i : at)
    ellipses.push_back(
        ellipse_points(samples[i].estimate.position, covariance_ellipse(samples[i].cov)));

  world::Bounds b = world.bounds();
  auto add = [&](Vec2 p) {
    b.min.x = std::min(b.min.x, p.x);
    b.min.y = std::min(b.min.y, p.y);
    b.max.x = std::max(b.max.x, p.x);
    b.max.y = std::max(b.max.y, p.y);
  };
  std::vector<Vec2> truth, est;
  for (const EstimateSample& s : samples) {
    truth.push_back(s.truth.position);
    est.push_back(s.estimate.position);
    add(s.truth.position);
    add(s.estimate.position);
  }
  for (const auto& e : ellipses)
    for (const Vec2& p : e) add(p);
  const double pad = 0.05 * std::max({b.width(), b.height(), 0.2});

  Figure fig(1100, 860);
  fig.set_title(fmt::format("Estimate of {} against the truth", robot_name));
  const EstimateSample& last = samples.back();
  fig.subtitle(fmt::format(
      "world frame; 95 % position ellipses (chi2 = {:.3f}) at {} samples; final error {:.3f} m "
      "at t = {:.1f} s",
      kChi2TwoDof95, at.size(), (last.estimate.position - last.truth.position).norm(), last.t_s));
  fig.legend_outside(230);
  AxesSpec axes;
  axes.x_min = b.min.x - pad;
  axes.x_max = b.max.x + pad;
  axes.y_min = b.min.y - pad;
  axes.y_max = b.max.y + pad;
  axes.x_label = "x, world frame (m)";
  axes.y_label = "y, world frame (m)";
  fig.set_axes(axes);
  draw_world_faint(fig, world);
  const Color tc = colors::black, ec = colors::blue, lc = colors::red;
  fig.polyline(truth, tc, 1.6);
  fig.polyline(est, ec, 1.4);
  for (std::size_t k = 0; k < at.size(); ++k) {
    const EstimateSample& s = samples[at[k]];
    fig.polygon(ellipses[k], ec.with_alpha(0.10), ec, 1.5);
    fig.polyline({s.truth.position, s.estimate.position}, lc, 1.0);
  }
  fig.markers({truth.front()}, colors::black, 5.0);
  fig.markers({truth.front()}, colors::green, 3.5);
  fig.legend("true path", tc, LegendKind::Line);
  fig.legend("estimate", ec, LegendKind::Line);
  fig.legend("95 % position ellipse", ec.with_alpha(0.4), LegendKind::Patch);
  fig.legend("truth to estimate", lc, LegendKind::Line);
  fig.legend("start", colors::green, LegendKind::Marker);
  const PixelMapping m = fig.mapping();
  fig.write_png(path);
  return m;
}

}  // namespace swarmmap::report
