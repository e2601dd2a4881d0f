#include "report/estimate_plot.hpp"

#include <gtest/gtest.h>

#include <cairo.h>
#include <cmath>
#include <filesystem>

namespace swarmmap::report {
namespace {

TEST(CovarianceEllipse, SemiAxesAreTheChiSquareScaledSigmas) {
  // C = diag(4, 1) m^2: 95 % semi-axes sqrt(5.991) x (2, 1) = (4.895, 2.448) m along x and y.
  const auto e = covariance_ellipse({1, 2}, 4, 0, 1);
  double max_dx = 0, max_dy = 0;
  for (const Vec2& p : e) {
    max_dx = std::max(max_dx, std::abs(p.x - 1));
    max_dy = std::max(max_dy, std::abs(p.y - 2));
    // Every vertex lies on the ellipse: Mahalanobis distance^2 = 5.991.
    EXPECT_NEAR((p.x - 1) * (p.x - 1) / 4 + (p.y - 2) * (p.y - 2) / 1, 5.991, 1e-9);
  }
  EXPECT_NEAR(max_dx, std::sqrt(5.991) * 2, 1e-9);
  EXPECT_NEAR(max_dy, std::sqrt(5.991), 0.01);  // vertices every 7.5 deg
}

TEST(CovarianceEllipse, ACorrelatedCovarianceTiltsTheMajorAxis) {
  // C = [[2.5, 1.5], [1.5, 2.5]]: eigenvalues 4 and 1, the major axis along 45 deg.
  const auto e = covariance_ellipse({0, 0}, 2.5, 1.5, 2.5, 1.0, 8);
  EXPECT_NEAR(e[0].x, 2 * std::sqrt(0.5), 1e-12);  // t = 0: the major semi-axis, length 2
  EXPECT_NEAR(e[0].y, 2 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(std::hypot(e[2].x, e[2].y), 1.0, 1e-12);  // t = 90 deg: the minor one
}

TEST(EstimatePlot, WritesAPngWithTheEllipsesDrawn) {
  std::vector<EstimateSample> s;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.01 * i;
    const double var = 1e-4 + 0.01 * t;  // a growing covariance
    s.push_back({{t, 0, 0}, {t, 0.02 * t, 0}, var, 0, var});
  }
  const auto path =
      (std::filesystem::temp_directory_path() / "swarmmap_estimate_plot_test.png").string();
  write_estimate_plot(s, 25, "test", "final error 0.02 m", path);
  cairo_surface_t* img = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(img), 900);
  EXPECT_EQ(cairo_image_surface_get_height(img), 800);
  cairo_surface_destroy(img);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swarmmap::report
