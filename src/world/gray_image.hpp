// A grey-level raster read from a PGM (P5 binary or P2 text, 8 or 16 bit) or a PNG file, as
// map images come: row 0 is the TOP row of the file. PNG colours are averaged (r + g + b) / 3,
// as ROS map_server does; a PNG alpha channel is kept beside the grey values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarmmap::world {

struct GrayImage {
  int width = 0;
  int height = 0;
  int max_value = 255;              ///< white
  std::vector<std::uint16_t> gray;  ///< width * height, row-major, row 0 at the top
  std::vector<std::uint8_t> alpha;  ///< empty, or width * height (255 = opaque)
  std::uint16_t at(int x, int row) const { return gray[static_cast<std::size_t>(row) * width + x]; }
  /// 0 = black ... 1 = white.
  double value(int x, int row) const { return static_cast<double>(at(x, row)) / max_value; }
  bool transparent(int x, int row) const {
    return !alpha.empty() && alpha[static_cast<std::size_t>(row) * width + x] < 128;
  }
};

/// Reads a PGM file (P5 or P2, maxval 1..65535, comments allowed in the header). Error with the
/// file and line on a malformed header, bad or missing pixel data.
GrayImage read_pgm(const std::string& path);
/// Reads a PNG with libpng (any colour type and bit depth). Error naming the file on failure.
GrayImage read_png(const std::string& path);
/// By extension: .pgm or .png (case-insensitive); an Error for anything else.
GrayImage read_gray_image(const std::string& path);

}  // namespace swarmmap::world
