// The frontier explorer in a closed loop on a rasterised truth world. Only this test knows the
// truth: a "perfect sensor" reveals the truth cells within a range along lines of sight around
// the robot into the robot's map, and the robot teleports along the explorer's route one cell
// per step. The explorer sees nothing but that map and the pose.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "explore/frontier_explorer.hpp"
#include "world/load_world.hpp"
#include "world/rasterize.hpp"

namespace swarmmap::explore {
namespace {

using mapping::CellState;

struct LoopResult {
  EndReason reason = EndReason::None;
  double explored_fraction = 0.0;  ///< reachable free truth cells the map knows as free
  int goals_chosen = 0;
  int truth_occupied_visits = 0;  ///< route cells that are walls in the truth (collisions)
  double t_end_s = 0.0;
  int unreachable = 0;
  int retired_cells = 0;
  double reachable_m2 = 0.0;  ///< area of the free truth cells connected to the start
  double free_area_m2 = 0.0;  ///< world::free_area of the world
};

class TruthWorld {
 public:
  TruthWorld(const std::string& world_path, double cell_m) {
    const world::World w = world::load_world(world_path).world;
    free_area_m2 = world::free_area(w);
    truth_ = world::rasterize(w, cell_m);
    map_.geometry = {truth_.origin, cell_m, truth_.occupied.width(), truth_.occupied.height()};
    map_.cells = Grid<CellState>(map_.geometry.width, map_.geometry.height, CellState::Unknown);
  }
  bool occupied(int x, int y) const {
    return !truth_.occupied.in_bounds(x, y) || truth_.occupied(x, y) != 0;
  }
  // Rays every half cell of arc at the range, stepped a quarter cell: every cell within range
  // on a line of sight is reached; a ray stops at (and reveals) the first wall cell.
  void sense(const Vec2& p, double range_m) {
    const mapping::MapGeometry& g = map_.geometry;
    const int rays = static_cast<int>(std::ceil(2 * std::numbers::pi * range_m / (g.cell_m / 2)));
    const double step = g.cell_m / 4;
    for (int k = 0; k < rays; ++k) {
      const double a = 2 * std::numbers::pi * k / rays;
      const Vec2 d{std::cos(a), std::sin(a)};
      for (double s = 0; s <= range_m; s += step) {
        const Vec2 q = p + d * s;
        const int x = g.cell_x(q.x), y = g.cell_y(q.y);
        if (!g.in_bounds(x, y)) break;
        if (occupied(x, y)) {
          map_.cells(x, y) = CellState::Occupied;
          break;
        }
        map_.cells(x, y) = CellState::Free;
      }
    }
  }
  // Free truth cells 4-connected to the start.
  double explored_fraction(const Vec2& start) const {
    const mapping::MapGeometry& g = map_.geometry;
    Grid<std::uint8_t> seen(g.width, g.height, 0);
    std::vector<std::pair<int, int>> stack{{g.cell_x(start.x), g.cell_y(start.y)}};
    seen(stack[0].first, stack[0].second) = 1;
    long long reachable = 0, known = 0;
    while (!stack.empty()) {
      const auto [x, y] = stack.back();
      stack.pop_back();
      ++reachable;
      known += map_.cells(x, y) == CellState::Free;
      const int nb[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (const auto& n : nb)
        if (g.in_bounds(n[0], n[1]) && !occupied(n[0], n[1]) && !seen(n[0], n[1])) {
          seen(n[0], n[1]) = 1;
          stack.push_back({n[0], n[1]});
        }
    }
    reachable_cells = reachable;
    return static_cast<double>(known) / static_cast<double>(reachable);
  }
  const mapping::CellStateGrid& map() const { return map_; }
  double free_area_m2 = 0.0;
  mutable long long reachable_cells = 0;

 private:
  world::SourceGrid truth_;
  mapping::CellStateGrid map_;
};

LoopResult explore_world(const std::string& world_path, Vec2 start, double sensor_range_m,
                         double retire_radius_m = 0.0) {
  const double cell = 0.025, speed_m_s = 0.25;
  const double dt = cell / speed_m_s;  // one cell per step
  TruthWorld world(world_path, cell);
  FrontierExplorerConfig c;
  c.sensor_range_m = sensor_range_m;
  c.retire_radius_m = retire_radius_m;
  FrontierExplorer ex(c);
  Vec2 pose = start;
  std::vector<Vec2> route;
  std::size_t next = 0;
  int choices = 0;
  LoopResult r;
  const mapping::MapGeometry& g = world.map().geometry;
  double t = 0;
  for (int step = 0; step < 40000 && !ex.done(); ++step, t += dt) {
    world.sense(pose, sensor_range_m);
    const FrontierDecision d = ex.update(world.map(), Pose2(pose, 0.0), t);
    if (d.action == FrontierDecision::Action::Goal && ex.stats().choices != choices) {
      route = d.path_m;
      next = 0;
    }
    choices = ex.stats().choices;
    if (d.action != FrontierDecision::Action::Goal) continue;
    if (next < route.size() && (route[next] - pose).norm() < 1e-9) ++next;
    if (next < route.size()) {
      pose = route[next++];
      if (world.occupied(g.cell_x(pose.x), g.cell_y(pose.y))) ++r.truth_occupied_visits;
    }
  }
  r.reason = ex.end().reason;
  r.t_end_s = t;
  r.goals_chosen = ex.stats().goals_chosen;
  r.unreachable = ex.end().unreachable_frontiers;
  r.retired_cells = ex.stats().retired_cells;
  r.explored_fraction = world.explored_fraction(start);
  r.reachable_m2 = static_cast<double>(world.reachable_cells) * cell * cell;
  r.free_area_m2 = world.free_area_m2;
  return r;
}

void report(const char* name, const LoopResult& r) {
  ::testing::Test::RecordProperty(std::string(name) + "_goals_chosen", r.goals_chosen);
  std::printf(
      "%s: %s after %.1f s, explored %.4f of %.2f m^2 reachable (free area %.2f m^2), %d goals, "
      "%d unreachable frontiers left\n",
      name, to_string(r.reason), r.t_end_s, r.explored_fraction, r.reachable_m2, r.free_area_m2,
      r.goals_chosen, r.unreachable);
  // The fraction is of a real area: the free space connected to the start is most of the
  // world's free area (the rest: cells that the rasterised walls' boundary cells take).
  EXPECT_GT(r.reachable_m2, 0.9 * r.free_area_m2);
  EXPECT_LT(r.reachable_m2, 1.0 * r.free_area_m2);
}

const Vec2 kSection1Start{-2.31867, -2.11749};

TEST(FrontierClosedLoop, ThesisMap1LidarLikeRangeEndsExplored) {
  const LoopResult r =
      explore_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml", kSection1Start, 3.5);
  report("lidar_3.5m", r);
  EXPECT_EQ(r.reason, EndReason::Explored);
  EXPECT_GE(r.explored_fraction, 0.95);
  EXPECT_GT(r.goals_chosen, 1);
  EXPECT_EQ(r.truth_occupied_visits, 0);
}

TEST(FrontierClosedLoop, ThesisMap1TofLikeRangeEndsExplored) {
  const LoopResult r =
      explore_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml", kSection1Start, 1.2);
  report("tof_1.2m", r);
  EXPECT_EQ(r.reason, EndReason::Explored);
  EXPECT_GE(r.explored_fraction, 0.95);
  EXPECT_GT(r.goals_chosen, 1);
  EXPECT_EQ(r.truth_occupied_visits, 0);
}

// Retiring on, with a sensor that resolves every cell in sight: nothing in sight stays unknown,
// so nothing the perfect sensor could reveal is retired early; the run still ends explored with
// the whole reachable space known.
TEST(FrontierClosedLoop, ThesisMap1LidarLikeRangeWithRetiringStillExploresEverything) {
  const LoopResult r = explore_world(std::string(SWARMMAP_ROOT) + "/worlds/thesis-map1.yaml",
                                     kSection1Start, 3.5, 0.3);
  report("lidar_3.5m_retire", r);
  EXPECT_EQ(r.reason, EndReason::Explored);
  EXPECT_GE(r.explored_fraction, 0.95);
  EXPECT_EQ(r.truth_occupied_visits, 0);
}

}  // namespace
}  // namespace swarmmap::explore
