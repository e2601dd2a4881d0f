#include "agent/navigator.hpp"

#include <gtest/gtest.h>

#include "agent/navigator_config.hpp"
#include "core/error.hpp"
#include "mapping/point_map.hpp"

namespace swarmmap::agent {
namespace {

constexpr control::DriveLimits kDrive{0.035, 0.1497, 8.0};

// Drives an ideal unicycle with the navigator's commands; returns the final pose.
Pose2 run(Navigator& nav, const std::vector<Vec2>& points, Pose2 pose, double max_s,
          const std::function<std::optional<double>(const Pose2&)>& clearance = nullptr) {
  const double dt = 0.003;
  const mapping::PointMap pts(points);
  for (int k = 0; k * dt < max_s && !nav.done(); ++k) {
    const WheelCommand c =
        nav.step(pts, pose, dt, false, clearance ? clearance(pose) : std::nullopt);
    const double v = kDrive.wheel_radius_m * (c.left_rad_s + c.right_rad_s) / 2;
    const double w = kDrive.wheel_radius_m * (c.right_rad_s - c.left_rad_s) / kDrive.axle_m;
    pose.position += pose.heading() * (v * dt);
    pose.yaw = wrap_angle(pose.yaw + w * dt);
  }
  return pose;
}

std::vector<Vec2> wall() {
  std::vector<Vec2> pts;
  for (int i = -100; i <= 100; ++i) pts.push_back({1.0, 0.01 * i});
  return pts;
}

TEST(Navigator, ReachesAPointGoalAroundAWall) {
  for (const std::string c : {"thesis_pid", "lqr", "pure_pursuit"}) {
    NavigatorConfig cfg;
    cfg.controller = c;
    Navigator nav(kDrive, cfg);
    nav.start(mapping::PointMap(wall()), Pose2(0, 0, 0), {2.0, 0.0});
    ASSERT_EQ(nav.state(), NavigationState::Following) << c;
    const Pose2 end = run(nav, wall(), Pose2(0, 0, 0), 600.0);
    EXPECT_EQ(nav.state(), NavigationState::Reached) << c << ": " << nav.end_reason();
    EXPECT_LT(distance(end.position, {2.0, 0.0}), 0.031) << c;
    EXPECT_EQ(nav.replans(), 0) << c;
  }
}

TEST(Navigator, StopsInsideAGoalDisc) {
  NavigatorConfig cfg;
  Navigator nav(kDrive, cfg);
  nav.start(mapping::PointMap(std::vector<Vec2>{}), Pose2(0, 0, 0), {2.0, 0.0}, 0.6);
  const Pose2 end = run(nav, {}, Pose2(0, 0, 0), 120.0);
  EXPECT_EQ(nav.state(), NavigationState::Reached);
  EXPECT_LE(distance(end.position, {2.0, 0.0}), 0.4 + 1e-9);
  EXPECT_GT(distance(end.position, {2.0, 0.0}), 0.3);
}

TEST(Navigator, ARouteToADiscEndsJustInsideItsReach) {
  NavigatorConfig cfg;  // disc margin 0.2 m: a 0.6 m disc is reached within 0.4 m of its centre
  Navigator nav(kDrive, cfg);
  nav.start(mapping::PointMap(std::vector<Vec2>{}), Pose2(0, 0, 0), {2.0, 0.0}, 0.6);
  ASSERT_GE(nav.route().size(), 2u);
  // Cut where the straight route first comes 0.05 m inside the 0.4 m reach: 0.35 m short.
  EXPECT_NEAR(distance(nav.route().back(), {2.0, 0.0}), 0.35, 1e-9);
  EXPECT_NEAR(nav.first_route().length_m, 1.65, 1e-9);
}

TEST(Navigator, SomethingAheadThatStaysMeansBackOffReplanAndFinallyGiveUp) {
  NavigatorConfig cfg;
  cfg.max_replans = 2;
  Navigator nav(kDrive, cfg);
  nav.start(mapping::PointMap(std::vector<Vec2>{}), Pose2(0, 0, 0), {2.0, 0.0});
  // An invisible obstacle the map does not hold: always 0.1 m ahead.
  run(nav, {}, Pose2(0, 0, 0), 300.0, [](const Pose2&) { return std::optional<double>(0.1); });
  EXPECT_EQ(nav.state(), NavigationState::Failed);
  EXPECT_EQ(nav.replans(), 2);
  EXPECT_NE(nav.end_reason().find("gave up after 2 replans"), std::string::npos)
      << nav.end_reason();
}

TEST(Navigator, NoRouteIsReported) {
  NavigatorConfig cfg;
  Navigator nav(kDrive, cfg);
  // Goal outside every grid the planner could build is impossible; an enclosed start is not:
  std::vector<Vec2> box;
  for (int i = 0; i < 400; ++i) box.push_back(Vec2::from_angle(i * 2 * 3.14159265 / 400) * 0.3);
  nav.start(mapping::PointMap(box), Pose2(0, 0, 0), {2.0, 0.0});
  // Enclosed: the closest reachable cell is inside; the route is approximate and ends short,
  // so the navigator replans until it gives up, and says so.
  run(nav, box, Pose2(0, 0, 0), 600.0);
  EXPECT_EQ(nav.state(), NavigationState::Failed);
  EXPECT_FALSE(nav.end_reason().empty());
}

// Issue 14 item 13: an approximate route that ends where it was planned (the robot enclosed by
// a 0.3 m ring, the goal outside) made the navigator replan at every control step, 20 plans in
// a few hundredths of a second, and give up. Now a route that ended within replan_progress_m
// (0.05 m) of where it was planned counts as blocked: the robot backs off for backoff_s (0.6 s)
// before each new plan, and it gives up after max_blocked_s (5 s here) of being blocked, so
// 5 / 0.6 -> 8 or 9 plans after at least 5 s, and it says how long it was blocked.
TEST(Navigator, ARouteEndingWhereItWasPlannedBacksOffAndCountsSecondsBlocked) {
  NavigatorConfig cfg;
  cfg.max_blocked_s = 5.0;
  Navigator nav(kDrive, cfg);
  std::vector<Vec2> ring;
  for (int i = 0; i < 400; ++i) ring.push_back(Vec2::from_angle(i * 2 * 3.14159265 / 400) * 0.3);
  const mapping::PointMap map(ring);
  Pose2 pose(0, 0, 0);
  nav.start(map, pose, {2.0, 0.0});
  const double dt = 0.01;
  double t = 0.0;
  double reversing_s = 0.0;
  while (!nav.done() && t < 120.0) {
    const WheelCommand c = nav.step(map, pose, dt, false, std::nullopt);
    if (c.left_rad_s < 0 && c.right_rad_s < 0) reversing_s += dt;
    const double v = kDrive.wheel_radius_m * (c.left_rad_s + c.right_rad_s) / 2;
    const double w = kDrive.wheel_radius_m * (c.right_rad_s - c.left_rad_s) / kDrive.axle_m;
    pose.position += pose.heading() * (v * dt);
    pose.yaw = wrap_angle(pose.yaw + w * dt);
    t += dt;
  }
  EXPECT_EQ(nav.state(), NavigationState::Failed);
  EXPECT_GE(t, 5.0);
  EXPECT_GE(nav.blocked_s(), 5.0);
  EXPECT_LT(nav.blocked_s(), 5.0 + 0.6 + 2 * dt);
  // Each plan after the first follows a whole back-off: 0.6 s reversing per plan.
  EXPECT_GE(nav.replans(), 8);
  EXPECT_LE(nav.replans(), 9);
  EXPECT_GE(reversing_s, 0.6 * nav.replans() - 1e-9);
  EXPECT_NE(nav.end_reason().find("s blocked"), std::string::npos) << nav.end_reason();
  EXPECT_LT(distance(pose.position, {0, 0}), 0.3);
}

// A route given from elsewhere (the frontier explorer's) straight through a wall the map does
// not hold (at x = 1): the sensors see the wall ahead, the robot stops short of it, and instead
// of replanning on the map that lacks the wall (the same route again) the navigator fails and
// says where the wall was seen, so that the route's owner can plan around it.
TEST(Navigator, AGivenRouteBlockedAheadFailsAndSaysWhere) {
  NavigatorConfig cfg;
  cfg.controller = "lqr";
  Navigator nav(kDrive, cfg);
  const Pose2 start(0, 0, 0);
  nav.follow({{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}}, start, {2.0, 0.0});
  ASSERT_EQ(nav.state(), NavigationState::Following);
  double max_x = 0.0;
  const Pose2 end = run(nav, {}, start, 120.0, [&](const Pose2& p) -> std::optional<double> {
    max_x = std::max(max_x, p.position.x);
    const double d = 1.0 - p.position.x;  // the wall's face, straight ahead
    return d < 0.5 ? std::optional<double>(d) : std::nullopt;
  });
  EXPECT_EQ(nav.state(), NavigationState::Failed);
  EXPECT_EQ(nav.replans(), 0);
  EXPECT_NE(nav.end_reason().find("cannot be followed"), std::string::npos) << nav.end_reason();
  ASSERT_TRUE(nav.blocked_at().has_value());
  // Stopped once the wall came within stop_distance_m (0.14 m) of the centre.
  EXPECT_NEAR(nav.blocked_at()->x, 1.0, 0.01);
  EXPECT_NEAR(nav.blocked_at()->y, 0.0, 0.01);
  EXPECT_LT(max_x, 1.0 - 0.13);
  EXPECT_LT(end.position.x, 1.0 - 0.13);
}

// The rotation shim: a route that starts behind the robot. Without it the LQR follower meets
// the route by driving backwards (the body's back first, where a 3pi+ ring has no sensor); with
// it the robot turns on the spot (the centre stays put) until it faces the route, then drives
// forwards.
TEST(Navigator, ARouteBehindIsMetByTurningOnTheSpot) {
  const std::vector<Vec2> route{{0.0, 0.0}, {-1.0, 0.0}};
  for (const double shim : {0.0, 1.0}) {
    NavigatorConfig cfg;
    cfg.controller = "lqr";
    cfg.rotate_in_place_rad = shim;
    Navigator nav(kDrive, cfg);
    nav.follow(route, Pose2(0, 0, 0), {-1.0, 0.0});
    double backwards_m = 0.0, max_off = 0.0;  // driven backwards; off the route's line (m)
    Pose2 prev(0, 0, 0);
    const Pose2 end = run(nav, {}, Pose2(0, 0, 0), 60.0, [&](const Pose2& p) {
      backwards_m += std::max(0.0, -(p.position - prev.position).dot(prev.heading()));
      max_off = std::max(max_off, std::abs(p.position.y));
      prev = p;
      return std::optional<double>();
    });
    EXPECT_EQ(nav.state(), NavigationState::Reached) << shim << ": " << nav.end_reason();
    EXPECT_LT(distance(end.position, {-1.0, 0.0}), 0.031);
    if (shim > 0) {
      EXPECT_EQ(nav.rotations(), 1);
      // About 1 cm: after the turn the LQR's control point (5 cm ahead) stands past the
      // reference at the route's start, and is pulled back onto it.
      EXPECT_LT(backwards_m, 0.02);
      EXPECT_LT(max_off, 0.02);  // turned where it stood
    } else {
      EXPECT_EQ(nav.rotations(), 0);
      EXPECT_GT(backwards_m, 0.9);  // most of the metre in reverse
    }
  }
}

// The rotation shim's keys: read, written back, and bad values named with file, line and key.
TEST(NavigatorConfig, RotationShimKeysAreReadStrictly) {
  const NavigatorConfig c = read_navigator_config(
      ConfigNode::parse("rotate_in_place_rad: 1.2\nrotate_done_rad: 0.2\nrotate_lookahead_m: 0.15\n"
                        "rotate_wheel_speed_rad_s: 4\n",
                        "nav.yaml"));
  EXPECT_DOUBLE_EQ(c.rotate_in_place_rad, 1.2);
  EXPECT_DOUBLE_EQ(c.rotate_done_rad, 0.2);
  EXPECT_DOUBLE_EQ(c.rotate_lookahead_m, 0.15);
  EXPECT_DOUBLE_EQ(c.rotate_wheel_speed_rad_s, 4.0);
  EXPECT_DOUBLE_EQ(to_yaml(c)["rotate_in_place_rad"].as<double>(), 1.2);
  EXPECT_DOUBLE_EQ(read_navigator_config(ConfigNode::parse("{}", "nav.yaml")).rotate_in_place_rad,
                   0.0);  // off by default: the thesis mode is unchanged
  auto error_of = [](const std::string& text) -> std::string {
    try {
      read_navigator_config(ConfigNode::parse(text, "nav.yaml"));
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  std::string e = error_of("rotate_in_place_rad: -0.1\n");
  EXPECT_NE(e.find("nav.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("rotate_in_place_rad"), std::string::npos) << e;
  e = error_of("rotate_wheel_speed_rad_s: 0\n");
  EXPECT_NE(e.find("rotate_wheel_speed_rad_s"), std::string::npos) << e;
  e = error_of("rotate_in_place_rad: 0.5\nrotate_done_rad: 0.6\n");
  EXPECT_NE(e.find("rotate_done_rad must be below rotate_in_place_rad"), std::string::npos) << e;
  EXPECT_EQ(error_of("rotate_in_place_rad: 0\nrotate_done_rad: 0.6\n"), "");  // off: no rule
}

}  // namespace
}  // namespace swarmmap::agent
