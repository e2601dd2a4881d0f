// Moving AI grid benchmarks (Sturtevant, "Benchmarks for Grid-Based Pathfinding", IEEE TCIAIG
// 4(2), 2012): the .map format (header "type octile", "height H", "width W", "map", then H rows
// of W characters; '.', 'G', 'S' passable, anything else blocked) and the .scen format
// ("version 1", then tab-separated rows: bucket, map, width, height, start x, start y, goal x,
// goal y, optimal length). Two views of a map:
//  - read_movingai_grid: FILE coordinates, x = column, y = file row (row 0 = the first map line,
//    the north-most), exactly as .scen problems address cells;
//  - load_movingai_map: a World, metres, REP-103 (y north): source_grid cell (x, y) is file
//    cell (x, H - 1 - y), so source_grid row 0 is the SOUTH row, origin (0, 0) at the lower-left
//    corner, file_rows_top_down = true records the flip; World::boxes holds the occupied cells
//    merged into rectangles (rectangle_merge.hpp), obstacle_height_m tall.
// Malformed files throw Error(file, line, what).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "world/world.hpp"

namespace swarmmap::world {

/// The map in file coordinates: 1 = blocked, 0 = passable.
Grid<std::uint8_t> read_movingai_grid(const std::string& path);
/// Parses .map text; `name` stands for the file in messages.
Grid<std::uint8_t> parse_movingai_grid(const std::string& text, const std::string& name);

/// The map as a World with cells of cell_size_m metres (Error unless > 0).
World load_movingai_map(const std::string& path, double cell_size_m,
                        double obstacle_height_m = 0.5);

/// One .scen problem (file coordinates).
struct MovingAiProblem {
  int bucket = 0;
  std::string map;  ///< map file name as written (relative to the .scen's folder)
  int map_width = 0;
  int map_height = 0;
  int start_x = 0, start_y = 0;
  int goal_x = 0, goal_y = 0;
  double optimal_length = 0;  ///< 8-connected, no corner cutting, sqrt 2 diagonals
  int line = 0;               ///< 1-based line in the .scen file
};

std::vector<MovingAiProblem> read_movingai_scen(const std::string& path);
std::vector<MovingAiProblem> parse_movingai_scen(const std::string& text, const std::string& name);

}  // namespace swarmmap::world
