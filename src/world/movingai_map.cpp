#include "world/movingai_map.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "world/ros_map.hpp"

namespace swarmmap::world {
namespace {

// Splits text into lines, dropping a trailing '\r' (files written on Windows).
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(std::move(l));
    pos = end + 1;
  }
  return lines;
}

int parse_int(const std::string& s, const std::string& file, int line, const char* what) {
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size())
    throw Error(file, line, std::string(what) + " is not an integer: " + quote_text(s));
  return v;
}

double parse_double(const std::string& s, const std::string& file, int line, const char* what) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
    throw Error(file, line, std::string(what) + " is not a number: " + quote_text(s));
  return v;
}

// "key value" header line.
int header_int(const std::vector<std::string>& lines, std::size_t i, const char* key,
               const std::string& file) {
  const int line = static_cast<int>(i) + 1;
  if (i >= lines.size()) throw Error(file, line, std::string("missing '") + key + " N' line");
  std::istringstream in(lines[i]);
  std::string k, v, extra;
  in >> k >> v;
  if (k != key || v.empty() || (in >> extra))
    throw Error(file, line, std::string("expected '") + key + " N', got " + quote_text(lines[i]));
  const int n = parse_int(v, file, line, key);
  if (n < 1 || n > 100000) throw Error(file, line, std::string(key) + " must be in 1..100000");
  return n;
}

}  // namespace

Grid<std::uint8_t> parse_movingai_grid(const std::string& text, const std::string& name) {
  const auto lines = split_lines(text);
  if (lines.empty() || lines[0].rfind("type ", 0) != 0)
    throw Error(name, 1, "expected 'type octile' (not a Moving AI .map file)");
  const int height = header_int(lines, 1, "height", name);
  const int width = header_int(lines, 2, "width", name);
  if (lines.size() < 4 || lines[3] != "map") throw Error(name, 4, "expected the line 'map'");
  // Every row the header claims is checked against the text actually present before the grid
  // is allocated: a short file claiming 100000 x 100000 is refused here, not by bad_alloc.
  for (int y = 0; y < height; ++y) {
    const std::size_t li = 4 + static_cast<std::size_t>(y);
    const int line = static_cast<int>(li) + 1;
    if (li >= lines.size())
      throw Error(
          name, line,
          "map ends after " + std::to_string(y) + " of " + std::to_string(height) + " rows");
    if (static_cast<int>(lines[li].size()) != width)
      throw Error(name, line,
                  "row has " + std::to_string(lines[li].size()) + " characters, width is " +
                      std::to_string(width));
  }
  Grid<std::uint8_t> g(width, height, 0);
  for (int y = 0; y < height; ++y) {
    const std::string& row = lines[4 + static_cast<std::size_t>(y)];
    for (int x = 0; x < width; ++x) {
      const char c = row[x];
      g(x, y) = (c == '.' || c == 'G' || c == 'S') ? 0 : 1;
    }
  }
  for (std::size_t li = 4 + height; li < lines.size(); ++li)
    if (!lines[li].empty())
      throw Error(name, static_cast<int>(li) + 1,
                  "text after the last of the " + std::to_string(height) + " map rows");
  return g;
}

Grid<std::uint8_t> read_movingai_grid(const std::string& path) {
  return parse_movingai_grid(read_file(path), path);
}

World load_movingai_map(const std::string& path, double cell_size_m, double obstacle_height_m) {
  if (!(cell_size_m > 0)) throw Error(path, 0, "cell size must be positive");
  const Grid<std::uint8_t> file = read_movingai_grid(path);
  SourceGrid sg;
  sg.occupied = Grid<std::uint8_t>(file.width(), file.height(), 0);
  for (int y = 0; y < file.height(); ++y)
    for (int x = 0; x < file.width(); ++x) sg.occupied(x, y) = file(x, file.height() - 1 - y);
  sg.resolution_m = cell_size_m;
  sg.origin = {0, 0};
  sg.file_rows_top_down = true;
  // Boxes merged from the occupied cells (world/rectangle_merge.hpp) for the simulator; the
  // exact cells stay in source_grid.
  World w = world_from_grid(std::move(sg), 0.0, obstacle_height_m);
  w.name = std::filesystem::path(path).stem().string();
  w.source_path = path;
  return w;
}

std::vector<MovingAiProblem> parse_movingai_scen(const std::string& text, const std::string& name) {
  const auto lines = split_lines(text);
  if (lines.empty()) throw Error(name, 1, "empty file (expected 'version 1')");
  {
    std::istringstream in(lines[0]);
    std::string k, v;
    in >> k >> v;
    if (k != "version" || (v != "1" && v != "1.0"))
      throw Error(name, 1, fmt::format("expected 'version 1', got {}", quote_text(lines[0])));
  }
  std::vector<MovingAiProblem> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    if (lines[i].empty()) continue;
    std::vector<std::string> f;
    std::size_t pos = 0;
    for (;;) {
      const std::size_t tab = lines[i].find('\t', pos);
      f.push_back(lines[i].substr(pos, tab == std::string::npos ? std::string::npos : tab - pos));
      if (tab == std::string::npos) break;
      pos = tab + 1;
    }
    if (f.size() != 9)
      throw Error(name, line, "expected 9 tab-separated fields, got " + std::to_string(f.size()));
    MovingAiProblem p;
    p.bucket = parse_int(f[0], name, line, "bucket");
    p.map = f[1];
    if (p.map.empty()) throw Error(name, line, "empty map name");
    p.map_width = parse_int(f[2], name, line, "map width");
    p.map_height = parse_int(f[3], name, line, "map height");
    p.start_x = parse_int(f[4], name, line, "start x");
    p.start_y = parse_int(f[5], name, line, "start y");
    p.goal_x = parse_int(f[6], name, line, "goal x");
    p.goal_y = parse_int(f[7], name, line, "goal y");
    p.optimal_length = parse_double(f[8], name, line, "optimal length");
    if (p.map_width < 1 || p.map_height < 1) throw Error(name, line, "map size must be positive");
    if (p.optimal_length < 0) throw Error(name, line, "optimal length must be >= 0");
    p.line = line;
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<MovingAiProblem> read_movingai_scen(const std::string& path) {
  return parse_movingai_scen(read_file(path), path);
}

}  // namespace swarmmap::world
