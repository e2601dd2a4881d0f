#include "report/figure.hpp"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace swarmmap::report {

Color colors::categorical(int i) {
  static constexpr Color tab10[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                                    {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                    {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                                    {0.09, 0.75, 0.81}};
  return tab10[((i % 10) + 10) % 10];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double t = first; t <= hi + step * 1e-9; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

Figure::Figure(int width_px, int height_px) : width_(width_px), height_(height_px) {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_);
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

Figure::~Figure() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Figure::set_color(Color c) {
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a);
}

void Figure::set_title(const std::string& title) {
  title_ = title;
}
void Figure::subtitle(const std::string& s) {
  subtitle_ = s;
  top_ = 62;
}

void Figure::set_axes(const AxesSpec& axes) {
  axes_ = axes;
  have_axes_ = true;
  plot_x0_ = left_;
  plot_y0_ = top_;
  plot_w_ = width_ - left_ - right_;
  plot_h_ = height_ - top_ - bottom_;
  const double dx = std::max(axes_.x_max - axes_.x_min, 1e-12);
  const double dy = std::max(axes_.y_max - axes_.y_min, 1e-12);
  sx_ = plot_w_ / dx;
  sy_ = plot_h_ / dy;
  if (axes_.equal_aspect) {
    const double s = std::min(sx_, sy_);
    sx_ = sy_ = s;
    // Centre the data in the plot area and shrink the frame to it.
    const double w = dx * s, h = dy * s;
    plot_x0_ += (plot_w_ - w) / 2;
    plot_y0_ += (plot_h_ - h) / 2;
    plot_w_ = w;
    plot_h_ = h;
  }
  ox_ = axes_.x_min;
  oy_ = axes_.y_min;
  // Background grid lines first, so that data draws over them.
  if (axes_.grid_lines) {
    cairo_save(cr_);
    set_color(colors::light_gray);
    cairo_set_line_width(cr_, 0.8);
    for (double t : nice_ticks(axes_.x_min, axes_.x_max)) {
      const Vec2 a = to_px({t, axes_.y_min}), b = to_px({t, axes_.y_max});
      cairo_move_to(cr_, a.x, a.y);
      cairo_line_to(cr_, b.x, b.y);
    }
    for (double t : nice_ticks(axes_.y_min, axes_.y_max)) {
      const Vec2 a = to_px({axes_.x_min, t}), b = to_px({axes_.x_max, t});
      cairo_move_to(cr_, a.x, a.y);
      cairo_line_to(cr_, b.x, b.y);
    }
    cairo_stroke(cr_);
    cairo_restore(cr_);
  }
  // Clip data drawing to the plot area.
  cairo_rectangle(cr_, plot_x0_, plot_y0_, plot_w_, plot_h_);
  cairo_clip(cr_);
}

Vec2 Figure::to_px(Vec2 d) const {
  return {plot_x0_ + (d.x - ox_) * sx_, plot_y0_ + plot_h_ - (d.y - oy_) * sy_};
}

void Figure::polyline(const std::vector<Vec2>& pts, Color c, double width_px, bool dashed) {
  if (pts.size() < 2) return;
  if (pts.size() > kPolylineFull && !dashed) {
    // A long line (an hour's trajectory: 120,000 samples a few hundredths of a pixel apart):
    // vertices closer than a quarter pixel to the last one kept are left out, and the last
    // vertex always kept. The stroke is the same to the eye and cairo's stroker does a fraction
    // of the work. A dashed line keeps every vertex (its dash phase follows the length).
    std::vector<Vec2> kept;
    kept.reserve(pts.size() / 4 + 2);
    Vec2 last = to_px(pts[0]);
    kept.push_back(pts[0]);
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const Vec2 p = to_px(pts[i]);
      if (std::hypot(p.x - last.x, p.y - last.y) < 0.25) continue;
      kept.push_back(pts[i]);
      last = p;
    }
    kept.push_back(pts.back());
    stroke_polyline(kept, c, width_px, dashed);
    return;
  }
  stroke_polyline(pts, c, width_px, dashed);
}

void Figure::stroke_polyline(const std::vector<Vec2>& pts, Color c, double width_px, bool dashed) {
  cairo_save(cr_);
  set_color(c);
  cairo_set_line_width(cr_, width_px);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  if (dashed) {
    const double d[] = {6.0, 4.0};
    cairo_set_dash(cr_, d, 2, 0);
  }
  const Vec2 p0 = to_px(pts[0]);
  cairo_move_to(cr_, p0.x, p0.y);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 p = to_px(pts[i]);
    cairo_line_to(cr_, p.x, p.y);
  }
  cairo_stroke(cr_);
  cairo_restore(cr_);
}

void Figure::markers(const std::vector<Vec2>& pts, Color c, double radius_px) {
  cairo_save(cr_);
  set_color(c);
  if (pts.size() <= kMarkersOnePath) {
    for (const auto& d : pts) {
      const Vec2 p = to_px(d);
      cairo_new_sub_path(cr_);
      cairo_arc(cr_, p.x, p.y, radius_px, 0, 2 * M_PI);
    }
    cairo_fill(cr_);
  } else {
    // Many markers (an hour's obstacle points: half a million): cairo tessellating and filling
    // every disc cost more than the hour's simulation. Instead each marker's coverage is
    // stamped into one alpha mask of the image, from a disc cairo drew once per 1/16-pixel
    // phase, and the colour is painted through the mask once (under the plot's clip). A disc
    // lands within 1/32 pixel of its centre; overlapping discs' coverages of a pixel combine as
    // cairo's OVER does (1 - (1 - a)(1 - b)), so dense clusters read as dark as they did when
    // the discs were filled in batches.
    // Markers whose centres fall in the same 1/8-pixel cell are stamped once.
    constexpr int kPhases = 16;
    const int half = static_cast<int>(std::ceil(radius_px)) + 1;
    const int side = 2 * half + 1;
    std::vector<std::uint8_t> stamps(static_cast<std::size_t>(kPhases) * kPhases * side * side);
    {
      cairo_surface_t* st = cairo_image_surface_create(CAIRO_FORMAT_A8, side, side);
      cairo_t* sc = cairo_create(st);
      const int sstride = cairo_image_surface_get_stride(st);
      for (int fy = 0; fy < kPhases; ++fy)
        for (int fx = 0; fx < kPhases; ++fx) {
          cairo_set_operator(sc, CAIRO_OPERATOR_CLEAR);
          cairo_paint(sc);
          cairo_set_operator(sc, CAIRO_OPERATOR_OVER);
          cairo_new_path(sc);
          cairo_arc(sc, half + static_cast<double>(fx) / kPhases,
                    half + static_cast<double>(fy) / kPhases, radius_px, 0, 2 * M_PI);
          cairo_fill(sc);
          cairo_surface_flush(st);
          const std::uint8_t* src = cairo_image_surface_get_data(st);
          std::uint8_t* dst = &stamps[(static_cast<std::size_t>(fy) * kPhases + fx) * side * side];
          for (int y = 0; y < side; ++y)
            std::copy_n(src + static_cast<std::size_t>(y) * sstride, side, dst + y * side);
        }
      cairo_destroy(sc);
      cairo_surface_destroy(st);
    }
    cairo_surface_t* mask = cairo_image_surface_create(CAIRO_FORMAT_A8, width_, height_);
    cairo_surface_flush(mask);
    std::uint8_t* m = cairo_image_surface_get_data(mask);
    const int mstride = cairo_image_surface_get_stride(mask);
    // One bit per 1/8-pixel cell of the image and a margin of `side` pixels around it.
    const std::int64_t qw = (static_cast<std::int64_t>(width_) + 2 * side) * 8;
    const std::int64_t qh = (static_cast<std::int64_t>(height_) + 2 * side) * 8;
    std::vector<std::uint64_t> seen(static_cast<std::size_t>((qw * qh + 63) / 64), 0);
    for (const auto& d : pts) {
      const Vec2 p = to_px(d);
      // Far outside the image (or not finite): nothing to draw.
      if (!(p.x > -side && p.x < width_ + side && p.y > -side && p.y < height_ + side)) continue;
      const auto qx = std::clamp(static_cast<std::int64_t>(std::floor((p.x + side) * 8.0)),
                                 std::int64_t{0}, qw - 1);
      const auto qy = std::clamp(static_cast<std::int64_t>(std::floor((p.y + side) * 8.0)),
                                 std::int64_t{0}, qh - 1);
      const auto bit = static_cast<std::uint64_t>(qy * qw + qx);
      std::uint64_t& word = seen[bit / 64];
      const std::uint64_t mask_bit = std::uint64_t{1} << (bit % 64);
      if (word & mask_bit) continue;
      word |= mask_bit;
      const auto sx = static_cast<std::int64_t>(std::lround(p.x * kPhases));
      const auto sy = static_cast<std::int64_t>(std::lround(p.y * kPhases));
      const auto ix = static_cast<int>(sx >= 0 ? sx / kPhases : -((-sx + kPhases - 1) / kPhases));
      const auto iy = static_cast<int>(sy >= 0 ? sy / kPhases : -((-sy + kPhases - 1) / kPhases));
      const int fx = static_cast<int>(sx - static_cast<std::int64_t>(ix) * kPhases);
      const int fy = static_cast<int>(sy - static_cast<std::int64_t>(iy) * kPhases);
      const std::uint8_t* stamp =
          &stamps[(static_cast<std::size_t>(fy) * kPhases + fx) * side * side];
      for (int y = 0; y < side; ++y) {
        const int py = iy - half + y;
        if (py < 0 || py >= height_) continue;
        std::uint8_t* row = m + static_cast<std::size_t>(py) * mstride;
        for (int x = 0; x < side; ++x) {
          const int px = ix - half + x;
          if (px < 0 || px >= width_) continue;
          const int a = row[px], b = stamp[y * side + x];
          row[px] = static_cast<std::uint8_t>(a + b - (a * b + 127) / 255);
        }
      }
    }
    cairo_surface_mark_dirty(mask);
    cairo_mask_surface(cr_, mask, 0, 0);
    cairo_surface_destroy(mask);
  }
  cairo_restore(cr_);
}

void Figure::polygon(const std::vector<Vec2>& pts, Color fill, Color stroke, double stroke_px) {
  if (pts.size() < 3) return;
  cairo_save(cr_);
  const Vec2 p0 = to_px(pts[0]);
  cairo_move_to(cr_, p0.x, p0.y);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 p = to_px(pts[i]);
    cairo_line_to(cr_, p.x, p.y);
  }
  cairo_close_path(cr_);
  set_color(fill);
  cairo_fill_preserve(cr_);
  set_color(stroke);
  cairo_set_line_width(cr_, stroke_px);
  cairo_stroke(cr_);
  cairo_restore(cr_);
}

void Figure::rectangle(Vec2 mn, Vec2 mx, Color fill, Color stroke, double stroke_px) {
  polygon({mn, {mx.x, mn.y}, mx, {mn.x, mx.y}}, fill, stroke, stroke_px);
}

void Figure::circle(Vec2 center, double radius_data, Color fill, Color stroke, double stroke_px) {
  cairo_save(cr_);
  const Vec2 p = to_px(center);
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, p.x, p.y, radius_data * sx_, 0, 2 * M_PI);
  set_color(fill);
  cairo_fill_preserve(cr_);
  set_color(stroke);
  cairo_set_line_width(cr_, stroke_px);
  cairo_stroke(cr_);
  cairo_restore(cr_);
}

void Figure::pose_arrow(const Pose2& pose, double length_data, Color c, double width_px) {
  const Vec2 tip = pose.position + pose.heading() * length_data;
  polyline({pose.position, tip}, c, width_px);
  markers({pose.position}, c, width_px * 2);
  const Vec2 l = tip - pose.heading().rotated(0.5) * (length_data * 0.35);
  const Vec2 r = tip - pose.heading().rotated(-0.5) * (length_data * 0.35);
  polyline({l, tip, r}, c, width_px);
}

void Figure::text(Vec2 at, const std::string& s, Color c, double size_px, bool centred) {
  cairo_save(cr_);
  cairo_set_font_size(cr_, size_px);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, s.c_str(), &ext);
  const Vec2 p = to_px(at);
  set_color(c);
  if (centred)
    cairo_move_to(cr_, p.x - ext.width / 2 - ext.x_bearing, p.y - ext.height / 2 - ext.y_bearing);
  else
    cairo_move_to(cr_, p.x, p.y);
  cairo_show_text(cr_, s.c_str());
  cairo_restore(cr_);
}

void Figure::cells(const Grid<std::uint8_t>& grid, Vec2 origin, double res, Color one,
                   bool zero_transparent) {
  cairo_save(cr_);
  cairo_set_antialias(cr_, CAIRO_ANTIALIAS_NONE);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const std::uint8_t v = grid(x, y);
      if (v == 0 && zero_transparent) continue;
      const double f = v / 255.0;
      // Values 1 (binary occupied) and 255 draw the full colour; others shade toward white.
      const double k = v == 1 ? 1.0 : f;
      set_color({1 - k * (1 - one.r), 1 - k * (1 - one.g), 1 - k * (1 - one.b), one.a});
      const Vec2 a = to_px(origin + Vec2{x * res, (y + 1) * res});
      const Vec2 b = to_px(origin + Vec2{(x + 1) * res, y * res});
      cairo_rectangle(cr_, std::floor(a.x), std::floor(a.y), std::ceil(b.x) - std::floor(a.x),
                      std::ceil(b.y) - std::floor(a.y));
      cairo_fill(cr_);
    }
  }
  cairo_restore(cr_);
}

void Figure::legend_outside(double width_px) {
  legend_outside_ = true;
  right_ = width_px + 24;
}

void Figure::legend(const std::string& label, Color c, LegendKind kind) {
  legend_.push_back({label, c, kind});
}

void Figure::draw_frame() {
  cairo_reset_clip(cr_);
  cairo_save(cr_);
  set_color(colors::black);
  cairo_set_font_size(cr_, 16);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, title_.c_str(), &ext);
  cairo_move_to(cr_, (width_ - ext.width) / 2 - ext.x_bearing, 28);
  cairo_show_text(cr_, title_.c_str());
  if (!subtitle_.empty()) {
    cairo_set_font_size(cr_, 11);
    cairo_text_extents(cr_, subtitle_.c_str(), &ext);
    set_color(colors::gray);
    cairo_move_to(cr_, (width_ - ext.width) / 2 - ext.x_bearing, 48);
    cairo_show_text(cr_, subtitle_.c_str());
  }
  if (have_axes_) {
    set_color(colors::black);
    cairo_set_line_width(cr_, 1.0);
    cairo_rectangle(cr_, plot_x0_, plot_y0_, plot_w_, plot_h_);
    cairo_stroke(cr_);
    cairo_set_font_size(cr_, 11);
    auto label = [&](double v) {
      std::string s = fmt::format("{:g}", v);
      return s;
    };
    for (double t : nice_ticks(axes_.x_min, axes_.x_max)) {
      const Vec2 p = to_px({t, axes_.y_min});
      cairo_move_to(cr_, p.x, p.y);
      cairo_line_to(cr_, p.x, p.y + 5);
      cairo_stroke(cr_);
      const std::string s = label(t);
      cairo_text_extents(cr_, s.c_str(), &ext);
      cairo_move_to(cr_, p.x - ext.width / 2 - ext.x_bearing, p.y + 18);
      cairo_show_text(cr_, s.c_str());
    }
    for (double t : nice_ticks(axes_.y_min, axes_.y_max)) {
      const Vec2 p = to_px({axes_.x_min, t});
      cairo_move_to(cr_, p.x, p.y);
      cairo_line_to(cr_, p.x - 5, p.y);
      cairo_stroke(cr_);
      const std::string s = label(t);
      cairo_text_extents(cr_, s.c_str(), &ext);
      cairo_move_to(cr_, p.x - 8 - ext.width - ext.x_bearing, p.y - ext.height / 2 - ext.y_bearing);
      cairo_show_text(cr_, s.c_str());
    }
    cairo_set_font_size(cr_, 13);
    cairo_text_extents(cr_, axes_.x_label.c_str(), &ext);
    cairo_move_to(cr_, plot_x0_ + plot_w_ / 2 - ext.width / 2 - ext.x_bearing,
                  plot_y0_ + plot_h_ + 40);
    cairo_show_text(cr_, axes_.x_label.c_str());
    cairo_text_extents(cr_, axes_.y_label.c_str(), &ext);
    cairo_save(cr_);
    cairo_move_to(cr_, plot_x0_ - 50, plot_y0_ + plot_h_ / 2 + ext.width / 2);
    cairo_rotate(cr_, -M_PI / 2);
    cairo_show_text(cr_, axes_.y_label.c_str());
    cairo_restore(cr_);
  }
  cairo_restore(cr_);
}

Vec2 Figure::legend_size() {
  cairo_save(cr_);
  cairo_set_font_size(cr_, 11);
  double w = 0;
  for (const auto& e : legend_) {
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, e.label.c_str(), &ext);
    w = std::max(w, ext.x_advance);
  }
  cairo_restore(cr_);
  const double row = 16, pad = 6, sw = 22;
  return {w + sw + 3 * pad, legend_.size() * row + pad};
}

void Figure::make_room_for_legend() {
  if (legend_.empty() || !have_axes_ || legend_outside_) return;
  // A legend over the axes hides part of the data (a map's walls, a trajectory): it goes right
  // of the frame, where draw_legend puts a legend_outside one.
  legend_outside_ = true;
  const Vec2 size = legend_size();
  const int w = std::max(width_, static_cast<int>(std::ceil(plot_x0_ + plot_w_ + 12 + size.x + 6)));
  const int h = std::max(height_, static_cast<int>(std::ceil(plot_y0_ + 6 + size.y + 6)));
  if (w == width_ && h == height_) return;
  cairo_surface_t* grown = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(grown);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_surface(cr, surface_, 0, 0);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
  surface_ = grown;
  cr_ = cr;
  width_ = w;
  height_ = h;
}

void Figure::draw_legend() {
  if (legend_.empty()) return;
  cairo_save(cr_);
  cairo_set_font_size(cr_, 11);
  const double row = 16, pad = 6, sw = 22;
  const Vec2 size = legend_size();
  const double bw = size.x, bh = size.y;
  const double x0 = legend_outside_ && have_axes_
                        ? plot_x0_ + plot_w_ + 12
                        : (have_axes_ ? plot_x0_ + plot_w_ : width_) - bw - 6;
  const double y0 = (have_axes_ ? plot_y0_ : 0) + 6;
  legend_box_ = PixelRect{x0, y0, bw, bh};
  set_color(colors::white.with_alpha(0.88));
  cairo_rectangle(cr_, x0, y0, bw, bh);
  cairo_fill_preserve(cr_);
  set_color(colors::gray);
  cairo_set_line_width(cr_, 0.8);
  cairo_stroke(cr_);
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    const auto& e = legend_[i];
    const double cy = y0 + pad + row * i + row / 2 - 2;
    set_color(e.color);
    switch (e.kind) {
      case LegendKind::Line:
        cairo_set_line_width(cr_, 2.5);
        cairo_move_to(cr_, x0 + pad, cy);
        cairo_line_to(cr_, x0 + pad + sw, cy);
        cairo_stroke(cr_);
        break;
      case LegendKind::Marker:
        cairo_arc(cr_, x0 + pad + sw / 2, cy, 3.5, 0, 2 * M_PI);
        cairo_fill(cr_);
        break;
      case LegendKind::Patch:
        cairo_rectangle(cr_, x0 + pad, cy - 5, sw, 10);
        cairo_fill(cr_);
        break;
    }
    set_color(colors::black);
    cairo_move_to(cr_, x0 + 2 * pad + sw, cy + 4);
    cairo_show_text(cr_, e.label.c_str());
  }
  cairo_restore(cr_);
}

namespace {
void png_append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}
void png_no_flush(png_structp) {}
[[noreturn]] void png_fail(png_structp png, png_const_charp) {
  png_longjmp(png, 1);
}
void png_quiet(png_structp, png_const_charp) {}
}  // namespace

std::string encode_png_rgba(const std::uint8_t* argb32, int width, int height, int stride) {
  // The pixels cairo's own writer would give (8-bit RGBA, premultiplication undone as cairo
  // does), encoded with one cheap filter and fast deflate: cairo's writer tries every filter
  // on every row at zlib's default level, which cost more than drawing the plots themselves.
  std::string out;
  std::vector<std::uint8_t> row(static_cast<std::size_t>(width) * 4);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_fail, png_quiet);
  if (!png) throw Error("cannot start the PNG encoder");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error("cannot encode PNG");
  }
  png_set_write_fn(png, &out, png_append, png_no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    const auto* src =
        reinterpret_cast<const std::uint32_t*>(argb32 + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width; ++x) {
      const std::uint32_t p = src[x];
      const std::uint32_t a = p >> 24;
      std::uint8_t* d = &row[static_cast<std::size_t>(x) * 4];
      if (a == 0) {
        d[0] = d[1] = d[2] = d[3] = 0;
        continue;
      }
      const std::uint32_t r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, b = p & 0xff;
      d[0] = static_cast<std::uint8_t>((r * 255 + a / 2) / a);
      d[1] = static_cast<std::uint8_t>((g * 255 + a / 2) / a);
      d[2] = static_cast<std::uint8_t>((b * 255 + a / 2) / a);
      d[3] = static_cast<std::uint8_t>(a);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

void Figure::write_png(const std::string& path) {
  draw_frame();
  make_room_for_legend();
  draw_legend();
  cairo_surface_flush(surface_);
  std::string bytes;
  try {
    bytes = encode_png_rgba(cairo_image_surface_get_data(surface_), width_, height_,
                            cairo_image_surface_get_stride(surface_));
  } catch (const Error&) {
    throw Error(path, 0, "cannot encode PNG");
  }
  write_file_atomic(path, bytes);
}

}  // namespace swarmmap::report
