#include "explore/frontier_explorer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "explore/frontier_test_grid.hpp"

namespace swarmmap::explore {
namespace {

using mapping::CellState;
using planning::Cell;
using testing::centre;
using testing::draw_grid;

using Action = FrontierDecision::Action;

std::vector<Cell> sorted(std::vector<Cell> v) {
  std::sort(v.begin(), v.end(), [](Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return v;
}

// Exact path costs: no costmap weighting in these hand-drawn maps (0.1 m cells).
FrontierExplorerConfig exact_config() {
  FrontierExplorerConfig c;
  c.cost_weight = 0.0;
  c.min_frontier_length_m = 0.1;
  c.goal_fallback_radius_m = 0.0;
  return c;
}

// Three frontiers: {(1,5), (2,4)} joined only diagonally, {(4,4), (5,4)}, and the single unknown
// cell (4,1) in the open.
const std::vector<std::string> kThree = {
    "########",  // y = 6
    "#?######",  // y = 5
    "#.?#??.#",  // y = 4
    "#..#...#",  // y = 3
    "#......#",  // y = 2
    "#...?..#",  // y = 1
    "########",  // y = 0
};

TEST(FrontierDetection, CellsAndEightConnectedGroups) {
  FrontierExplorer ex(exact_config());
  const auto f = ex.detect(draw_grid(kThree));
  ASSERT_EQ(f.size(), 3u);
  // Scan order: row by row from the south.
  EXPECT_EQ(sorted(f[0].cells), (std::vector<Cell>{{4, 1}}));
  EXPECT_EQ(sorted(f[1].cells), (std::vector<Cell>{{2, 4}, {1, 5}}));
  EXPECT_EQ(sorted(f[2].cells), (std::vector<Cell>{{4, 4}, {5, 4}}));
  EXPECT_EQ(f[1].size_cells, 2);
  EXPECT_NEAR(f[0].centroid_m.x, 0.45, 1e-12);
  EXPECT_NEAR(f[0].centroid_m.y, 0.15, 1e-12);
  EXPECT_NEAR(f[1].centroid_m.x, 0.2, 1e-12);
  EXPECT_NEAR(f[1].centroid_m.y, 0.5, 1e-12);
  EXPECT_NEAR(f[2].centroid_m.x, 0.5, 1e-12);
  EXPECT_NEAR(f[2].centroid_m.y, 0.45, 1e-12);
}

TEST(FrontierDetection, MinimumSizeFromMetres) {
  FrontierExplorerConfig c = exact_config();
  c.min_frontier_length_m = 0.15;  // ceil(1.5) = 2 cells: the single cell drops
  FrontierExplorer ex(c);
  const auto f = ex.detect(draw_grid(kThree));
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].size_cells, 2);
  EXPECT_EQ(f[1].size_cells, 2);
  c.min_frontier_length_m = 0.25;  // 3 cells: none left
  FrontierExplorer ex3(c);
  EXPECT_TRUE(ex3.detect(draw_grid(kThree)).empty());
}

TEST(FrontierDetection, FreeCellsOnTheMapBorderFaceUnknownBeyondIt) {
  // A 3 x 3 free map: the map ends, the world does not. The ring outside without its corners
  // (a corner has no free 4-neighbour) is one 8-connected frontier of 12 cells.
  FrontierExplorer ex(exact_config());
  const auto f = ex.detect(draw_grid({"...", "...", "..."}));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].size_cells, 12);
  for (const Cell& c : f[0].cells) {
    EXPECT_TRUE(c.x == -1 || c.x == 3 || c.y == -1 || c.y == 3);
    EXPECT_FALSE((c.x == -1 || c.x == 3) && (c.y == -1 || c.y == 3));
  }
}

// A corridor (y = 3) from the robot at (4, 3): a one-cell frontier (1, 3) at the west end, 2
// cells away, and a five-cell frontier x = 11, y = 1..5 behind the free column x = 10, 6 away.
const std::vector<std::string> kCorridor = {
    "###############",  // y = 6
    "##########.???#",  // y = 5
    "##########.???#",  // y = 4
    "#?.........???#",  // y = 3
    "##########.???#",  // y = 2
    "##########.???#",  // y = 1
    "###############",  // y = 0
};

TEST(FrontierChoice, CostsGoalsAndGainsAreExact) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  ex.update(map, Pose2(centre(map, 4, 3), 0.0), 0.0);
  const auto f = ex.frontiers();
  ASSERT_EQ(f.size(), 2u);
  // Scan order: (11, 1) comes before (1, 3).
  const Frontier& east = f[0];
  const Frontier& west = f[1];
  EXPECT_EQ(east.size_cells, 5);
  EXPECT_EQ(west.size_cells, 1);
  EXPECT_EQ(west.goal_cell, (Cell{2, 3}));
  EXPECT_EQ(east.goal_cell, (Cell{10, 3}));  // the free cell next to the frontier nearest (11, 3)
  EXPECT_NEAR(west.path_cost_m, 0.2, 1e-12);
  EXPECT_NEAR(east.path_cost_m, 0.6, 1e-12);
  EXPECT_NEAR(west.gain, 0.1, 1e-12);
  EXPECT_NEAR(east.gain, 0.5, 1e-12);
}

TEST(FrontierChoice, UnknownAreaGainCountsTheDiscAroundTheGoal) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::UnknownArea;
  c.sensor_range_m = 0.25;  // 2.5 cells: rows of half-width 1, 2, 2, 2, 1
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  ex.update(map, Pose2(centre(map, 4, 3), 0.0), 0.0);
  const auto f = ex.frontiers();
  ASSERT_EQ(f.size(), 2u);
  // Around (10, 3): rows 2-4 see x = 11, 12 unknown (2 each), rows 1 and 5 see x = 11 (1 each).
  EXPECT_NEAR(f[0].gain, 8 * 0.01, 1e-12);
  // Around (2, 3): only (1, 3) itself.
  EXPECT_NEAR(f[1].gain, 1 * 0.01, 1e-12);
}

// A room whose north wall is known, with unknown beyond it (outside the arena, say), and a
// frontier on its east side (an unknown column before the east wall).
const std::vector<std::string> kWalledRoom = {
    "??????????",  // y = 6
    "??????????",  // y = 5
    "##########",  // y = 4
    "#.......?#",  // y = 3
    "#.......?#",  // y = 2
    "#.......?#",  // y = 1
    "##########",  // y = 0
};

TEST(FrontierChoice, UnknownAreaGainDoesNotCountUnknownBehindAKnownWall) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::UnknownArea;
  c.sensor_range_m = 0.35;  // 3.5 cells: rows dy = 0, +-1, +-2, +-3 of half-width 3, 3, 2, 1
  FrontierExplorer ex(c);
  const auto map = draw_grid(kWalledRoom);
  ex.update(map, Pose2(centre(map, 2, 2), 0.0), 0.0);
  const auto f = ex.frontiers();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].size_cells, 3);
  ASSERT_EQ(f[0].goal_cell, (Cell{7, 2}));
  // The disc around (7, 2) holds the Unknown cells (8, 1..3) in the room's east side and
  // (6..8, 5) behind the north wall, and more past the map's drawn edge (a disc count gives 12).
  // Only the first three are in sight.
  EXPECT_NEAR(f[0].gain, 3 * 0.01, 1e-12);
}

// A wall drawn corner to corner (a diagonal, (1, 2) to (4, 5)) with unknown beyond it, and one
// unknown cell (5, 2) in the room.
const std::vector<std::string> kDiagonalWall = {
    "#######",  // y = 6
    "#???#.#",  // y = 5
    "#??#..#",  // y = 4
    "#?#..##",  // y = 3
    "##...?#",  // y = 2
    "#....##",  // y = 1
    "#######",  // y = 0
};

TEST(FrontierChoice, UnknownAreaGainDoesNotSeeThroughADiagonalWall) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::UnknownArea;
  c.sensor_range_m = 0.6;  // the whole room and the 6 cells beyond the wall
  FrontierExplorer ex(c);
  const auto map = draw_grid(kDiagonalWall);
  ex.update(map, Pose2(centre(map, 2, 1), 0.0), 0.0);
  const auto f = ex.frontiers();
  ASSERT_EQ(f.size(), 1u);
  ASSERT_EQ(f[0].goal_cell, (Cell{4, 2}));  // the one free 4-neighbour of (5, 2)
  // Only (5, 2) is in sight: the ray up-left from (4, 2) steps from (3, 3) to (2, 4) between the
  // wall cells (2, 3) and (3, 4), which a sensor's beam does not pass.
  EXPECT_NEAR(f[0].gain, 1 * 0.01, 1e-12);
}

TEST(FrontierChoice, BiggerFrontierWinsWhenGainWeighsMore) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 2.0;  // west 2 * 0.1 - 0.2 = 0; east 2 * 0.5 - 0.6 = 0.4
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  const auto d = ex.update(map, Pose2(centre(map, 4, 3), 0.0), 0.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_TRUE(d.new_goal);
  EXPECT_EQ(d.goal_id, 1);
  EXPECT_NEAR(d.goal_m.x, 1.05, 1e-12);
  EXPECT_NEAR(d.goal_m.y, 0.35, 1e-12);
  EXPECT_NEAR(ex.frontiers()[0].score, 0.4, 1e-12);
  // The route runs along the corridor: 7 cells from (4, 3) to (10, 3).
  ASSERT_EQ(d.path_m.size(), 7u);
  EXPECT_NEAR(d.path_m.front().x, 0.45, 1e-12);
  EXPECT_NEAR(d.path_m.back().x, 1.05, 1e-12);
  for (const Vec2& p : d.path_m) EXPECT_NEAR(p.y, 0.35, 1e-12);
}

TEST(FrontierChoice, NearerFrontierWinsWhenCostWeighsMore) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 0.5;  // west 0.05 - 0.2 = -0.15; east 0.25 - 0.6 = -0.35
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  const auto d = ex.update(map, Pose2(centre(map, 4, 3), 0.0), 0.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_NEAR(d.goal_m.x, 0.25, 1e-12);
  EXPECT_NEAR(ex.frontiers()[1].score, -0.15, 1e-12);
  EXPECT_EQ(ex.frontiers()[1].status, FrontierStatus::Chosen);
  EXPECT_EQ(ex.frontiers()[0].status, FrontierStatus::Candidate);
}

// A room with the robot and a frontier (1, 3) to the west, and a sealed pocket (free (9, 3),
// unknown (10, 3)) that no path reaches.
const std::vector<std::string> kPocket = {
    "############",  // y = 5
    "#....#######",  // y = 4
    "?....####.?#",  // y = 3
    "#....#######",  // y = 2
    "#....#######",  // y = 1
    "############",  // y = 0
};

TEST(FrontierChoice, UnreachableFrontierIsReportedNotChosen) {
  FrontierExplorer ex(exact_config());
  const auto map = draw_grid(kPocket);
  const auto d = ex.update(map, Pose2(centre(map, 3, 2), 0.0), 0.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_NEAR(d.goal_m.x, 0.15, 1e-12);  // (1, 3), next to the west frontier (0, 3)
  const auto f = ex.frontiers();
  ASSERT_EQ(f.size(), 2u);
  int unreachable = 0;
  for (const Frontier& x : f) unreachable += x.status == FrontierStatus::Unreachable;
  EXPECT_EQ(unreachable, 1);
}

TEST(FrontierEnd, ExploredListsAndCountsUnreachableFrontiers) {
  FrontierExplorer ex(exact_config());
  // As kPocket with the west frontier closed: only the sealed pocket is left.
  const auto map = draw_grid({"############", "#....#######", "#....####.?#", "#....#######",
                              "#....#######", "############"});
  const auto d = ex.update(map, Pose2(centre(map, 3, 2), 0.0), 0.0);
  ASSERT_EQ(d.action, Action::Done);
  EXPECT_EQ(ex.end().reason, EndReason::Explored);
  EXPECT_EQ(ex.end().unreachable_frontiers, 1);
  ASSERT_EQ(ex.end().frontiers_left.size(), 1u);
  EXPECT_EQ(ex.end().frontiers_left[0].status, FrontierStatus::Unreachable);
  EXPECT_NEAR(ex.end().frontiers_left[0].centroid_m.x, 1.05, 1e-12);
  EXPECT_NE(ex.end().why.find("1 unreachable"), std::string::npos);
  EXPECT_EQ(ex.stats().goals_chosen, 0);
  // Done stays done.
  EXPECT_EQ(ex.update(map, Pose2(centre(map, 3, 2), 0.0), 1.0).action, Action::Done);
}

TEST(FrontierEnd, ExploredWhenNoFrontierIsLeft) {
  FrontierExplorer ex(exact_config());
  const auto map = draw_grid({"#####", "#...#", "#.#.#", "#...#", "#####"});
  const auto d = ex.update(map, Pose2(centre(map, 1, 1), 0.0), 3.0);
  ASSERT_EQ(d.action, Action::Done);
  EXPECT_EQ(ex.end().reason, EndReason::Explored);
  EXPECT_EQ(ex.end().t_s, 3.0);
  EXPECT_TRUE(ex.end().frontiers_left.empty());
  EXPECT_STREQ(to_string(ex.end().reason), "explored");
}

// min_gain: the one unknown cell at the end of a walled corridor (0.1 m cells) offers 0.01 m^2.
// Below the threshold it is chosen; above it, it is too small to drive to and the run ends
// `explored`, the frontier listed as too_small (not hidden, not unreachable).
TEST(FrontierEnd, OnlyFrontiersGainingLessThanMinGainLeftIsExplored) {
  const auto map = draw_grid({"###########", "#?........#", "###########"});
  const Pose2 pose(centre(map, 8, 1), 0.0);
  FrontierExplorerConfig c = exact_config();
  c.min_gain = 0.009;
  FrontierExplorer worth(c);
  const auto d = worth.update(map, pose, 0.0);
  ASSERT_EQ(d.action, Action::Goal);
  ASSERT_EQ(worth.frontiers().size(), 1u);
  EXPECT_NEAR(worth.frontiers()[0].gain, 0.01, 1e-12);
  EXPECT_NEAR(d.goal_m.x, 0.25, 1e-12);  // the free cell (2, 1) next to the frontier
  c.min_gain = 0.011;
  FrontierExplorer small(c);
  ASSERT_EQ(small.update(map, pose, 0.0).action, Action::Done);
  EXPECT_EQ(small.end().reason, EndReason::Explored);
  ASSERT_EQ(small.end().frontiers_left.size(), 1u);
  EXPECT_EQ(small.end().frontiers_left[0].status, FrontierStatus::TooSmall);
  EXPECT_STREQ(to_string(FrontierStatus::TooSmall), "too_small");
  EXPECT_EQ(small.end().unreachable_frontiers, 0);
  EXPECT_NE(small.end().why.find("1 gaining less"), std::string::npos) << small.end().why;
  EXPECT_EQ(small.stats().goals_chosen, 0);
}

TEST(FrontierEnd, TimeUp) {
  FrontierExplorerConfig c = exact_config();
  c.time_limit_s = 3.0;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  const Pose2 pose(centre(map, 4, 3), 0.0);
  EXPECT_EQ(ex.update(map, pose, 1.0).action, Action::Goal);
  EXPECT_EQ(ex.update(map, pose, 3.9).action, Action::Goal);
  EXPECT_EQ(ex.update(map, pose, 4.0).action, Action::Done);  // 3 s after the first update
  EXPECT_EQ(ex.end().reason, EndReason::TimeUp);
  EXPECT_EQ(ex.end().frontiers_left.size(), 2u);
}

TEST(FrontierEnd, StuckWithoutFreeSpaceAtTheRobotSaysWhereAndWhy) {
  FrontierExplorerConfig c = exact_config();
  c.stall_timeout_s = 4.0;
  FrontierExplorer ex(c);
  const auto map = draw_grid({"?????", "?????", "?????"});  // nothing seen yet
  const Pose2 pose(centre(map, 2, 1), 0.0);
  for (double t = 0.0; t < 4.0; t += 0.5) {
    const auto d = ex.update(map, pose, t);
    ASSERT_EQ(d.action, Action::Wait) << t;
    EXPECT_NE(d.why.find("no traversable known-free cell"), std::string::npos);
  }
  EXPECT_EQ(ex.update(map, pose, 4.0).action, Action::Done);
  EXPECT_EQ(ex.end().reason, EndReason::Stuck);
  EXPECT_NEAR(ex.end().where_m.x, 0.25, 1e-12);
  EXPECT_NE(ex.end().why.find("(0.250, 0.150)"), std::string::npos);
}

TEST(FrontierBlacklist, FailedGoalIsBlacklistedAndExpires) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 0.5;  // west first (see NearerFrontierWins...)
  c.blacklist_time_s = 10.0;
  c.stall_timeout_s = 100.0;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  const Pose2 pose(centre(map, 4, 3), 0.0);
  auto d = ex.update(map, pose, 0.0);
  ASSERT_NEAR(d.goal_m.x, 0.25, 1e-12);
  ex.report_goal_failed(1.0, "blocked");
  d = ex.update(map, pose, 1.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_NEAR(d.goal_m.x, 1.05, 1e-12);  // east now
  EXPECT_TRUE(d.new_goal);
  ASSERT_EQ(ex.blacklist().size(), 1u);
  EXPECT_EQ(ex.blacklist()[0].until_s, 11.0);
  ex.report_goal_failed(2.0, "blocked");
  d = ex.update(map, pose, 2.0);
  ASSERT_EQ(d.action, Action::Wait);  // both blacklisted: wait for the first expiry
  EXPECT_NE(d.why.find("expires at 11 s"), std::string::npos);
  EXPECT_EQ(ex.update(map, pose, 10.9).action, Action::Wait);
  d = ex.update(map, pose, 11.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_NEAR(d.goal_m.x, 0.25, 1e-12);  // west again, its entry expired
  EXPECT_EQ(ex.stats().navigator_failures, 2);
  EXPECT_EQ(ex.stats().goals_chosen, 3);
}

TEST(FrontierEvents, EveryNewGoalAndWaitIsAnEventWithItsReasonAndFigures) {
  // The run of FailedGoalIsBlacklistedAndExpires, as events.jsonl sees it.
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 0.5;
  c.blacklist_time_s = 10.0;
  c.stall_timeout_s = 100.0;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  const Pose2 pose(centre(map, 4, 3), 0.0);
  ex.update(map, pose, 0.0);
  auto ev = ex.take_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, FrontierEvent::Kind::Goal);
  EXPECT_EQ(ev[0].reason, "start");
  EXPECT_EQ(ev[0].goal_id, 1);
  EXPECT_EQ(ev[0].previous_goal_id, 0);
  EXPECT_EQ(ev[0].goal_cell, (Cell{2, 3}));
  EXPECT_NEAR(ev[0].goal_m.x, 0.25, 1e-12);
  EXPECT_NEAR(ev[0].goal_m.y, 0.35, 1e-12);
  EXPECT_NEAR(ev[0].centroid_m.x, 0.15, 1e-12);
  EXPECT_EQ(ev[0].size_cells, 1);
  EXPECT_NEAR(ev[0].path_cost_m, 0.2, 1e-12);
  EXPECT_NEAR(ev[0].gain, 0.1, 1e-12);
  EXPECT_NEAR(ev[0].score, -0.15, 1e-12);
  EXPECT_EQ(ev[0].frontiers, 2);
  EXPECT_EQ(ev[0].candidates, 2);
  EXPECT_FALSE(ex.has_events());
  ex.update(map, pose, 0.5);  // the goal is kept: no event
  EXPECT_FALSE(ex.has_events());

  ex.report_goal_failed(1.0, "blocked");
  ex.update(map, pose, 1.0);
  ev = ex.take_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].reason, "navigator_failed");
  EXPECT_EQ(ev[0].why, "blocked");
  EXPECT_EQ(ev[0].previous_goal_id, 1);
  EXPECT_EQ(ev[0].goal_id, 2);
  EXPECT_NEAR(ev[0].goal_m.x, 1.05, 1e-12);
  EXPECT_EQ(ev[0].candidates, 1);
  EXPECT_EQ(ev[0].blacklisted, 1);

  ex.report_goal_failed(2.0, "blocked");
  ex.update(map, pose, 2.0);
  ev = ex.take_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, FrontierEvent::Kind::Wait);
  EXPECT_EQ(ev[0].reason, "blacklisted");
  EXPECT_EQ(ev[0].blacklisted, 2);
  EXPECT_NE(ev[0].why.find("expires at 11 s"), std::string::npos);
  ex.update(map, pose, 5.0);  // still waiting for the same reason: no second event
  EXPECT_FALSE(ex.has_events());
  ex.update(map, pose, 11.0);
  ev = ex.take_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].reason, "wait_over");
  EXPECT_EQ(ev[0].goal_id, 3);
  EXPECT_NEAR(ev[0].goal_m.x, 0.25, 1e-12);
}

TEST(FrontierEvents, AReachedGoalSaysSoAndAStalledOneToo) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 0.5;
  c.stall_timeout_s = 5.0;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  Pose2 pose(centre(map, 4, 3), 0.0);
  auto d = ex.update(map, pose, 0.0);
  ASSERT_NEAR(d.goal_m.x, 0.25, 1e-12);
  ex.take_events();
  pose.position = d.goal_m;  // there, and the frontier is still there (the map never changes)
  ex.update(map, pose, 1.0);
  auto ev = ex.take_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].reason, "reached_not_cleared");
  EXPECT_EQ(ev[0].blacklisted, 1);
  // The robot stays at the west end: no progress towards the east goal for 5 s.
  for (double t = 2.0; t <= 6.0; t += 1.0) ex.update(map, pose, t);
  ev = ex.take_events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, FrontierEvent::Kind::Wait);  // both blacklisted now
  EXPECT_EQ(ex.stats().stalls, 1);
}

// A room behind a thin wall whose one unknown cell (4, 2) the sensor cannot resolve (a wall's
// surface between a free and an occupied cell): the only frontier, a single cell.
const std::vector<std::string> kThinWall = {
    "#########",  // y = 4
    "#???????#",  // y = 3
    "####?####",  // y = 2
    "#.......#",  // y = 1
    "#########",  // y = 0
};

// The robot starts at `start` and steps one cell per second along each route; the map never
// changes unless `reveal` (called on every arrival at a goal) changes it.
struct StaticRun {
  EndReason reason = EndReason::None;
  double t_end_s = 0.0;
  int goals = 0;
  FrontierExplorerStats stats;
  FrontierEnd end;
  std::vector<Action> first_actions;
};

template <class Reveal>
StaticRun run_static(const FrontierExplorerConfig& c, mapping::CellStateGrid map, Cell start,
                     Reveal reveal) {
  FrontierExplorer ex(c);
  Pose2 pose(centre(map, start.x, start.y), 0.0);
  std::vector<Vec2> route;
  std::size_t next = 0;
  StaticRun r;
  for (double t = 0.0; t < 2000.0 && !ex.done(); t += 1.0) {
    const auto& d = ex.update(map, pose, t);
    if (r.first_actions.size() < 3) r.first_actions.push_back(d.action);
    if (d.action != Action::Goal) continue;
    if (d.new_goal) {
      ++r.goals;
      route = d.path_m;
      next = 0;
    }
    while (next < route.size() && (route[next] - pose.position).norm() < 1e-9) ++next;
    if (next < route.size()) pose.position = route[next++];
    if ((pose.position - d.goal_m).norm() < 1e-9) reveal(map);
  }
  r.reason = ex.end().reason;
  r.t_end_s = ex.end().t_s;
  r.stats = ex.stats();
  r.end = ex.end();
  return r;
}

// The thin-wall room, the robot at (1, 1), the map never changing.
StaticRun run_thin_wall(const FrontierExplorerConfig& c) {
  return run_static(c, draw_grid(kThinWall), {1, 1}, [](mapping::CellStateGrid&) {});
}

TEST(FrontierRetire, AFrontierCellBehindAThinWallIsRetiredAndTheRunEndsExplored) {
  FrontierExplorerConfig c = exact_config();
  c.retire_radius_m = 0.3;  // 3 cells
  c.retire_looks = 3;
  c.retire_look_spacing_m = 0.1;
  c.blacklist_time_s = 60.0;
  const StaticRun on = run_thin_wall(c);
  // One goal, (4, 1), three cells east. Viewpoints (1, 1), (2, 1), (3, 1), (4, 1): (1, 1) is
  // sqrt(10) cells away; the line from (2, 1) crosses the wall cell (3, 2), one cell from the
  // looked-at cell (the wall it sits in: no hiding); from (3, 1) and (4, 1) it is in sight.
  // The third look, on arrival, retires it, and nothing is left.
  EXPECT_EQ(on.reason, EndReason::Explored);
  EXPECT_EQ(on.goals, 1);
  EXPECT_EQ(on.stats.retired_cells, 1);
  EXPECT_EQ(on.stats.looks, 4);
  EXPECT_EQ(on.stats.reached_not_cleared, 0);
  EXPECT_TRUE(on.end.frontiers_left.empty());
  EXPECT_EQ(on.t_end_s, 3.0);

  // Without retiring, the same run needs the blacklist: reached, not cleared, three times, one
  // blacklist time apart, before the place is given up.
  c.retire_radius_m = 0.0;
  const StaticRun off = run_thin_wall(c);
  EXPECT_EQ(off.reason, EndReason::Explored);
  EXPECT_EQ(off.stats.reached_not_cleared, 3);
  EXPECT_EQ(off.end.given_up_frontiers, 1);
  EXPECT_EQ(off.stats.retired_cells, 0);
  EXPECT_GE(off.t_end_s, 3.0 + 2 * 60.0);
}

TEST(FrontierRetire, AStandingRobotLooksOnceATurningOneLooksAgain) {
  FrontierExplorerConfig c = exact_config();
  c.retire_radius_m = 0.5;
  c.retire_looks = 2;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kThinWall);
  // Standing still (and turning less than retire_look_turn_rad): one look however long.
  for (double t = 0.0; t < 10.0; t += 1.0) ex.update(map, Pose2(centre(map, 4, 1), 0.04 * t), t);
  EXPECT_EQ(ex.stats().looks, 1);
  EXPECT_EQ(ex.stats().retired_cells, 0);
  // Turning by more than retire_look_turn_rad is a new viewpoint.
  ex.update(map, Pose2(centre(map, 4, 1), 2.0), 10.0);
  EXPECT_EQ(ex.stats().looks, 2);
  EXPECT_EQ(ex.stats().retired_cells, 1);
}

// ---------------------------------------------------------------------------------------------
// Enclosed unknown (enclosed_test). 0.1 m cells and a robot of radius 0.15 m: cells within 1.5
// cells of an Occupied cell are inscribed (blocked), so the robot passes a gap of 4 cells (its
// middle two are 2 cells from the jambs) and not one of 2.

FrontierExplorerConfig enclosed_config() {
  FrontierExplorerConfig c = exact_config();
  c.robot_radius_m = 0.15;
  c.inflation_radius_m = 0.2;
  c.goal_fallback_radius_m = 0.35;  // 3 cells: a frontier behind a gap still gets a goal
  return c;
}

// A room, all known, with a box (x 4-9, y 1-4) whose north face has a 2-cell gap the map holds
// Free (a reading that passed the face): the box's inside (x 5-8, y 2-3) is Unknown and its two
// cells under the gap are the only frontier. No viewpoint ever clears it.
const std::vector<std::string> kBoxWithGap = {
    "##############",  // y = 10
    "#............#",  // y = 9
    "#............#",  // y = 8
    "#............#",  // y = 7
    "#............#",  // y = 6
    "#............#",  // y = 5
    "#...##..##...#",  // y = 4
    "#...#????#...#",  // y = 3
    "#...#????#...#",  // y = 2
    "#...######...#",  // y = 1
    "##############",  // y = 0
};

TEST(FrontierEnclosed, UnknownInsideABoxSeenThroughAGapNarrowerThanTheRobotEndsExploredAtOnce) {
  const auto map = draw_grid(kBoxWithGap);
  const auto nothing = [](mapping::CellStateGrid&) {};
  FrontierExplorerConfig c = enclosed_config();
  const StaticRun on = run_static(c, map, {2, 7}, nothing);
  EXPECT_EQ(on.reason, EndReason::Explored);
  EXPECT_EQ(on.t_end_s, 0.0);  // the first choice: nothing worth going to
  EXPECT_EQ(on.goals, 0);
  ASSERT_EQ(on.end.frontiers_left.size(), 1u);
  EXPECT_EQ(on.end.frontiers_left[0].status, FrontierStatus::Enclosed);
  EXPECT_EQ(on.end.frontiers_left[0].size_cells, 2);
  EXPECT_EQ(on.end.enclosed_frontiers, 1);
  EXPECT_EQ(on.end.unreachable_frontiers, 0);
  EXPECT_NE(on.end.why.find("1 enclosed"), std::string::npos) << on.end.why;
  EXPECT_STREQ(to_string(FrontierStatus::Enclosed), "enclosed");

  // Without the test the frontier has a goal (the fallback (7, 6), in sight of it through the
  // gap): the robot drives there, stands, and the frontier stays; it is given up only after
  // max_goal_attempts arrivals, one blacklist time apart.
  c.enclosed_test = 0;
  const StaticRun off = run_static(c, map, {2, 7}, nothing);
  EXPECT_EQ(off.reason, EndReason::Explored);
  EXPECT_EQ(off.stats.reached_not_cleared, 3);
  EXPECT_EQ(off.end.given_up_frontiers, 1);
  EXPECT_GE(off.t_end_s, 2 * c.blacklist_time_s);
}

// South room known; the north room (y 6-9) unknown behind a door in the wall y = 5. A door of
// 4 cells (x 5-8) is wide enough for the robot: the explorer must drive through it, and the run
// ends `explored` only once the north room is known (revealed on the arrival at the door's goal).
// A door of 2 cells (x 6-7) is not: that frontier is enclosed and the run ends at once.
const std::vector<std::string> kTwoRoomsTruth = {
    "##############",  // y = 10
    "#............#",  // y = 9
    "#............#",  // y = 8
    "#............#",  // y = 7
    "#............#",  // y = 6
    "#####....#####",  // y = 5
    "#............#",  // y = 4
    "#............#",  // y = 3
    "#............#",  // y = 2
    "#............#",  // y = 1
    "##############",  // y = 0
};

mapping::CellStateGrid two_rooms_seen_from_south(const std::vector<std::string>& truth) {
  std::vector<std::string> rows = truth;
  for (std::size_t r = 0; r < 5; ++r) rows[r] = std::string(rows[r].size(), '?');  // y 6-10
  return draw_grid(rows);
}

TEST(FrontierEnclosed, AnOpenDoorToAnUnexploredRoomKeepsTheExplorerGoing) {
  const auto truth = draw_grid(kTwoRoomsTruth);
  const auto reveal = [&](mapping::CellStateGrid& m) { m.cells = truth.cells; };
  const StaticRun r =
      run_static(enclosed_config(), two_rooms_seen_from_south(kTwoRoomsTruth), {2, 2}, reveal);
  ASSERT_FALSE(r.first_actions.empty());
  EXPECT_EQ(r.first_actions[0], Action::Goal);  // the door's frontier, not `explored`
  EXPECT_EQ(r.reason, EndReason::Explored);
  EXPECT_EQ(r.goals, 1);
  EXPECT_EQ(r.stats.goals_reached, 1);
  EXPECT_TRUE(r.end.frontiers_left.empty());  // the north room is known: nothing left
  // From (2, 2) to the door's goal: 4 diagonal-or-straight steps of one second each, then the
  // choice at the arrival finds nothing left.
  EXPECT_GT(r.t_end_s, 2.0);
  EXPECT_LT(r.t_end_s, 10.0);

  // The same with the door narrowed to 2 cells, narrower than the robot.
  std::vector<std::string> narrow = kTwoRoomsTruth;
  narrow[5] = "######..######";
  const StaticRun n =
      run_static(enclosed_config(), two_rooms_seen_from_south(narrow), {2, 2}, reveal);
  EXPECT_EQ(n.reason, EndReason::Explored);
  EXPECT_EQ(n.t_end_s, 0.0);
  EXPECT_EQ(n.goals, 0);
  EXPECT_EQ(n.end.enclosed_frontiers, 1);
}

// With min_gain, the enterable unknown is counted by a flood bounded at min_gain's cells. A
// pocket of 4 Unknown cells amid free floor (a gap a ring of cones left) can reveal 0.04 m^2,
// although the disc around its goal also sees the band of unresolved cells along the north wall
// (Unknown, but within the robot's radius of the wall: enclosed, never entered).
TEST(FrontierEnclosed, MinGainCountsOnlyTheUnknownTheRobotCouldEnter) {
  const auto map = draw_grid({
      "##############",  // y = 9
      "#????????????#",  // y = 8: the band in front of the wall
      "#............#",  // y = 7
      "#............#",  // y = 6
      "#.....??.....#",  // y = 5
      "#.....??.....#",  // y = 4
      "#............#",  // y = 3
      "#............#",  // y = 2
      "#............#",  // y = 1
      "##############",  // y = 0
  });
  const Pose2 pose(centre(map, 2, 2), 0.0);
  auto pocket = [](const std::vector<Frontier>& fs) {
    for (const Frontier& f : fs)
      if (f.size_cells == 4) return f;
    ADD_FAILURE() << "no pocket frontier";
    return Frontier{};
  };
  FrontierExplorerConfig c = enclosed_config();
  c.min_gain = 0.03;  // 3 cells: the pocket is worth it
  FrontierExplorer worth(c);
  ASSERT_EQ(worth.update(map, pose, 0.0).action, Action::Goal);
  ASSERT_EQ(worth.frontiers().size(), 2u);
  EXPECT_EQ(pocket(worth.frontiers()).enterable_cells, 3);  // counted up to the cap
  EXPECT_EQ(pocket(worth.frontiers()).status, FrontierStatus::Chosen);
  c.min_gain = 0.05;  // 5 cells: it is not, though its disc holds more Unknown than that
  FrontierExplorer small(c);
  ASSERT_EQ(small.update(map, pose, 0.0).action, Action::Done);
  EXPECT_EQ(small.end().reason, EndReason::Explored);
  const Frontier p = pocket(small.frontiers());
  EXPECT_EQ(p.enterable_cells, 4);
  EXPECT_GE(p.gain, 0.1);  // the pocket and the band in sight: the disc alone would choose it
  EXPECT_EQ(p.status, FrontierStatus::TooSmall);
  EXPECT_EQ(small.end().enclosed_frontiers, 1);  // the band
  // Without the test the disc's count decides: the pocket is chosen.
  c.enclosed_test = 0;
  FrontierExplorer old(c);
  EXPECT_EQ(old.update(map, pose, 0.0).action, Action::Goal);
}

TEST(FrontierBlacklist, AGoalThatAlwaysFailsEndsStuckNotInALoop) {
  FrontierExplorerConfig c = exact_config();
  c.max_goal_attempts = 2;
  c.blacklist_time_s = 5.0;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kPocket);
  const Pose2 pose(centre(map, 3, 2), 0.0);
  double t = 0.0;
  int failures = 0;
  for (; t < 100.0 && !ex.done(); t += 1.0) {
    const auto d = ex.update(map, pose, t);
    if (d.action == Action::Goal) ex.report_goal_failed(t, "wheels spin"), ++failures;
  }
  ASSERT_TRUE(ex.done());
  EXPECT_EQ(ex.end().reason, EndReason::Stuck);
  EXPECT_EQ(failures, 2);  // tried max_goal_attempts times, then given up
  EXPECT_NE(ex.end().why.find("not reached in 2 attempts"), std::string::npos);
  EXPECT_EQ(ex.end().given_up_frontiers, 1);
  EXPECT_EQ(ex.end().unreachable_frontiers, 1);
}

TEST(FrontierBlacklist, ReachedWithoutClearingIsGivenUpAndEndsExplored) {
  // The robot stands on the goal and the map never changes (a sensor that cannot see it).
  FrontierExplorerConfig c = exact_config();
  c.max_goal_attempts = 3;
  c.blacklist_time_s = 5.0;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kPocket);
  Pose2 pose(centre(map, 3, 2), 0.0);
  int goals = 0;
  for (double t = 0.0; t < 200.0 && !ex.done(); t += 1.0) {
    const auto d = ex.update(map, pose, t);
    if (d.action == Action::Goal) {
      goals += d.new_goal;
      pose.position = d.goal_m;  // teleport onto it
    }
  }
  ASSERT_TRUE(ex.done());
  EXPECT_EQ(ex.end().reason, EndReason::Explored);
  EXPECT_EQ(goals, 3);
  EXPECT_EQ(ex.stats().reached_not_cleared, 3);
  EXPECT_EQ(ex.end().given_up_frontiers, 1);
  EXPECT_EQ(ex.end().unreachable_frontiers, 1);
}

TEST(FrontierStall, NoProgressTriggersANewChoice) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 0.5;
  c.stall_timeout_s = 5.0;
  c.replan_period_s = 1.0;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  const Pose2 pose(centre(map, 4, 3), 0.0);  // never moves
  auto d = ex.update(map, pose, 0.0);
  ASSERT_NEAR(d.goal_m.x, 0.25, 1e-12);
  for (double t = 0.5; t < 5.0; t += 0.5) {
    d = ex.update(map, pose, t);
    EXPECT_NEAR(d.goal_m.x, 0.25, 1e-12) << t;
  }
  d = ex.update(map, pose, 5.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_NEAR(d.goal_m.x, 1.05, 1e-12);
  EXPECT_TRUE(d.new_goal);
  EXPECT_EQ(ex.stats().stalls, 1);
}

TEST(FrontierStall, MovingCloserOrRevealingCellsIsProgress) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 2.0;  // east, 0.6 m away
  c.stall_timeout_s = 2.0;
  c.replan_period_s = 0.5;
  c.progress_min_m = 0.05;
  c.progress_min_cells = 3;
  FrontierExplorer ex(c);
  auto map = draw_grid(kCorridor);
  Pose2 pose(centre(map, 4, 3), 0.0);
  ex.update(map, pose, 0.0);
  // 0.06 m closer every 1.5 s: each is progress, no stall over 6 s.
  for (double t = 0.5; t <= 6.0; t += 0.5) {
    if (std::fmod(t, 1.5) == 0.0) pose.position.x += 0.06;
    ASSERT_EQ(ex.update(map, pose, t).goal_id, 1) << t;
  }
  // Standing still while the map grows by 3 cells every 1.5 s (the east room's unknown column
  // x = 13 turns free) is progress too.
  const Cell reveal[12] = {{13, 1}, {13, 2}, {13, 3}, {13, 4}, {13, 5}, {12, 1},
                           {12, 2}, {12, 3}, {12, 4}, {12, 5}, {11, 5}, {11, 1}};
  for (int k = 0; k < 4; ++k) {
    const double t = 7.5 + 1.5 * k;
    for (int i = 3 * k; i < 3 * k + 3; ++i) map.cells(reveal[i].x, reveal[i].y) = CellState::Free;
    ex.update(map, pose, t - 1.0);
    ex.update(map, pose, t);
  }
  EXPECT_EQ(ex.stats().stalls, 0);
  // Then nothing for 2 s: a stall.
  ex.update(map, pose, 14.0);
  ex.update(map, pose, 14.5);
  EXPECT_EQ(ex.stats().stalls, 1);
}

TEST(FrontierStall, ConsecutiveFailuresEndStuck) {
  FrontierExplorerConfig c = exact_config();
  c.max_consecutive_failures = 2;
  c.max_goal_attempts = 10;
  FrontierExplorer ex(c);
  const auto map = draw_grid(kCorridor);
  const Pose2 pose(centre(map, 4, 3), 0.0);
  for (double t = 0.0; t < 20.0 && !ex.done(); t += 1.0)
    if (ex.update(map, pose, t).action == Action::Goal) ex.report_goal_failed(t, "x");
  ASSERT_TRUE(ex.done());
  EXPECT_EQ(ex.end().reason, EndReason::Stuck);
  EXPECT_NE(ex.end().why.find("2 goals in a row"), std::string::npos);
}

TEST(FrontierMap, IncrementalCostmapMatchesAFreshOne) {
  // After a change the windowed inflation must give what a fresh explorer computes: compare the
  // path costs of the same choice on a map reached by edits and on the final map read at once.
  FrontierExplorerConfig c;
  c.cost_weight = 2.0;
  c.inflation_radius_m = 0.3;
  auto map = draw_grid(kCorridor);
  FrontierExplorer warm(c);
  const Pose2 pose(centre(map, 4, 3), 0.0);
  warm.detect(map);                        // reads the map and inflates it whole
  map.cells(10, 5) = CellState::Occupied;  // a new wall cell
  map.cells(11, 3) = CellState::Free;
  map.cells(11, 4) = CellState::Occupied;
  warm.update(map, pose, 5.0);
  FrontierExplorer fresh(c);
  fresh.update(map, pose, 5.0);
  const auto a = warm.frontiers(), b = fresh.frontiers();
  ASSERT_EQ(a.size(), b.size());
  int compared = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].cells, b[i].cells);
    if (!a[i].has_goal || !b[i].has_goal) continue;
    ++compared;
    EXPECT_EQ(a[i].path_cost_m, b[i].path_cost_m);
    EXPECT_EQ(a[i].gain, b[i].gain);
  }
  EXPECT_GE(compared, 1);
}

TEST(FrontierMap, AGrownMapIsShiftedNotRebuiltAndMatchesAFreshRead) {
  // The corridor map, then the same map grown by 3 columns west and 2 rows south (origin moved
  // by whole cells) with the new cells free and a new wall cell in them.
  FrontierExplorerConfig c;
  c.cost_weight = 2.0;
  const auto small = draw_grid(kCorridor);
  mapping::CellStateGrid big;
  big.geometry = {{-0.3, -0.2}, 0.1, small.geometry.width + 3, small.geometry.height + 2};
  big.cells = Grid<CellState>(big.geometry.width, big.geometry.height, CellState::Unknown);
  for (int y = 0; y < small.geometry.height; ++y)
    for (int x = 0; x < small.geometry.width; ++x) big.cells(x + 3, y + 2) = small.cells(x, y);
  big.cells(2, 5) = CellState::Free;  // west of the west frontier (old cell (-1, 3))
  big.cells(1, 5) = CellState::Occupied;
  const Pose2 pose(centre(small, 4, 3), 0.0);
  FrontierExplorer warm(c);
  warm.detect(small);
  const auto dw = warm.update(big, pose, 1.0);
  EXPECT_EQ(warm.stats().map_shifts, 1);
  FrontierExplorer fresh(c);
  const auto df = fresh.update(big, pose, 1.0);
  EXPECT_EQ(fresh.stats().map_shifts, 0);
  ASSERT_EQ(dw.action, Action::Goal);
  EXPECT_EQ(dw.goal_m, df.goal_m);
  EXPECT_EQ(dw.path_m, df.path_m);
  const auto a = warm.frontiers(), b = fresh.frontiers();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].cells, b[i].cells);
    EXPECT_EQ(a[i].status, b[i].status);
    EXPECT_EQ(a[i].path_cost_m, b[i].path_cost_m);
    EXPECT_EQ(a[i].gain, b[i].gain);
  }
}

TEST(FrontierChoice, AVanishedGoalFrontierIsReplacedAtOnceAndAKeptGoalOnlyGetsARoute) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 0.5;  // west first
  FrontierExplorer ex(c);
  auto map = draw_grid(kCorridor);
  const Pose2 pose(centre(map, 4, 3), 0.0);
  auto d = ex.update(map, pose, 0.0);
  ASSERT_NEAR(d.goal_m.x, 0.25, 1e-12);
  d = ex.update(map, pose, 1.0);  // periodic: the west frontier is still there
  EXPECT_FALSE(d.new_goal);
  EXPECT_NEAR(d.goal_m.x, 0.25, 1e-12);
  EXPECT_EQ(ex.stats().route_refreshes, 1);
  EXPECT_EQ(d.path_m.size(), 3u);
  map.cells(1, 3) = CellState::Occupied;  // seen from afar: the west end is a wall
  d = ex.update(map, pose, 2.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_TRUE(d.new_goal);
  EXPECT_NEAR(d.goal_m.x, 1.05, 1e-12);
  EXPECT_EQ(ex.blacklist().size(), 0u);  // nothing failed
}

// A wall with one cell (4, 1) that a thin wall's face flickers in and out of the map: open, the
// two-cell frontier east of it wins (gain 10 x 0.2 m against 10 x 0.1 m west); closed, its route
// is blocked and the full choice finds it unreachable and takes the west one. The east goal's
// place then counts an attempt and is blacklisted, so the gap opening again does not lure the
// robot straight back (issue 10: map 1 ToF seed 2 chose 50 goals behind wall 1 this way).
TEST(FrontierBlacklist, AGoalWhoseRouteTheMapClosedIsBlacklisted) {
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  c.gain_scale = 10.0;
  FrontierExplorer ex(c);
  auto map = draw_grid({
      "#########",  // y = 4
      "#?..#??.#",  // y = 3
      "#...#...#",  // y = 2
      "#.......#",  // y = 1: (4, 1) is the gap
      "#########",  // y = 0
  });
  const Pose2 pose(centre(map, 3, 1), 0.0);
  auto d = ex.update(map, pose, 0.0);
  ASSERT_EQ(d.action, Action::Goal);
  const Vec2 east = d.goal_m;
  EXPECT_GT(east.x, 0.5);
  map.cells(4, 1) = CellState::Occupied;  // the gap closes
  d = ex.update(map, pose, 1.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_TRUE(d.new_goal);
  EXPECT_LT(d.goal_m.x, 0.4);  // west
  EXPECT_EQ(ex.stats().routes_blocked, 1);
  ASSERT_EQ(ex.blacklist().size(), 1u);
  EXPECT_NEAR((ex.blacklist()[0].position_m - east).norm(), 0.0, 1e-12);
  EXPECT_EQ(ex.blacklist()[0].attempts, 1);
  EXPECT_FALSE(ex.blacklist()[0].failed_to_reach);  // the map changed; the robot did not fail
  EXPECT_NEAR(ex.blacklist()[0].until_s, 1.0 + c.blacklist_time_s, 1e-12);
  // The gap opens again while the robot stands on the west goal, whose frontier stays: both
  // places are blacklisted now, so the explorer waits instead of heading east through the gap.
  map.cells(4, 1) = CellState::Free;
  d = ex.update(map, Pose2(d.goal_m, 0.0), 2.0);
  EXPECT_EQ(d.action, Action::Wait);
  const std::vector<Frontier> fs = ex.frontiers();
  ASSERT_EQ(fs.size(), 2u);
  for (const Frontier& f : fs) EXPECT_EQ(f.status, FrontierStatus::Blacklisted);
}

TEST(FrontierChoice, BoundedSearchWidensUntilTheFarBetterFrontierIsProvenBest) {
  // A corridor: a one-cell frontier 0.3 m west of the robot, a 51-cell frontier 5.2 m east.
  // frontier_length gains, scales 1: west 0.1 - 0.3 = -0.2, east 5.1 - 5.2 = -0.1: east wins,
  // but it costs more than the first bound (gain_max / potential_scale = 5.1 m), so the search
  // must widen to prove it.
  std::vector<std::string> rows(53, std::string(60, '#'));
  for (int x = 2; x < 57; ++x) rows[26][static_cast<std::size_t>(x)] = '.';
  rows[26][1] = '?';
  for (int y = 1; y < 52; ++y) rows[static_cast<std::size_t>(y)][57] = '.';
  for (int y = 1; y < 52; ++y) rows[static_cast<std::size_t>(y)][58] = '?';
  FrontierExplorerConfig c = exact_config();
  c.gain = FrontierGain::FrontierLength;
  FrontierExplorer ex(c);
  const auto map = draw_grid(rows);
  const auto d = ex.update(map, Pose2(centre(map, 5, 26), 0.0), 0.0);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_NEAR(d.goal_m.x, 5.75, 1e-9);
  EXPECT_EQ(ex.stats().searches, 2);
  const auto f = ex.frontiers();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f[0].score, -0.1, 1e-9);
  EXPECT_NEAR(f[1].score, -0.2, 1e-9);
}

/// Two equal frontiers 0.4 m either side of a robot in a corridor, frontier-length gain: the
/// explorer, the map and the pose after the first choice (west, x 0.25 m, the first found).
struct TwoFrontierCorridor {
  FrontierExplorer ex{[] {
    FrontierExplorerConfig c = exact_config();
    c.gain = FrontierGain::FrontierLength;
    return c;
  }()};
  mapping::CellStateGrid map = draw_grid({"###########", "#?.......?#", "###########"});
  Pose2 pose{centre(map, 5, 1), 0.0};
  FrontierDecision first = ex.update(map, pose, 0.0);
};

TEST(FrontierChoice, TeamTargetsDiscountTheUtilityAroundThem) {
  // Two equal frontiers 0.4 m either side of the robot; the tie goes to the first found (west).
  TwoFrontierCorridor t;
  auto& ex = t.ex;
  const auto& map = t.map;
  const Pose2 pose = t.pose;
  auto d = t.first;
  ASSERT_NEAR(d.goal_m.x, 0.25, 1e-12);
  // A teammate heads for the west goal: west utility 1 - (1 - 0 / 1.2) = 0; east, 0.6 m from
  // it: 1 - (1 - 0.6 / 1.2) = 0.5. Scores: west 0 - 0.3, east 0.5 * 0.1 - 0.3 = -0.25.
  ex.set_team_targets({centre(map, 2, 1)}, 1.2);
  EXPECT_TRUE(ex.wants_map(pose, 0.1));
  d = ex.update(map, pose, 0.1);
  ASSERT_EQ(d.action, Action::Goal);
  EXPECT_TRUE(d.new_goal);
  EXPECT_NEAR(d.goal_m.x, 0.85, 1e-12);
  const auto f = ex.frontiers();
  EXPECT_NEAR(f[0].utility, 0.0, 1e-12);
  EXPECT_NEAR(f[1].utility, 0.5, 1e-12);
  EXPECT_NEAR(f[1].score, -0.25, 1e-12);
  // Without targets the utilities are 1 again.
  ex.set_team_targets({}, 1.2);
  ex.update(map, pose, 0.2);
  EXPECT_NEAR(ex.frontiers()[0].utility, 1.0, 1e-12);
}

TEST(FrontierChoice, ANewTeamTargetReleasesTheGoalOnlyBelowTheReleaseUtility) {
  // The map above: the robot heads west (0.25). A teammate's target at the east goal leaves
  // the west goal a utility of 1 - (1 - 0.6 / 1.2) = 0.5 >= 0.4: the goal is kept, no choice
  // is forced. A target at the west goal (utility 0 < 0.4) forces one: east wins.
  TwoFrontierCorridor t;
  auto& ex = t.ex;
  const auto& map = t.map;
  const Pose2 pose = t.pose;
  auto d = t.first;
  ASSERT_NEAR(d.goal_m.x, 0.25, 1e-12);
  ASSERT_TRUE(ex.current_goal().has_value());
  ex.set_team_targets({centre(map, 8, 1)}, 1.2, 0.4);
  EXPECT_NEAR(ex.team_utility(*ex.current_goal()), 0.5, 1e-12);
  EXPECT_FALSE(ex.wants_map(pose, 0.1));
  d = ex.update(map, pose, 0.1);
  EXPECT_FALSE(d.new_goal);
  EXPECT_NEAR(d.goal_m.x, 0.25, 1e-12);
  ex.set_team_targets({centre(map, 2, 1)}, 1.2, 0.4);
  EXPECT_TRUE(ex.wants_map(pose, 0.2));
  d = ex.update(map, pose, 0.2);
  EXPECT_TRUE(d.new_goal);
  EXPECT_NEAR(d.goal_m.x, 0.85, 1e-12);
}

TEST(FrontierChoice, AnAssignedTargetIsTakenOverTheOwnBestAndAwayFromTheGoalForcesAChoice) {
  // The map above: the robot's own best is west (0.25). The master assigns the east frontier:
  // a choice is forced and takes it; the same place again forces nothing; no assignment: the
  // next full choice is the robot's own again.
  TwoFrontierCorridor t;
  auto& ex = t.ex;
  const auto& map = t.map;
  const Pose2 pose = t.pose;
  auto d = t.first;
  ASSERT_NEAR(d.goal_m.x, 0.25, 1e-12);
  ex.set_assigned_target(centre(map, 8, 1));
  EXPECT_TRUE(ex.wants_map(pose, 0.1));
  d = ex.update(map, pose, 0.1);
  EXPECT_TRUE(d.new_goal);
  EXPECT_NEAR(d.goal_m.x, 0.85, 1e-12);
  ex.set_assigned_target(centre(map, 8, 1));
  EXPECT_FALSE(ex.wants_map(pose, 0.2));
  // An assigned place with no candidate frontier near it: the own best.
  ex.set_assigned_target(centre(map, 5, 1));
  d = ex.update(map, pose, 0.3);
  EXPECT_NEAR(d.goal_m.x, 0.25, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Configuration.

TEST(FrontierConfig, ReadsEveryKeyAndWritesItBack) {
  auto n = ConfigNode::parse(
      "kind: frontier\nmin_frontier_length_m: 0.2\nsensor_range_m: 1.2\ngain: frontier_length\n"
      "max_goal_attempts: 4\npotential_scale: 3.0\n",
      "s.yaml");
  const FrontierExplorerConfig c = read_frontier_explorer_config(n);
  EXPECT_EQ(c.min_frontier_length_m, 0.2);
  EXPECT_EQ(c.gain, FrontierGain::FrontierLength);
  EXPECT_EQ(c.max_goal_attempts, 4);
  EXPECT_EQ(c.potential_scale, 3.0);
  const YAML::Node w = write_frontier_explorer_config(c);
  const FrontierExplorerConfig back =
      read_frontier_explorer_config(ConfigNode::parse(to_yaml_text(w), "w.yaml"));
  EXPECT_EQ(back.min_frontier_length_m, 0.2);
  EXPECT_EQ(back.gain, FrontierGain::FrontierLength);
  EXPECT_EQ(back.max_goal_attempts, 4);
  EXPECT_EQ(back.stall_timeout_s, c.stall_timeout_s);
  EXPECT_EQ(w.size(), frontier_explorer_config_keys().size());
}

std::string error_of(const std::string& yaml) {
  try {
    read_frontier_explorer_config(ConfigNode::parse(yaml, "scen.yaml"));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FrontierConfig, BadValuesNameFileLineAndKey) {
  std::string e = error_of("kind: frontier\nmin_frontier_length_m: -0.1\n");
  EXPECT_NE(e.find("scen.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("min_frontier_length_m"), std::string::npos) << e;
  e = error_of("kind: frontier\nsensor_range_m: 0\n");
  EXPECT_NE(e.find("scen.yaml:2"), std::string::npos) << e;
  e = error_of("kind: frontier\nblacklist_time_s: -5\n");
  EXPECT_NE(e.find("scen.yaml:2"), std::string::npos) << e;
  e = error_of("kind: frontier\nmax_goal_attempts: 0\n");
  EXPECT_NE(e.find("scen.yaml:2"), std::string::npos) << e;
  e = error_of("kind: frontier\n\nsensor_rnage_m: 1\n");
  EXPECT_NE(e.find("scen.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("sensor_rnage_m"), std::string::npos) << e;
  e = error_of("kind: thesis\n");
  EXPECT_NE(e.find("scen.yaml:1"), std::string::npos) << e;
  e = error_of("kind: frontier\ngain: everything\n");
  EXPECT_NE(e.find("scen.yaml:2"), std::string::npos) << e;
  e = error_of("kind: frontier\nmin_frontier_length_m: abc\n");
  EXPECT_NE(e.find("scen.yaml:2"), std::string::npos) << e;
  // The ToF ring's keys (follow_route, looking at the frontier on arrival), the enclosed test.
  for (const char* bad :
       {"follow_route: 2", "follow_route: -1", "look_at_frontier_rad: -0.1",
        "look_at_frontier_rad: 4", "look_wheel_speed_rad_s: 0", "look_timeout_s: -1",
        "enclosed_test: 2", "enclosed_test: -1", "enclosed_test: yes"}) {
    e = error_of(std::string("kind: frontier\n") + bad + "\n");
    EXPECT_NE(e.find("scen.yaml:2"), std::string::npos) << bad << ": " << e;
    const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
    EXPECT_NE(e.find(key), std::string::npos) << bad << ": " << e;
  }
  // Cross-key rules name the explorer's node.
  e = error_of("kind: frontier\nrobot_radius_m: 0.2\ninflation_radius_m: 0.1\n");
  EXPECT_NE(e.find("scen.yaml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("inflation_radius_m must be >= robot_radius_m"), std::string::npos) << e;
  e = error_of("kind: frontier\nreplan_period_s: 20\nstall_timeout_s: 10\n");
  EXPECT_NE(e.find("replan_period_s must be < stall_timeout_s"), std::string::npos) << e;
  e = error_of("kind: frontier\ngain_scale: 0\npotential_scale: 0\n");
  EXPECT_NE(e.find("both 0"), std::string::npos) << e;
  EXPECT_EQ(error_of("kind: frontier\n"), "");
  FrontierExplorerConfig bad;
  bad.robot_radius_m = -1;
  EXPECT_THROW(FrontierExplorer{bad}, Error);
}

TEST(FrontierConfig, EveryKeyIsInTheDocs) {
  std::ifstream in(std::string(SWARMMAP_ROOT) + "/docs/exploration.md");
  ASSERT_TRUE(in.good());
  std::stringstream s;
  s << in.rdbuf();
  const std::string doc = s.str();
  for (const auto& k : frontier_explorer_config_keys())
    EXPECT_NE(doc.find("| `" + k.key + "` | " + k.default_value + " |"), std::string::npos)
        << k.key << " (default " << k.default_value << ") not in the key table";
}

}  // namespace
}  // namespace swarmmap::explore
