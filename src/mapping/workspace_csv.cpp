#include "mapping/workspace_csv.hpp"

#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace swarmmap::mapping {

Grid<std::uint8_t> parse_workspace_csv(const std::string& text, const std::string& name) {
  std::vector<std::vector<std::uint8_t>> rows;
  std::vector<int> row_lines;
  std::size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.empty()) continue;
    std::vector<std::uint8_t> row;
    std::size_t i = 0;
    for (;;) {
      // One field: optional spaces, 0 or 1 (also "0.0"/"1.0" as numpy writes floats), spaces.
      std::size_t j = l.find(',', i);
      std::string f = l.substr(i, j == std::string::npos ? std::string::npos : j - i);
      const auto a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
      f = a == std::string::npos ? "" : f.substr(a, b - a + 1);
      if (f == "0" || f == "0.0")
        row.push_back(0);
      else if (f == "1" || f == "1.0")
        row.push_back(1);
      else
        throw Error(name, line,
                    "cell " + std::to_string(row.size() + 1) + " is '" + f + "', expected 0 or 1");
      if (j == std::string::npos) break;
      i = j + 1;
    }
    if (!rows.empty() && row.size() != rows.front().size())
      throw Error(name, line,
                  "row has " + std::to_string(row.size()) + " cells, the first has " +
                      std::to_string(rows.front().size()));
    rows.push_back(std::move(row));
    row_lines.push_back(line);
  }
  if (rows.empty()) throw Error(name, 1, "empty workspace (no rows)");
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows.front().size());
  Grid<std::uint8_t> g(w, h, 0);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) g(x, h - 1 - r) = rows[r][x];
  return g;
}

Grid<std::uint8_t> read_workspace_csv(const std::string& path) {
  return parse_workspace_csv(read_file(path), path);
}

std::string format_workspace_csv(const Grid<std::uint8_t>& g) {
  std::string out;
  out.reserve(g.size() * 2);
  for (int y = g.height() - 1; y >= 0; --y) {
    for (int x = 0; x < g.width(); ++x) {
      if (x) out += ',';
      out += g(x, y) ? '1' : '0';
    }
    out += '\n';
  }
  return out;
}

void write_workspace_csv(const std::string& path, const Grid<std::uint8_t>& g) {
  write_file_atomic(path, format_workspace_csv(g));
}

}  // namespace swarmmap::mapping
