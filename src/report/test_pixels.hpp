// Test helper (used by src/report/*_test.cpp only): reads a written PNG back and gives the
// colour of a pixel, so plot tests can check what landed where.
#pragma once

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/vec2.hpp"

namespace swarmmap::report::testing {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

class PngPixels {
 public:
  explicit PngPixels(const std::string& path)
      : s_(cairo_image_surface_create_from_png(path.c_str())) {}
  ~PngPixels() { cairo_surface_destroy(s_); }
  PngPixels(const PngPixels&) = delete;
  PngPixels& operator=(const PngPixels&) = delete;
  bool ok() const { return cairo_surface_status(s_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s_); }
  int height() const { return cairo_image_surface_get_height(s_); }
  /// The pixel holding image point p (px, y down); the images are opaque.
  Rgb at(Vec2 p) const {
    return at(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
  }
  Rgb at(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(s_);
    const int stride = cairo_image_surface_get_stride(s_);
    const auto v = reinterpret_cast<const std::uint32_t*>(data + y * stride)[x];
    return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff),
            static_cast<int>(v & 0xff)};
  }

 private:
  cairo_surface_t* s_;
};

/// Distance between a pixel and a colour given in [0, 1] per channel, in 0..255 units (max of
/// the three channels).
inline int colour_distance(Rgb p, double r, double g, double b) {
  auto d = [](int v, double c) { return std::abs(v - static_cast<int>(std::lround(c * 255))); };
  return std::max({d(p.r, r), d(p.g, g), d(p.b, b)});
}

}  // namespace swarmmap::report::testing
