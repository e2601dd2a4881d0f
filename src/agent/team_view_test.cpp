// The team view (agent/team_view.hpp): the robot's own grid with the fused grid overlaid where
// the own grid knows nothing, at the known start offset; back to the own grid without a master.
#include "agent/team_view.hpp"

#include <gtest/gtest.h>

namespace swarmmap::agent {
namespace {

mapping::OccupancyGridConfig tenth() {
  mapping::OccupancyGridConfig c;
  c.cell_m = 0.1;
  return c;
}

// One cell's log-odds added (hundredths).
template <typename G>
void put(G& g, int x, int y, int v) {
  g.add_log_odds(x, y, Grid<std::int16_t>(1, 1, static_cast<std::int16_t>(v)));
}

TEST(TeamView, OwnCellsWinFusedCellsFillTheUnknownAndNoMasterMeansOwnOnly) {
  mapping::OccupancyGridMap own(RobotDescription{}, tenth(), {}, 0.0);
  put(own, 0, 0, 100);
  put(own, 1, 0, -50);
  // The robot frame's origin at (1.0, 0.5) m in the common frame: robot cell (x, y) is fused
  // cell (x + 10, y + 5).
  TeamView view(own, {1.0, 0.5});
  mapping::OccupancyGrid fused(tenth());
  put(fused, 10, 5, -150);  // the robot's own cell as fused earlier: the own value wins
  put(fused, 11, 5, -50);
  put(fused, 12, 5, 200);  // teammates' cells the robot never saw
  put(fused, 13, 6, -100);
  const std::uint64_t v0 = view.map().version();
  view.sync(own, &fused);
  const mapping::OccupancyGrid& g = view.map().grid();
  EXPECT_EQ(g.log_odds(0, 0), 100);
  EXPECT_EQ(g.log_odds(1, 0), -50);
  EXPECT_EQ(g.log_odds(2, 0), 200);
  EXPECT_EQ(g.log_odds(3, 1), -100);
  EXPECT_EQ(g.known_cells(), 4);
  EXPECT_EQ(view.overlaid_cells(), 2);
  EXPECT_EQ(view.overlays(), 1);
  EXPECT_GT(view.map().version(), v0);
  EXPECT_EQ(view.map().state_at({0.25, 0.05}), mapping::CellState::Occupied);

  // The same fused grid again: nothing to do.
  const std::uint64_t v1 = view.map().version();
  view.sync(own, &fused);
  EXPECT_EQ(view.overlays(), 1);
  EXPECT_EQ(view.map().version(), v1);

  // The robot senses cell (2, 0) itself (own and view take the same reading) and a new fused
  // grid comes: its own value replaces the fused one there.
  put(own, 2, 0, -30);
  put(fused, 12, 5, 10);
  view.sync(own, &fused);
  EXPECT_EQ(g.log_odds(2, 0), -30);
  EXPECT_EQ(g.log_odds(3, 1), -100);
  EXPECT_EQ(view.overlaid_cells(), 1);
  EXPECT_GT(view.map().version(), v1);

  // No master answers: the view is the own grid, cell for cell.
  view.sync(own, nullptr);
  EXPECT_FALSE(view.has_fused());
  EXPECT_EQ(view.overlays(), 3);
  for (int y = -2; y < 4; ++y)
    for (int x = -2; x < 6; ++x) EXPECT_EQ(g.log_odds(x, y), own.grid().log_odds(x, y)) << x << y;
  EXPECT_EQ(g.known_cells(), 3);
}

}  // namespace
}  // namespace swarmmap::agent
