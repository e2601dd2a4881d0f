#include "agent/scan_to_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "agent/square_room_fixture.hpp"
#include "core/angle.hpp"
#include "mapping/occupancy_grid_map.hpp"

namespace swarmmap::agent {
namespace {

constexpr double kCell = 0.025;

// A robot with no distance sensors: match() is given its points directly.
RobotDescription bare_robot() {
  RobotDescription d;
  d.wheel_radius_m = 0.016;
  d.axle_length_m = 0.096;
  d.odometry_axle_m = 0.096;
  return d;
}

// Occupied cells along segment a-b (a point every half cell) into `out`.
void wall(std::vector<Vec2>& out, Vec2 a, Vec2 b) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / (0.5 * kCell)));
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (double(i) / n));
}

// Where a ray from `o` along `angle` first meets one of the axis-parallel walls (x = xs[i] for
// y in [ylo, yhi], y = ys[j] for x in [xlo, xhi]); +inf when none.
struct Box {
  double x0, y0, x1, y1;
};
double cast(const std::vector<Box>& walls, Vec2 o, double angle) {
  const Vec2 u = Vec2::from_angle(angle);
  double best = std::numeric_limits<double>::infinity();
  for (const Box& w : walls) {
    if (w.x0 == w.x1 && std::abs(u.x) > 1e-12) {
      const double t = (w.x0 - o.x) / u.x, y = o.y + t * u.y;
      if (t > 0 && y >= w.y0 && y <= w.y1) best = std::min(best, t);
    }
    if (w.y0 == w.y1 && std::abs(u.y) > 1e-12) {
      const double t = (w.y0 - o.y) / u.y, x = o.x + t * u.x;
      if (t > 0 && x >= w.x0 && x <= w.x1) best = std::min(best, t);
    }
  }
  return best;
}

mapping::OccupancyGridMap map_of(const std::vector<Box>& walls) {
  std::vector<Vec2> pts;
  for (const Box& w : walls) wall(pts, {w.x0, w.y0}, {w.x1, w.y1});
  mapping::OccupancyGridConfig g;
  g.cell_m = kCell;
  mapping::OccupancyGridMap map(bare_robot(), g);
  map.assign_obstacle_points(pts);
  return map;
}

// The robot-frame returns of rays every `step_deg` from the robot at `truth`, out to 1.2 m (the
// VL53L0X's accurate range), as a turning ring gathers them over a window.
std::vector<Vec2> returns(const std::vector<Box>& walls, const Pose2& truth, double step_deg) {
  std::vector<Vec2> pts;
  for (double a = 0; a < 360; a += step_deg) {
    const double r = cast(walls, truth.position, truth.yaw + deg2rad(a));
    if (r <= 1.2) pts.push_back(Vec2::from_angle(deg2rad(a)) * r);
  }
  return pts;
}

estimation::ScanToMapConfig config() {
  estimation::ScanToMapConfig c;
  c.enabled = true;
  c.min_returns = 10;
  return c;
}

double cov(const ScanMatch& m, int r, int c) {
  return m.covariance[static_cast<std::size_t>(r * 3 + c)];
}

// Walls run through cell centres (c = k cell + cell / 2), so the map's occupied cells hold them
// without the half-cell shift of a wall on a cell edge.
constexpr double c(int k) {
  return (k + 0.5) * kCell;
}
// A 2 m x 1.6 m room: corners constrain every direction.
const std::vector<Box> kRoom{{c(0), c(0), c(80), c(0)},
                             {c(0), c(64), c(80), c(64)},
                             {c(0), c(0), c(0), c(64)},
                             {c(80), c(0), c(80), c(64)}};

TEST(ScanToMap, RecoversAKnownOffsetInARoom) {
  const mapping::OccupancyGridMap map = map_of(kRoom);
  const Pose2 truth(0.7, 0.55, 0.3);
  const std::vector<Vec2> pts = returns(kRoom, truth, 4.0);
  ASSERT_GE(pts.size(), 60u);
  const std::vector<double> sig(pts.size(), 0.01);
  ScanToMap s2m(bare_robot(), config(), kCell);
  // The prediction off by 6 cm and 3 deg; its covariance says so (sigma 5 cm, 3 deg).
  const Pose2 prediction(truth.x() + 0.04, truth.y() - 0.045, truth.yaw + deg2rad(3.0));
  const estimation::Covariance3 p{0.0025, 0, 0, 0, 0.0025, 0, 0, 0, 0.0027};
  const ScanMatch m = s2m.match(pts, sig, prediction, p, map);
  ASSERT_EQ(m.verdict, ScanMatch::Verdict::Accepted);
  EXPECT_EQ(m.constrained, 3);
  // Within half a cell and a third of a degree of the truth.
  EXPECT_LT((m.pose.position - truth.position).norm(), 0.5 * kCell);
  EXPECT_LT(std::abs(wrap_angle(m.pose.yaw - truth.yaw)), deg2rad(0.35));
  EXPECT_GT(m.score, 0.9);
  // Every sigma at least the cell's quantisation (cell / sqrt 12) and at most max_std_m.
  for (int k = 0; k < 2; ++k) {
    EXPECT_GE(std::sqrt(cov(m, k, k)), kCell / std::sqrt(12.0) - 1e-9);
    EXPECT_LE(std::sqrt(cov(m, k, k)), config().max_std_m);
  }
}

TEST(ScanToMap, ACorridorConstrainsOnlyAcrossIt) {
  // Two walls 0.5 m apart (y = -0.2625, 0.2375) along x, 6 m long: nothing fixes x.
  const std::vector<Box> corridor{{-3, c(-11), 3, c(-11)}, {-3, c(9), 3, c(9)}};
  const mapping::OccupancyGridMap map = map_of(corridor);
  const Pose2 truth(0.1, 0.03, 0.0);
  const std::vector<Vec2> pts = returns(corridor, truth, 3.0);
  const std::vector<double> sig(pts.size(), 0.01);
  ScanToMap s2m(bare_robot(), config(), kCell);
  const Pose2 prediction(truth.x() + 0.05, truth.y() - 0.04, truth.yaw + deg2rad(2.0));
  const estimation::Covariance3 p{0.0025, 0, 0, 0, 0.0025, 0, 0, 0, 0.0027};
  const ScanMatch m = s2m.match(pts, sig, prediction, p, map);
  ASSERT_EQ(m.verdict, ScanMatch::Verdict::Accepted);
  EXPECT_EQ(m.constrained, 2);  // across the corridor and the yaw
  // Across: the truth; along: the prediction kept, with a variance that gives it no weight.
  EXPECT_NEAR(m.pose.y(), truth.y(), 0.5 * kCell);
  EXPECT_NEAR(m.pose.yaw, truth.yaw, deg2rad(0.5));
  EXPECT_NEAR(m.pose.x(), prediction.x(), 1e-6);
  EXPECT_GT(cov(m, 0, 0), 1e3);
  EXPECT_LT(std::sqrt(cov(m, 1, 1)), 0.01);
}

TEST(ScanToMap, OneWallIsDegenerateInTwoDirections) {
  // A single wall at y = 0.4125 seen along a stretch: only y is fixed (the yaw of a straight line
  // is, too, but the returns cover it only over +-0.5 m).
  const std::vector<Box> one{{-3, c(16), 3, c(16)}};
  const mapping::OccupancyGridMap map = map_of(one);
  const Pose2 truth(0.0, 0.0, 0.0);
  std::vector<Vec2> pts;
  for (double x = -0.5; x <= 0.5; x += 0.02) pts.push_back({x, c(16)});
  const std::vector<double> sig(pts.size(), 0.01);
  ScanToMap s2m(bare_robot(), config(), kCell);
  const Pose2 prediction(0.03, -0.02, 0.0);
  const estimation::Covariance3 p{0.0025, 0, 0, 0, 0.0025, 0, 0, 0, 0.0027};
  const ScanMatch m = s2m.match(pts, sig, prediction, p, map);
  ASSERT_EQ(m.verdict, ScanMatch::Verdict::Accepted);
  EXPECT_GE(m.constrained, 1);
  EXPECT_NEAR(m.pose.y(), 0.0, 0.5 * kCell);
  EXPECT_GT(cov(m, 0, 0), 1e3);  // along the wall: nothing known
}

TEST(ScanToMap, RejectsWhatTheMapDoesNotSupport) {
  const mapping::OccupancyGridMap map = map_of(kRoom);
  ScanToMap s2m(bare_robot(), config(), kCell);
  const estimation::Covariance3 p{0.0025, 0, 0, 0, 0.0025, 0, 0, 0, 0.0027};
  // Too few returns.
  std::vector<Vec2> few{{1, 0}, {0, 1}, {-1, 0}};
  EXPECT_EQ(s2m.match(few, std::vector<double>(3, 0.01), Pose2(1, 0.8, 0), p, map).verdict,
            ScanMatch::Verdict::FewReturns);
  // Returns far from every wall (a scan of another place).
  std::vector<Vec2> far;
  for (int k = 0; k < 40; ++k) far.push_back(Vec2::from_angle(k * kTwoPi / 40) * 0.3);
  EXPECT_EQ(s2m.match(far, std::vector<double>(40, 0.01), Pose2(1, 0.8, 0), p, map).verdict,
            ScanMatch::Verdict::NoMap);
  // A prediction confident enough (1 mm, 0.05 deg) that a 6 cm match is an outlier.
  const Pose2 truth(0.7, 0.55, 0.3);
  const std::vector<Vec2> pts = returns(kRoom, truth, 4.0);
  const estimation::Covariance3 tight{1e-6, 0, 0, 0, 1e-6, 0, 0, 0, 1e-6};
  EXPECT_EQ(s2m.match(pts, std::vector<double>(pts.size(), 0.01),
                      Pose2(truth.x() + 0.06, truth.y(), truth.yaw), tight, map)
                .verdict,
            ScanMatch::Verdict::Gated);
}

// An estimator that reports what it is told and records the pose updates it is given.
class RecordingEstimator final : public estimation::Estimator {
 public:
  Pose2 p;
  std::vector<Pose2> measured;
  std::vector<estimation::Covariance3> covariances;
  void reset(const Pose2&, const std::array<double, 2>&) override {}
  void predict(const estimation::MotionInput&) override {}
  void update_heading(const estimation::HeadingReading&) override {}
  bool update_pose(const Pose2& z, const estimation::Covariance3& c) override {
    measured.push_back(z);
    covariances.push_back(c);
    return true;
  }
  double end_segment() override { return 0.0; }
  Pose2 pose() const override { return p; }
  std::optional<estimation::Covariance3> covariance() const override {
    return estimation::Covariance3{0.0025, 0, 0, 0, 0.0025, 0, 0, 0, 0.0027};
  }
  const char* kind() const override { return "recording"; }
};

TEST(ScanToMap, StepGathersAMovingWindowInTheOdometryFrameAndCorrectsTheEstimate) {
  // The 3 m square room of the fixture, the thesis's six exact lasers (2 m). The map's frame is
  // the world's shifted by half a cell, so that the walls (x, y = 0 and 3 m) run through cell
  // centres. The estimate is the truth moved rigidly (E o truth: rotated 1.7 deg about the start
  // and shifted 4 cm, -3 cm), so its step-to-step motion is the true motion.
  testing::Room room;
  const Vec2 half(0.5 * kCell, 0.5 * kCell);
  std::vector<Vec2> walls;
  wall(walls, half, Vec2(3, 0) + half);
  wall(walls, Vec2(0, 3) + half, Vec2(3, 3) + half);
  wall(walls, half, Vec2(0, 3) + half);
  wall(walls, Vec2(3, 0) + half, Vec2(3, 3) + half);
  mapping::OccupancyGridConfig g;
  g.cell_m = kCell;
  mapping::OccupancyGridMap map(room.desc, g);
  map.assign_obstacle_points(walls);

  const Vec2 c = room.pose.position + half;
  const double theta = 0.03;
  const Pose2 E(c - c.rotated(theta) + Vec2(0.04, -0.03), theta);
  const auto truth_map = [&] { return Pose2(room.pose.position + half, room.pose.yaw); };

  estimation::ScanToMapConfig cfg = config();
  cfg.window_s = 1.0;
  ScanToMap s2m(room.desc, cfg, kCell);
  RecordingEstimator est;
  const double dt = 0.01;
  // Forward 0.14 m/s while turning 0.5 rad/s: the window's returns are taken from poses up to
  // 14 cm and 29 deg apart.
  for (int k = 0; k <= 100; ++k) {
    if (k > 0) room.move({3.0, 5.0}, dt);
    room.sense(k * dt);
    est.p = E.compose(truth_map());
    s2m.step(room.frame, est, map);
  }
  ASSERT_EQ(est.measured.size(), 1u);  // one window, closed at 1.0 s
  EXPECT_EQ(s2m.stats().windows, 1);
  EXPECT_EQ(s2m.stats().accepted, 1);
  const Pose2 truth = truth_map();
  EXPECT_LT((est.measured[0].position - truth.position).norm(), 0.01);
  EXPECT_LT(std::abs(wrap_angle(est.measured[0].yaw - truth.yaw)), deg2rad(0.5));
  // The estimate was almost 5 cm off; the match says so.
  EXPECT_GT((est.p.position - truth.position).norm(), 0.045);
  // Six exact lasers, one reading each per 10 ms step, those under 2 m: hundreds of returns.
  EXPECT_GT(s2m.stats().returns, 300);
  EXPECT_LE(s2m.stats().returns, 6 * 101);
}

}  // namespace
}  // namespace swarmmap::agent
