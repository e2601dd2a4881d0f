#include "report/map_error_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "eval/pocket_world_fixture.hpp"
#include "report/test_pixels.hpp"
#include "world/ros_map.hpp"

namespace swarmmap::report {
namespace {

using eval::pocket_world;
using mapping::CellState;
using testing::colour_distance;
using testing::PngPixels;

bool has_colour(const PngPixels& png, Vec2 px, Color c) {
  return colour_distance(png.at(px), c.r, c.g, c.b) <= 3;
}

// The map's frame sits at world (0.3, 0.2): map cell (x, y) is truth cell (x, y). Truth cell
// (3, 2) is a wall the map holds Free (false free), (2, 1) free but held Occupied.
TEST(MapErrorPlot, ColoursEachCellByTheScoringRuleAtItsWorldPlace) {
  const eval::MapTruth t = eval::make_map_truth(pocket_world(), 0.1, {0.15, 0.15});
  mapping::CellStateGrid m;
  m.geometry = {{-0.3, -0.2}, 0.1, 6, 5};
  m.cells = Grid<CellState>(6, 5, CellState::Unknown);
  for (int x = 0; x < 6; ++x) m.cells(x, 0) = CellState::Occupied;
  m.cells(0, 1) = m.cells(0, 2) = CellState::Occupied;
  m.cells(2, 1) = CellState::Occupied;
  for (auto [x, y] : {std::pair{1, 1}, {3, 1}, {1, 2}, {2, 2}, {4, 2}, {3, 2}})
    m.cells(x, y) = CellState::Free;
  const Pose2 map_to_world(0.3, 0.2, 0.0);
  const auto path =
      (std::filesystem::temp_directory_path() / "swarmmap_map_error_plot_test.png").string();
  const MapErrorPlot plot = plot_map_errors(t, m, map_to_world, "robot0", path);

  // The counts are score_map's (one rule): 15 known, 1 false free, 1 false occupied.
  const eval::MapScore s = eval::score_map(t, m, map_to_world);
  const MapErrorCounts& n = plot.counts;
  EXPECT_EQ(n.false_free, s.false_free_cells);
  EXPECT_EQ(n.false_free, 1);
  EXPECT_EQ(n.false_occupied, s.false_occupied_cells);
  EXPECT_EQ(n.false_occupied, 1);
  EXPECT_EQ(n.correct_free + n.correct_occupied, s.agreeing_cells);
  EXPECT_EQ(n.correct_free + n.correct_occupied + n.false_free + n.false_occupied, s.known_cells);
  EXPECT_EQ(n.correct_free + n.correct_occupied + n.unknown + n.false_free + n.false_occupied,
            6 * 5);

  PngPixels png(path);
  ASSERT_TRUE(png.ok());
  const auto& px = plot.pixels;
  namespace mc = map_error_colors;
  // Cell centres in the world frame: truth cell (x, y) is centred on ((x + 0.5), (y + 0.5)) * 0.1.
  EXPECT_TRUE(has_colour(png, px.to_px({0.35, 0.25}), mc::false_free));        // (3, 2)
  EXPECT_TRUE(has_colour(png, px.to_px({0.25, 0.15}), mc::false_occupied));    // (2, 1)
  EXPECT_TRUE(has_colour(png, px.to_px({0.15, 0.15}), mc::correct_free));      // (1, 1)
  EXPECT_TRUE(has_colour(png, px.to_px({0.05, 0.05}), mc::correct_occupied));  // (0, 0)
  EXPECT_TRUE(has_colour(png, px.to_px({0.15, 0.35}), mc::unknown_free));      // (1, 3)
  EXPECT_TRUE(has_colour(png, px.to_px({0.35, 0.45}), mc::unknown_wall));      // (3, 4)
  // The false-free colour fills exactly its cell: a third of a cell left of (3, 2) is (2, 2),
  // correct free.
  EXPECT_TRUE(has_colour(png, px.to_px({0.3 + 0.07, 0.2 + 0.07}), mc::false_free));
  EXPECT_TRUE(has_colour(png, px.to_px({0.3 - 0.03, 0.25}), mc::correct_free));
  std::filesystem::remove(path);
}

// A map whose frame is turned a quarter turn in the world: map point p lies at world
// (0.3 - p.y, 0.2 + p.x). Truth cell (3, 2) (centre (0.35, 0.25), a wall) is map point
// (0.05, -0.05), map cell (5, 4); truth cell (1, 1) (centre (0.15, 0.15), free) is map point
// (-0.05, 0.15), map cell (4, 6). Both held Free: one false free, one correct free, where the
// world frame puts them.
TEST(MapErrorPlot, PlacesARotatedMapByItsPose) {
  const eval::MapTruth t = eval::make_map_truth(pocket_world(), 0.1, {0.15, 0.15});
  mapping::CellStateGrid m;
  m.geometry = {{-0.5, -0.5}, 0.1, 10, 10};
  m.cells = Grid<CellState>(10, 10, CellState::Unknown);
  m.cells(5, 4) = CellState::Free;
  m.cells(4, 6) = CellState::Free;
  const Pose2 map_to_world(0.3, 0.2, M_PI / 2);
  const auto path =
      (std::filesystem::temp_directory_path() / "swarmmap_map_error_rot_test.png").string();
  const MapErrorPlot plot = plot_map_errors(t, m, map_to_world, "robot1", path);
  EXPECT_EQ(plot.counts.false_free, 1);
  EXPECT_EQ(plot.counts.correct_free, 1);
  EXPECT_EQ(plot.counts.unknown, 28);
  EXPECT_EQ(eval::score_map(t, m, map_to_world).false_free_cells, 1);
  PngPixels png(path);
  ASSERT_TRUE(png.ok());
  namespace mc = map_error_colors;
  EXPECT_TRUE(has_colour(png, plot.pixels.to_px({0.35, 0.25}), mc::false_free));
  EXPECT_TRUE(has_colour(png, plot.pixels.to_px({0.15, 0.15}), mc::correct_free));
  EXPECT_TRUE(has_colour(png, plot.pixels.to_px({0.25, 0.15}), mc::unknown_free));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swarmmap::report
