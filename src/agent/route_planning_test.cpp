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

}  // namespace
}  // namespace swarmmap::agent
