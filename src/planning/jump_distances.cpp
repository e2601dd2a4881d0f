#include "planning/jump_distances.hpp"

#include "core/error.hpp"

namespace swarmmap::planning {

JumpDistances::JumpDistances(const GridMap& map) {
  const int W = map.stride(), H = map.height() + 2;
  if (W > kMaxSide || H > kMaxSide)
    throw Error(__FILE__, __LINE__, "map too large for 16-bit jump distances");
  const std::uint8_t* P = map.free_cells();
  table_.assign(map.padded_size(), std::array<std::int16_t, 8>{});
  // One step further than the value at the next cell: a jump point stays a jump point, a wall
  // one more free step away.
  auto extend = [](std::int16_t next) {
    return static_cast<std::int16_t>(next > 0 ? next + 1 : next - 1);
  };
  // Straight directions: n = c + d is a jump point when a side cell n + p is free and the cell
  // behind it, n - d + p, is blocked. Each pass visits cells against the direction, so the next
  // cell's value is ready.
  for (int k = 0; k < 4; ++k) {
    const int dx = kSteps[k][0], dy = kSteps[k][1];
    const int d = dx + dy * W, p = dx != 0 ? W : 1;  // step and its perpendicular
    for (int yi = 1; yi < H - 1; ++yi) {
      const int y = dy > 0 ? H - 1 - yi : yi;
      for (int xi = 1; xi < W - 1; ++xi) {
        const int x = dx > 0 ? W - 1 - xi : xi;
        const std::uint32_t c = static_cast<std::uint32_t>(y * W + x);
        if (!P[c]) continue;
        const std::uint32_t n = c + d;
        std::int16_t v = 0;
        if (P[n]) {
          const bool forced = (P[n + p] && !P[n - d + p]) || (P[n - p] && !P[n - d - p]);
          v = forced ? 1 : extend(table_[n][k]);
        }
        table_[c][k] = v;
      }
    }
  }
  // Diagonals: the move needs both side cells free; n stops the jump when a straight sub-jump
  // from it (horizontal kh or vertical kv) stops at a jump point.
  for (int k = 4; k < 8; ++k) {
    const int dx = kSteps[k][0], dy = kSteps[k][1];
    const int kh = direction(dx, 0), kv = direction(0, dy);
    const int d = dx + dy * W;
    for (int yi = 1; yi < H - 1; ++yi) {
      const int y = dy > 0 ? H - 1 - yi : yi;
      for (int x = 1; x < W - 1; ++x) {
        const std::uint32_t c = static_cast<std::uint32_t>(y * W + x);
        if (!P[c]) continue;
        const std::uint32_t n = c + d;
        std::int16_t v = 0;
        if (P[n] && P[c + dx] && P[c + dy * W])
          v = (table_[n][kh] > 0 || table_[n][kv] > 0) ? 1 : extend(table_[n][k]);
        table_[c][k] = v;
      }
    }
  }
}

}  // namespace swarmmap::planning
