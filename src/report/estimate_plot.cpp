#include "report/estimate_plot.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "report/figure.hpp"

namespace swarmmap::report {

std::vector<Vec2> covariance_ellipse(Vec2 c, double xx, double xy, double yy, double chi2,
                                     int points) {
  // Eigen-decomposition of the symmetric 2x2 matrix in closed form.
  const double mean = 0.5 * (xx + yy), diff = 0.5 * (xx - yy);
  const double root = std::hypot(diff, xy);
  const double l1 = std::max(mean + root, 0.0), l2 = std::max(mean - root, 0.0);
  const double angle = 0.5 * std::atan2(2 * xy, xx - yy);  // of the major axis
  const double a = std::sqrt(chi2 * l1), b = std::sqrt(chi2 * l2);
  const double ca = std::cos(angle), sa = std::sin(angle);
  std::vector<Vec2> out;
  out.reserve(points + 1);
  for (int i = 0; i <= points; ++i) {
    const double t = kTwoPi * i / points;
    const double u = a * std::cos(t), v = b * std::sin(t);
    out.push_back({c.x + ca * u - sa * v, c.y + sa * u + ca * v});
  }
  return out;
}

void write_estimate_plot(const std::vector<EstimateSample>& samples, int ellipse_every,
                         const std::string& title, const std::string& subtitle,
                         const std::string& path) {
  std::vector<Vec2> truth, est;
  std::vector<std::vector<Vec2>> ellipses;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    truth.push_back(samples[i].truth.position);
    est.push_back(samples[i].estimate.position);
    if ((ellipse_every > 0 && i % static_cast<std::size_t>(ellipse_every) == 0) ||
        i + 1 == samples.size())
      ellipses.push_back(covariance_ellipse(samples[i].estimate.position, samples[i].cov_xx,
                                            samples[i].cov_xy, samples[i].cov_yy));
  }
  AxesSpec ax{-1, 1, -1, 1};
  bool first = true;
  auto cover = [&](Vec2 p) {
    if (first) {
      ax.x_min = ax.x_max = p.x;
      ax.y_min = ax.y_max = p.y;
      first = false;
    }
    ax.x_min = std::min(ax.x_min, p.x);
    ax.x_max = std::max(ax.x_max, p.x);
    ax.y_min = std::min(ax.y_min, p.y);
    ax.y_max = std::max(ax.y_max, p.y);
  };
  for (const Vec2& p : truth) cover(p);
  for (const Vec2& p : est) cover(p);
  for (const auto& e : ellipses)
    for (const Vec2& p : e) cover(p);
  const double margin = 0.05 * std::max({ax.x_max - ax.x_min, ax.y_max - ax.y_min, 0.2});
  ax.x_min -= margin;
  ax.x_max += margin;
  ax.y_min -= margin;
  ax.y_max += margin;

  Figure fig(900, 800);
  fig.set_title(title);
  if (!subtitle.empty()) fig.subtitle(subtitle);
  fig.set_axes(ax);
  for (const auto& e : ellipses)
    fig.polygon(e, colors::blue.with_alpha(0.12), colors::blue.with_alpha(0.7), 1.0);
  fig.polyline(truth, colors::orange, 2.5);
  fig.polyline(est, colors::blue, 1.2);
  if (!truth.empty()) fig.markers({truth.front()}, colors::black, 4.0);
  fig.legend("truth", colors::orange);
  fig.legend("estimate", colors::blue);
  fig.legend("95 % covariance ellipse", colors::blue.with_alpha(0.3), LegendKind::Patch);
  fig.write_png(path);
}

}  // namespace swarmmap::report
