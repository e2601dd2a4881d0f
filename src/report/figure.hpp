// A figure: one cairo image with a title, axes in data units (ticks, labels with units), a
// legend, and drawing in data coordinates. Every plot of swarmmap (world views, routes,
// trajectories, error curves) is a Figure, so they all look alike and read on their own.
// Data y grows upward (north); pixel y grows downward.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/pose2.hpp"

namespace swarmmap::report {

struct Color {
  double r = 0, g = 0, b = 0, a = 1;
  Color with_alpha(double alpha) const { return {r, g, b, alpha}; }
};

namespace colors {
inline constexpr Color black{0, 0, 0}, white{1, 1, 1}, gray{0.55, 0.55, 0.55},
    light_gray{0.88, 0.88, 0.88}, red{0.84, 0.15, 0.16}, green{0.17, 0.63, 0.17},
    blue{0.12, 0.47, 0.71}, orange{1.0, 0.5, 0.05}, purple{0.58, 0.4, 0.74},
    brown{0.55, 0.34, 0.29}, wall{0.25, 0.25, 0.28}, box{0.55, 0.40, 0.22};
/// A categorical colour (robot 0, 1, 2, ...): the ten "tab10" hues.
Color categorical(int i);
}  // namespace colors

enum class LegendKind { Line, Marker, Patch };

struct AxesSpec {
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< data range shown
  std::string x_label = "x (m)";
  std::string y_label = "y (m)";
  bool equal_aspect = true;  ///< one data unit is the same length on both axes (maps)
  bool grid_lines = true;
};

/// Where a figure's data coordinates land in its image (valid once the axes are set): for
/// callers that annotate an image or check one (tests read pixels at data points).
struct PixelMapping {
  Vec2 origin_px;              ///< pixel of data point (0, 0) (may lie outside the image)
  double px_per_unit_x = 1.0;  ///< pixels per data unit along x
  double px_per_unit_y = 1.0;  ///< pixels per data unit along y (pixel y grows downward)
  Vec2 to_px(Vec2 d) const {
    return {origin_px.x + d.x * px_per_unit_x, origin_px.y - d.y * px_per_unit_y};
  }
};

/// A rectangle in image pixels (y down).
struct PixelRect {
  double x = 0, y = 0, w = 0, h = 0;
  /// True when the two share interior area (touching edges do not count).
  bool intersects(const PixelRect& o) const {
    return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h;
  }
};

class Figure {
 public:
  Figure(int width_px, int height_px);
  ~Figure();
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  void set_title(const std::string& title);
  /// Sets the data range and labels; call before drawing in data coordinates.
  void set_axes(const AxesSpec& axes);

  // Drawing in data coordinates (widths and sizes in pixels unless named _data).
  void polyline(const std::vector<Vec2>& pts, Color c, double width_px = 1.5, bool dashed = false);
  void markers(const std::vector<Vec2>& pts, Color c, double radius_px = 2.0);
  void polygon(const std::vector<Vec2>& pts, Color fill, Color stroke, double stroke_px = 1.0);
  void rectangle(Vec2 min, Vec2 max, Color fill, Color stroke, double stroke_px = 1.0);
  void circle(Vec2 center, double radius_data, Color fill, Color stroke, double stroke_px = 1.0);
  /// An arrow for a pose: a dot at the position and a line along the heading.
  void pose_arrow(const Pose2& pose, double length_data, Color c, double width_px = 2.0);
  /// Text anchored at a data point, centred on it when centred is true.
  void text(Vec2 at, const std::string& s, Color c, double size_px = 12.0, bool centred = true);
  /// A raster of cells: cell (x, y) covers origin + [x, x+1) * res, row 0 at the south.
  /// Each cell's colour comes from the palette by value (value 0 is left transparent when
  /// zero_transparent).
  void cells(const Grid<std::uint8_t>& grid, Vec2 origin, double resolution, Color one,
             bool zero_transparent = true);

  /// Adds a legend entry. With axes the legend is drawn right of them, never over the data: in
  /// the column legend_outside reserved, else in the margin, the image growing to the right (and
  /// down) when the margin is too narrow. Without axes: the image's top-right corner.
  void legend(const std::string& label, Color c, LegendKind kind = LegendKind::Line);
  /// Reserves a column `width_px` wide right of the axes for the legend (call before set_axes:
  /// the plot area shrinks to make room, and the image keeps its size).
  void legend_outside(double width_px);
  /// A note line under the title (smaller text), e.g. the metrics of a run.
  void subtitle(const std::string& s);

  /// Writes the PNG atomically (temp file + rename). Error naming the path on failure.
  void write_png(const std::string& path);

  /// Direct access for special views (isometric 3D): pixel coordinates, y down.
  cairo_t* cairo() { return cr_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// Maps a data point to pixels (valid after set_axes).
  Vec2 to_px(Vec2 data) const;
  /// Pixels per data unit along x.
  double px_per_unit() const { return sx_; }
  /// The data-to-pixel mapping of the axes (valid after set_axes).
  PixelMapping mapping() const { return {to_px({0, 0}), sx_, sy_}; }
  /// The axes as set (data range and labels).
  const AxesSpec& axes() const { return axes_; }
  /// The plot area, the axes' frame (px; valid after set_axes).
  PixelRect plot_area() const { return {plot_x0_, plot_y0_, plot_w_, plot_h_}; }
  /// Where the legend box was drawn (px), once write_png has run; empty without a legend.
  const std::optional<PixelRect>& legend_box() const { return legend_box_; }

 private:
  /// Markers drawn as one path up to this many (above it, stamped into a mask), polylines stroked
  /// with every vertex up to kPolylineFull (above it, quarter-pixel thinning): small plots are
  /// drawn exactly as before.
  static constexpr std::size_t kMarkersOnePath = 4096;
  static constexpr std::size_t kPolylineFull = 4096;
  void stroke_polyline(const std::vector<Vec2>& pts, Color c, double width_px, bool dashed);
  void draw_frame();
  /// The legend box's size (px) at the legend's font.
  Vec2 legend_size();
  /// Moves the legend right of the axes, growing the image when its margin is too narrow.
  void make_room_for_legend();
  void draw_legend();
  void set_color(Color c);

  int width_, height_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  AxesSpec axes_;
  bool have_axes_ = false;
  bool legend_outside_ = false;
  std::string title_, subtitle_;
  double left_ = 72, right_ = 24, top_ = 46, bottom_ = 56;
  double plot_x0_ = 0, plot_y0_ = 0, plot_w_ = 0, plot_h_ = 0;  ///< plot area (px)
  double sx_ = 1, sy_ = 1;                                      ///< px per data unit
  double ox_ = 0, oy_ = 0;                                      ///< data origin offset
  struct LegendEntry {
    std::string label;
    Color color;
    LegendKind kind;
  };
  std::vector<LegendEntry> legend_;
  std::optional<PixelRect> legend_box_;
};

/// An ARGB32 image (cairo's premultiplied, native-endian words; `stride` bytes per row) as PNG
/// bytes: 8-bit RGBA, the pixels cairo_surface_write_to_png would write, encoded faster (one
/// filter, deflate level 3). Error when libpng fails.
std::string encode_png_rgba(const std::uint8_t* argb32, int width, int height, int stride);

/// "Nice" tick positions (1, 2, 5 x 10^k steps) covering [lo, hi] with about `target` ticks.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace swarmmap::report
