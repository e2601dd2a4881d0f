// The thesis's workspace file (FACTS.md 1.5): the 0/1 obstacle matrix (1 = obstacle), one line
// per row, comma-separated, the FIRST LINE the NORTH-MOST row as one looks at the map, cells of
// 0.1 m by default (obstacle points scaled by 10). In memory the grid is REP-103: cell (x, y) with
// y = 0 the SOUTH row (the file's last line), x = 0 the west column, so cell (x, y) covers
// [x, x+1) x [y, y+1) cell sizes from the lower-left corner.
#pragma once

#include <cstdint>
#include <string>

#include "core/grid.hpp"

namespace swarmmap::mapping {

inline constexpr double kWorkspaceCellSize_m = 0.1;

/// Reads a workspace CSV. Error(file, line) on a cell other than 0 or 1, ragged rows, or an
/// empty file. Blank trailing lines and '\r' are accepted.
Grid<std::uint8_t> read_workspace_csv(const std::string& path);
Grid<std::uint8_t> parse_workspace_csv(const std::string& text, const std::string& name);

/// Text of the CSV (north-most row first); any nonzero cell is written as 1.
std::string format_workspace_csv(const Grid<std::uint8_t>& grid);
/// Writes it atomically (core/atomic_file.hpp).
void write_workspace_csv(const std::string& path, const Grid<std::uint8_t>& grid);

}  // namespace swarmmap::mapping
