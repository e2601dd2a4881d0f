#include "agent/route_planning.hpp"

#include <gtest/gtest.h>

#include "core/angle.hpp"

namespace swarmmap::agent {
namespace {

// A wall of points along x = 1 from y = -1 to y = 1 (1 cm apart) between start and goal.
std::vector<Vec2> wall() {
  std::vector<Vec2> pts;
  for (int i = -100; i <= 100; ++i) pts.push_back({1.0, 0.01 * i});
  return pts;
}

TEST(PlanRoute, GoesAroundAWallKeepingTheRobotClear) {
  RoutePlanningConfig cfg;
  const auto r = plan_route(wall(), {0.0, 0.0}, {2.0, 0.0}, cfg);
  ASSERT_EQ(r.status, planning::PlanStatus::Exact);
  EXPECT_EQ(r.waypoints.front(), Vec2(0.0, 0.0));
  EXPECT_EQ(r.waypoints.back(), Vec2(2.0, 0.0));
  // Around the end of the wall: straight-line lower bound 2 * hypot(1, 1 + clearance).
  EXPECT_GT(r.length_m, 2 * std::hypot(1.0, 1.0));
  EXPECT_LT(r.length_m, 3.6);
  // Every waypoint segment stays at least the robot radius from every wall point.
  for (std::size_t i = 1; i < r.waypoints.size(); ++i) {
    const Vec2 a = r.waypoints[i - 1], b = r.waypoints[i];
    for (const Vec2& p : wall()) {
      const Vec2 ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squared_norm(), 0.0, 1.0);
      EXPECT_GT(distance(p, a + ab * t), cfg.robot_radius_m) << "segment " << i;
    }
  }
}

TEST(PlanRoute, ThesisModeIsFourConnectedDijkstraOnTenCentimetreCells) {
  RoutePlanningConfig cfg;
  cfg.cell_m = 0.1;
  cfg.algorithm = planning::Algorithm::Dijkstra;
  cfg.connectivity = planning::Connectivity::Four;
  cfg.thesis_start_shift = true;
  cfg.robot_radius_m = 0.0;
  cfg.smooth = false;
  const auto r = plan_route({}, {0.05, 0.05}, {0.55, 0.35}, cfg);
  ASSERT_EQ(r.status, planning::PlanStatus::Exact);
  // Open grid, 4-connected: 5 + 3 cell moves, the polyline through the centres.
  ASSERT_EQ(r.cells.size(), 9u);
  EXPECT_NEAR(r.length_m, 0.8, 1e-9);
}

TEST(PlanRoute, UnreachableGoalGivesTheClosestReachablePath) {
  // A closed ring of points around the goal.
  std::vector<Vec2> ring;
  for (int i = 0; i < 400; ++i)
    ring.push_back(Vec2{2.0, 0.0} + Vec2::from_angle(i * 2 * swarmmap::kPi / 400) * 0.4);
  const auto r = plan_route(ring, {0.0, 0.0}, {2.0, 0.0}, {});
  EXPECT_EQ(r.status, planning::PlanStatus::Approximate);
  ASSERT_FALSE(r.waypoints.empty());
  // It ends outside the ring, on the side facing the start.
  EXPECT_GT(distance(r.waypoints.back(), {2.0, 0.0}), 0.4);
  EXPECT_LT(distance(r.waypoints.back(), {2.0, 0.0}), 0.4 + 0.078 + 0.1);
}

// A map that knows a strip of free floor: the cells with |y| <= 0.15 m from x = -0.2 to 2.2 m,
// and the U around it down to y = -1 (x in [-0.2, 0.2] and [1.8, 2.2]); a wall of obstacle cells
// across the strip at x = 1 (|y| <= 0.3 m). Everything else is unknown.
class StripMap final : public mapping::Map {
 public:
  static bool wall(Vec2 p) { return std::abs(p.x - 1.0) < 0.0125 && std::abs(p.y) <= 0.3; }
  static bool known_free(Vec2 p) {
    const bool strip = std::abs(p.y) <= 0.15 && p.x >= -0.2 && p.x <= 2.2;
    const bool legs =
        p.y >= -1.0 && p.y <= 0.15 && ((p.x >= -0.2 && p.x <= 0.2) || (p.x >= 1.8 && p.x <= 2.2));
    const bool bottom = p.y >= -1.0 && p.y <= -0.7 && p.x >= -0.2 && p.x <= 2.2;
    return !wall(p) && (strip || legs || bottom);
  }
  void insert(const Pose2&, const SensorFrame&) override {}
  mapping::CellState state_at(Vec2 p) const override {
    return wall(p)         ? mapping::CellState::Occupied
           : known_free(p) ? mapping::CellState::Free
                           : mapping::CellState::Unknown;
  }
  double occupied_probability(Vec2 p) const override { return wall(p) ? 0.9 : 0.5; }
  mapping::CellStateGrid snapshot(const mapping::MapGeometry& w) const override {
    mapping::CellStateGrid g{w, Grid<mapping::CellState>(w.width, w.height)};
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x) g.cells(x, y) = state_at(w.center(x, y));
    return g;
  }
  std::uint64_t version() const override { return 1; }
  mapping::MapBox changed_since(std::uint64_t) const override { return {}; }
  mapping::MapBox extent() const override {
    mapping::MapBox b;
    b.add(Vec2{-0.2, -1.0});
    b.add(Vec2{2.2, 0.3});
    return b;
  }
  void occupancy(const mapping::MapGeometry& w, Grid<std::uint8_t>& out) const override {
    out.assign(w.width, w.height, 0);
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x) out(x, y) = wall(w.center(x, y));
  }
  void assign_obstacle_points(const std::vector<Vec2>&) override {}
  std::unique_ptr<mapping::Map> clone() const override { return std::make_unique<StripMap>(); }
  std::vector<Vec2> obstacle_points() const override { return {}; }
  const char* kind() const override { return "strip"; }
};

TEST(PlanRoute, AvoidUnknownKeepsToKnownFreeFloor) {
  const StripMap map;
  RoutePlanningConfig cfg;
  cfg.robot_radius_m = 0.05;
  // Unknown as free: over the wall's end through the unknown north of it (about 2.3 m).
  const PlannedRoute open = plan_route(map, {0.0, 0.0}, {2.0, 0.0}, cfg);
  ASSERT_EQ(open.status, planning::PlanStatus::Exact);
  EXPECT_FALSE(open.known_free_only);
  EXPECT_LT(open.length_m, 2.6);
  // Known free only: down the west leg, along the bottom (y <= -0.7), up the east leg: at
  // least 2 * hypot(1, 0.7) long.
  cfg.avoid_unknown = true;
  const PlannedRoute known = plan_route(map, {0.0, 0.0}, {2.0, 0.0}, cfg);
  ASSERT_EQ(known.status, planning::PlanStatus::Exact);
  EXPECT_TRUE(known.known_free_only);
  EXPECT_GT(known.length_m, 2 * std::hypot(1.0, 0.7));
  double lowest = 0.0;
  for (const Vec2& p : known.waypoints) lowest = std::min(lowest, p.y);
  EXPECT_LT(lowest, -0.7);
  for (const Vec2& p : known.waypoints) EXPECT_NE(map.state_at(p), mapping::CellState::Unknown);
  // A goal in the unknown: no route on known floor, so the plan falls back to unknown as free.
  const PlannedRoute fallback = plan_route(map, {0.0, 0.0}, {1.0, 1.0}, cfg);
  EXPECT_EQ(fallback.status, planning::PlanStatus::Exact);
  EXPECT_FALSE(fallback.known_free_only);
}

TEST(RoutePlanner, WarmReplansEqualFreshOnes) {
  // The same planner over a growing wall: every route equals a one-shot plan of the same map.
  RoutePlanningConfig cfg;
  RoutePlanner planner(cfg);
  PlannedRoute warm;
  std::vector<Vec2> pts;
  for (int k = 0; k < 12; ++k) {
    for (int i = 0; i < 20; ++i) pts.push_back({1.0, -1.0 + 0.01 * (20 * k + i)});
    planner.plan(pts, {0.0, 0.1 * k - 0.5}, {2.0, 0.0}, warm);
    const PlannedRoute fresh = plan_route(pts, {0.0, 0.1 * k - 0.5}, {2.0, 0.0}, cfg);
    EXPECT_EQ(warm.costmap, fresh.costmap) << k;
    EXPECT_EQ(warm.waypoints, fresh.waypoints) << k;
    EXPECT_EQ(warm.expansions, fresh.expansions) << k;
  }
  EXPECT_EQ(planner.plans(), 12);
  EXPECT_GT(planner.costmap()->stats().changed_cells, 0);
}

}  // namespace
}  // namespace swarmmap::agent
