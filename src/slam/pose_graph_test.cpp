// The pose graph on a synthetic loop: noisy odometry plus loop closures recover the truth far
// better than the odometry alone, and a planted false closure does not bend the map.
#include "slam/pose_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/rng.hpp"

namespace swarmmap::slam {
namespace {

// One 10 m x 6 m rectangle driven twice, a pose every 0.5 m, turning 90 degrees
// at the corners.
std::vector<Pose2> truth_loop() {
  std::vector<Pose2> t;
  Pose2 p(0, 0, 0);
  for (int lap = 0; lap < 2; ++lap)
    for (int side = 0; side < 4; ++side) {
      const int steps = side % 2 == 0 ? 20 : 12;
      for (int k = 0; k < steps; ++k) {
        t.push_back(p);
        p = p.compose(Pose2(0.5, 0, k == steps - 1 ? kPi / 2 : 0));
      }
    }
  return t;
}

double rms_error(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i].position - b[i].position).squared_norm();
  return std::sqrt(s / a.size());
}

struct Loop {
  std::vector<Pose2> truth, odometry;
  PoseGraph graph;
};

Loop build(std::uint64_t seed) {
  Loop L;
  L.truth = truth_loop();
  Rng rng(seed);
  L.odometry.push_back(L.truth[0]);
  L.graph.add_vertex(L.truth[0]);
  for (std::size_t i = 1; i < L.truth.size(); ++i) {
    const Pose2 rel = L.truth[i - 1].inverse().compose(L.truth[i]);
    // Wheel odometry: 2 cm and 0.5 degrees of noise per 0.5 m step.
    const Pose2 noisy(rel.x() + rng.normal(0, 0.02), rel.y() + rng.normal(0, 0.02),
                      rel.yaw + rng.normal(0, deg2rad(0.5)));
    L.odometry.push_back(L.odometry.back().compose(noisy));
    L.graph.add_vertex(L.odometry.back());
    L.graph.add_constraint({static_cast<int>(i - 1), static_cast<int>(i), noisy, 0.02, deg2rad(0.5),
                            ConstraintKind::Odometry, false});
  }
  // Second lap sees the first: accurate closures (1 cm, 0.3 degrees) every second pose.
  const std::size_t lap = L.truth.size() / 2;
  for (std::size_t i = 0; i < lap; i += 2) {
    const Pose2 rel = L.truth[i].inverse().compose(L.truth[i + lap]);
    const Pose2 meas(rel.x() + rng.normal(0, 0.01), rel.y() + rng.normal(0, 0.01),
                     rel.yaw + rng.normal(0, deg2rad(0.3)));
    L.graph.add_constraint({static_cast<int>(i), static_cast<int>(i + lap), meas, 0.01,
                            deg2rad(0.3), ConstraintKind::Loop, true});
  }
  return L;
}

std::vector<Pose2> poses(const PoseGraph& g) {
  std::vector<Pose2> out;
  for (std::size_t i = 0; i < g.vertices(); ++i) out.push_back(g.pose(static_cast<int>(i)));
  return out;
}

TEST(PoseGraph, LoopClosuresBeatOdometryOnANoisyLoop) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Loop L = build(seed);
    const double odo = rms_error(L.odometry, L.truth);
    const OptimizeStats st = L.graph.optimize();
    EXPECT_LT(st.final_cost, st.initial_cost);
    const double opt = rms_error(poses(L.graph), L.truth);
    EXPECT_GT(odo, 0.3) << "seed " << seed;  // the odometry alone drifts by decimetres
    EXPECT_LT(opt, 0.3 * odo) << "seed " << seed;
    EXPECT_LT(opt, 0.15) << "seed " << seed;  // 0.07-0.13 m measured for seeds 1-3
  }
}

TEST(PoseGraph, RobustLossRejectsAPlantedFalseClosure) {
  Loop good = build(7);
  good.graph.optimize();
  const double clean = rms_error(poses(good.graph), good.truth);

  for (const bool robust : {true, false}) {
    Loop L = build(7);
    // A confident closure that claims pose 100 (far corner, second lap) sits 0.3 m in front of
    // pose 5: wrong by about 10 m.
    L.graph.add_constraint(
        {5, 100, Pose2(0.3, 0, 0), 0.01, deg2rad(0.3), ConstraintKind::Loop, robust});
    L.graph.optimize();
    const double err = rms_error(poses(L.graph), L.truth);
    if (robust) {
      EXPECT_LT(err, clean + 0.02) << "a false closure bent the map under the robust loss";
      EXPECT_GT(whitened_error(L.graph.constraints().back(), L.graph.pose(5), L.graph.pose(100)),
                100.0);
    } else {
      EXPECT_GT(err, clean + 0.5) << "without the robust loss the false closure should bend it";
    }
  }
}

// A yaw prior is a unary term: with equal sigmas the heading settles halfway between the
// relative constraint's 0.1 rad and the prior's 0.3 rad; the position stays the constraint's.
TEST(PoseGraph, YawPriorPullsTheHeadingAndNothingElse) {
  PoseGraph g;
  g.add_vertex({});
  g.add_vertex(Pose2(0.9, 0.1, 0.0));
  Constraint c;
  c.from = 0;
  c.to = 1;
  c.relative = Pose2(1.0, 0.0, 0.1);
  c.sigma_xy_m = 0.01;
  c.sigma_yaw_rad = 0.1;
  g.add_constraint(c);
  g.add_yaw_prior({1, 0.3, 0.1});
  g.optimize();
  EXPECT_NEAR(g.pose(1).yaw, 0.2, 1e-6);
  EXPECT_NEAR(g.pose(1).x(), 1.0, 1e-6);
  EXPECT_NEAR(g.pose(1).y(), 0.0, 1e-6);
  EXPECT_NEAR(g.pose(0).yaw, 0.0, 1e-12);  // vertex 0 is fixed
  EXPECT_THROW(g.add_yaw_prior({2, 0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(g.add_yaw_prior({1, 0.0, 0.0}), std::invalid_argument);
}

// A constraint with full information that says nothing along x (a match in a corridor along x)
// leaves x to the other constraint, where the same constraint with sigmas would split it.
TEST(PoseGraph, FullInformationLeavesTheDegenerateAxisToTheOthers) {
  for (const bool full : {false, true}) {
    PoseGraph g;
    g.add_vertex({});
    g.add_vertex(Pose2(0.5, 0.0, 0.0));
    Constraint odo;
    odo.from = 0;
    odo.to = 1;
    odo.relative = Pose2(1.0, 0.0, 0.0);
    odo.sigma_xy_m = 0.01;
    odo.sigma_yaw_rad = 0.01;
    g.add_constraint(odo);
    Constraint match = odo;
    match.relative = Pose2(1.2, 0.05, 0.0);  // 0.2 m off along the corridor, 5 cm across
    if (full) {
      match.full_information = true;
      match.sqrt_information = {1e-3, 0, 0, 0, 100, 0, 0, 0, 100};  // x: 1 km; y: 1 cm; yaw
    }
    g.add_constraint(match);
    g.optimize();
    if (full) {
      EXPECT_NEAR(g.pose(1).x(), 1.0, 1e-4);    // the odometry's
      EXPECT_NEAR(g.pose(1).y(), 0.025, 1e-4);  // halfway: both are 1 cm across
    } else {
      EXPECT_NEAR(g.pose(1).x(), 1.1, 1e-4);  // split
      EXPECT_NEAR(g.pose(1).y(), 0.025, 1e-4);
    }
    EXPECT_NEAR(whitened_error(match, g.pose(0), g.pose(1)),
                full ? 2.5 : std::sqrt(10.0 * 10.0 + 2.5 * 2.5), 1e-2);
  }
}

}  // namespace
}  // namespace swarmmap::slam
