#include "report/estimate_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "report/test_pixels.hpp"

namespace swarmmap::report {
namespace {

using testing::PngPixels;

TEST(CovarianceEllipse, AxesFromTheEigenDecomposition) {
  const double k = std::sqrt(kChi2TwoDof95);  // 2.4477
  const CovarianceEllipse d = covariance_ellipse({0.01, 0.0, 0.0025});
  EXPECT_NEAR(d.semi_major_m, 0.1 * k, 1e-12);
  EXPECT_NEAR(d.semi_minor_m, 0.05 * k, 1e-12);
  EXPECT_NEAR(d.angle_rad, 0.0, 1e-12);
  // [[0.02, 0.01], [0.01, 0.02]]: eigenvalues 0.03 along (1, 1) and 0.01 along (1, -1).
  const CovarianceEllipse r = covariance_ellipse({0.02, 0.01, 0.02});
  EXPECT_NEAR(r.semi_major_m, std::sqrt(0.03 * kChi2TwoDof95), 1e-12);
  EXPECT_NEAR(r.semi_minor_m, std::sqrt(0.01 * kChi2TwoDof95), 1e-12);
  EXPECT_NEAR(r.angle_rad, M_PI / 4, 1e-12);
  // y-major: the major axis is vertical.
  EXPECT_NEAR(std::abs(covariance_ellipse({0.001, 0.0, 0.004}).angle_rad), M_PI / 2, 1e-12);
  EXPECT_THROW(covariance_ellipse({0.01, 0.02, 0.01}), Error);  // eigenvalue -0.01
  EXPECT_THROW(covariance_ellipse({NAN, 0.0, 0.01}), Error);
}

std::vector<EstimateSample> straight_run(int n, double step_m) {
  std::vector<EstimateSample> s;
  for (int i = 0; i < n; ++i) {
    EstimateSample e;
    e.t_s = 0.1 * i;
    e.truth = Pose2(1.0 + i * step_m, 1.0 + i * step_m, M_PI / 4);
    e.estimate = Pose2(1.0 + i * step_m * 1.02, 1.0 + i * step_m * 1.02, M_PI / 4);
    e.cov = {0.01, 0.0, 0.0025};
    s.push_back(e);
  }
  return s;
}

TEST(EllipseSpacing, EveryNSamplesOrEveryMetres) {
  const auto s = straight_run(31, 0.1 / std::sqrt(2.0));  // 0.1 m per step along the diagonal
  EXPECT_EQ(ellipse_samples(s, {10, 0.0}), (std::vector<std::size_t>{0, 10, 20, 30}));
  EXPECT_EQ(ellipse_samples(s, {0, 1.0}), (std::vector<std::size_t>{0, 10, 20, 30}));
  EXPECT_EQ(ellipse_samples(s, {0, 0.25}).size(), 11u);  // every 3 steps (0.3 m): 0, 3, ..., 30
  EXPECT_THROW(ellipse_samples(s, {0, 0.0}), Error);
}

// One ellipse (sample 0 at (1, 1), sigma_x = 0.1 m, sigma_y = 0.05 m); the paths leave it along
// the diagonal, so the row and the column through its centre cross only the ellipse's outline.
TEST(EstimatePlot, TheEllipseSpansItsSemiAxesAtTheAxesScale) {
  auto s = straight_run(11, 0.05);
  for (auto& e : s) e.estimate = e.truth;
  const auto path =
      (std::filesystem::temp_directory_path() / "swarmmap_estimate_test.png").string();
  const PixelMapping m = plot_estimate(world::World{}, s, {1000, 0.0}, "robot0", path);
  PngPixels png(path);
  ASSERT_TRUE(png.ok());
  const Vec2 c = m.to_px({1.0, 1.0});
  auto outline = [&](int x, int y) {
    const testing::Rgb q = png.at(x, y);
    return q.b > 140 && q.r < 130 && q.b - q.r > 60;  // the blue outline, not its 10 % fill
  };
  int left = -1, right = -1, top = -1, bottom = -1;
  const int cy = static_cast<int>(c.y), cx = static_cast<int>(c.x);
  for (int x = 0; x < png.width(); ++x)
    if (outline(x, cy)) {
      if (left < 0) left = x;
      right = x;
    }
  for (int y = 0; y < png.height(); ++y)
    if (outline(cx, y)) {
      if (top < 0) top = y;
      bottom = y;
    }
  const double k = std::sqrt(5.991);
  // Outer edge to outer edge: the extent plus the 1.5 px stroke (give or take a pixel each side).
  EXPECT_NEAR(right - left + 1, 2 * 0.1 * k * m.px_per_unit_x + 1.5, 2.0);
  EXPECT_NEAR(bottom - top + 1, 2 * 0.05 * k * m.px_per_unit_y + 1.5, 2.0);
  // Centred on the sample.
  EXPECT_NEAR(0.5 * (left + right), c.x, 1.5);
  EXPECT_NEAR(0.5 * (top + bottom), c.y, 1.5);
  std::filesystem::remove(path);
}

TEST(EstimatePlot, DriftingRunReadsWell) {
  // A 3 m square driven anticlockwise whose estimate drifts and whose covariance grows.
  std::vector<EstimateSample> s;
  const Vec2 corners[5] = {{0.5, 0.5}, {3.5, 0.5}, {3.5, 3.5}, {0.5, 3.5}, {0.5, 0.5}};
  double t = 0.0, run = 0.0;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 60; ++k) {
      const Vec2 p = corners[side] + (corners[side + 1] - corners[side]) * (k / 60.0);
      EstimateSample e;
      e.t_s = t;
      e.truth = Pose2(p.x, p.y, 0.0);
      const double drift = 0.02 * run;
      e.estimate = Pose2(p.x + drift * 0.6, p.y - drift * 0.3, 0.0);
      e.cov = {1e-4 + 4e-4 * run, 1e-4 * run, 1e-4 + 1e-4 * run};
      s.push_back(e);
      t += 0.5;
      run += 0.05;
    }
  world::World w;
  w.arena = world::Arena{{2.0, 2.0}, 4.0, 4.0, 0.02, 0.1};
  // 12 m of true path in 0.05 m steps: an ellipse at samples 0, 20, ..., 220.
  EXPECT_EQ(ellipse_samples(s, {0, 1.0}).size(), 12u);
  const auto path =
      (std::filesystem::temp_directory_path() / "swarmmap_estimate_square_test.png").string();
  const PixelMapping m = plot_estimate(w, s, {0, 1.0}, "robot0", path);
  PngPixels png(path);
  ASSERT_TRUE(png.ok());
  // The axes take in the arena (outer wall edge at -0.02 m and 4.02 m): its corners map into the
  // image.
  for (const Vec2 p : {Vec2{-0.02, -0.02}, Vec2{4.02, 4.02}}) {
    const Vec2 q = m.to_px(p);
    EXPECT_GT(q.x, 0);
    EXPECT_LT(q.x, png.width());
    EXPECT_GT(q.y, 0);
    EXPECT_LT(q.y, png.height());
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swarmmap::report
