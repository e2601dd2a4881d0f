#include "planning/path_smoothing.hpp"

#include <cmath>

#include "planning/line_of_sight.hpp"

namespace swarmmap::planning {

std::vector<Cell> shortcut_path(const GridMap& map, const std::vector<Cell>& path) {
  if (path.size() <= 2) return path;
  std::vector<Cell> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    // Farthest vertex visible from path[i]; the next one always is (it is adjacent or was
    // already in line of sight when planned).
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !line_of_sight(map, path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

std::vector<Vec2> to_waypoints(const std::vector<Cell>& path, const GridFrame& f) {
  std::vector<Vec2> out;
  out.reserve(path.size());
  for (const Cell& c : path) {
    const double row = f.rows_top_down ? (f.height - 1 - c.y) : c.y;
    out.push_back(
        {f.origin.x + (c.x + 0.5) * f.resolution_m, f.origin.y + (row + 0.5) * f.resolution_m});
  }
  return out;
}

Cell world_to_cell(Vec2 p, const GridFrame& f) {
  const int x = static_cast<int>(std::floor((p.x - f.origin.x) / f.resolution_m));
  const int row = static_cast<int>(std::floor((p.y - f.origin.y) / f.resolution_m));
  return {x, f.rows_top_down ? f.height - 1 - row : row};
}

}  // namespace swarmmap::planning
