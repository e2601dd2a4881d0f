#include "world/gray_image.hpp"

#include <fmt/format.h>
#include <png.h>

#include <cmath>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <limits>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text.hpp"

namespace swarmmap::world {
namespace {

constexpr long long kMaxPixels = 20000LL * 20000LL;  // 400 Mpixel: beyond this, a corrupt header

// Reads the PGM header and P2 tokens, tracking the line for messages.
struct PgmCursor {
  const std::string& text;
  const std::string& path;
  std::size_t pos = 0;
  int line = 1;

  void skip_space_and_comments() {
    while (pos < text.size()) {
      const char c = text[pos];
      if (c == '#') {
        while (pos < text.size() && text[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line;
        ++pos;
      } else {
        break;
      }
    }
  }
  long long number(const char* what) {
    skip_space_and_comments();
    if (pos >= text.size()) throw Error(path, line, fmt::format("file ends before the {}", what));
    long long v = 0;
    const std::size_t start = pos;
    while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) {
      v = v * 10 + (text[pos] - '0');
      if (v > std::numeric_limits<int>::max())
        throw Error(path, line, fmt::format("{} is too large", what));
      ++pos;
    }
    if (pos == start || (pos < text.size() &&
                         !std::isspace(static_cast<unsigned char>(text[pos])) && text[pos] != '#'))
      throw Error(path, line, fmt::format("expected a non-negative integer for the {}", what));
    return v;
  }
};

std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

}  // namespace

GrayImage read_pgm(const std::string& path) {
  const std::string text = read_file(path);
  if (text.size() < 2 || text[0] != 'P' || (text[1] != '5' && text[1] != '2'))
    throw Error(path, 1, "not a PGM file (expected magic number P5 or P2)");
  const bool binary = text[1] == '5';
  PgmCursor cur{text, path};
  cur.pos = 2;
  GrayImage img;
  img.width = static_cast<int>(cur.number("width"));
  img.height = static_cast<int>(cur.number("height"));
  const int header_line = cur.line;
  img.max_value = static_cast<int>(cur.number("maximum grey value"));
  if (img.width <= 0 || img.height <= 0)
    throw Error(path, header_line,
                fmt::format("image size {} x {} is empty", img.width, img.height));
  if (static_cast<long long>(img.width) * img.height > kMaxPixels)
    throw Error(path, header_line,
                fmt::format("image size {} x {} is too large", img.width, img.height));
  if (img.max_value < 1 || img.max_value > 65535)
    throw Error(path, cur.line,
                fmt::format("maximum grey value {} is not in 1..65535", img.max_value));
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  // The raster is allocated only once the file is known to hold it (P5: checked below; P2:
  // grown as pixels are read), so a short file with a huge header is refused, not bad_alloc.
  if (binary) {
    // Exactly one whitespace character separates the header from the raster.
    if (cur.pos >= text.size() || !std::isspace(static_cast<unsigned char>(text[cur.pos])))
      throw Error(path, cur.line, "expected whitespace after the maximum grey value");
    const int data_line = cur.line + (text[cur.pos] == '\n' ? 1 : 0);
    ++cur.pos;
    const std::size_t bpp = img.max_value > 255 ? 2 : 1;
    const std::size_t have = text.size() - cur.pos;
    if (have < n * bpp)
      throw Error(path, data_line,
                  fmt::format("pixel data ends after {} of {} pixels", have / bpp, n));
    const auto* p = reinterpret_cast<const unsigned char*>(text.data() + cur.pos);
    img.gray.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned v = bpp == 2 ? (p[2 * i] << 8 | p[2 * i + 1]) : p[i];
      if (static_cast<int>(v) > img.max_value)
        throw Error(path, data_line,
                    fmt::format("pixel {} has value {} above the maximum {}", i, v, img.max_value));
      img.gray[i] = static_cast<std::uint16_t>(v);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      cur.skip_space_and_comments();
      if (cur.pos >= text.size())
        throw Error(path, cur.line, fmt::format("pixel data ends after {} of {} pixels", i, n));
      const long long v = cur.number("pixel value");
      if (v > img.max_value)
        throw Error(path, cur.line,
                    fmt::format("pixel value {} is above the maximum {}", v, img.max_value));
      img.gray.push_back(static_cast<std::uint16_t>(v));
    }
  }
  return img;
}

GrayImage read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw Error(path, 0, fmt::format("cannot read PNG: {}", png.message));
  if (static_cast<long long>(png.width) * png.height > kMaxPixels) {
    png_image_free(&png);
    throw Error(path, 0, fmt::format("image size {} x {} is too large", png.width, png.height));
  }
  // Before allocating what the header claims: deflate cannot expand more than 1032:1 (RFC 1951:
  // a 258-byte match costs at least 2 bits), and the smallest raster a PNG of this size can have
  // is 1 bit per pixel plus a filter byte per row, so a file too short to hold it is refused.
  {
    std::error_code ec;
    const auto file_bytes = std::filesystem::file_size(path, ec);
    const long double least_raw =
        static_cast<long double>(png.height) * (1.0L + std::ceil(png.width / 8.0L));
    if (!ec && least_raw > 1032.0L * static_cast<long double>(file_bytes) + 1032.0L) {
      png_image_free(&png);
      throw Error(path, 0,
                  fmt::format("image size {} x {} cannot be held in a {}-byte file (truncated or "
                              "corrupt header)",
                              png.width, png.height, file_bytes));
    }
  }
  png.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) {
    const std::string msg = png.message;
    png_image_free(&png);
    throw Error(path, 0, fmt::format("cannot decode PNG: {}", msg));
  }
  GrayImage img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.max_value = 255;
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  img.gray.resize(n);
  bool any_transparent = false;
  std::vector<std::uint8_t> alpha(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &rgba[4 * i];
    img.gray[i] = static_cast<std::uint16_t>((p[0] + p[1] + p[2] + 1) / 3);
    alpha[i] = p[3];
    any_transparent |= p[3] != 255;
  }
  if (any_transparent) img.alpha = std::move(alpha);
  return img;
}

GrayImage read_gray_image(const std::string& path) {
  const std::string e = lower_ext(path);
  if (e == ".pgm") return read_pgm(path);
  if (e == ".png") return read_png(path);
  throw Error(path, 0,
              fmt::format("unsupported image type {} (expected .pgm or .png)", quote_text(e)));
}

}  // namespace swarmmap::world
