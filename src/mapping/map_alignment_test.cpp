// Map alignment with unknown relative pose on synthetic grids: a world of oriented boxes (thesis
// map 1's walls and boxes, values from ../shared/thesis/maps.yaml) rasterised into two grids, each
// in its own frame and each holding only part of the world; the aligner recovers B's frame in
// A's frame, and rejects pairs that do not overlap.
#include "mapping/map_alignment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "core/angle.hpp"
#include "core/error.hpp"

namespace swarmmap::mapping {
namespace {

struct Box {
  Vec2 c;
  double yaw, length, thickness;
  bool contains(Vec2 p) const {
    const Vec2 q = (p - c).rotated(-yaw);
    return std::abs(q.x) <= length / 2 && std::abs(q.y) <= thickness / 2;
  }
};

// Thesis map 1: the 5 m arena's four walls (0.1 m), ten walls (0.08 m) and three boxes (0.3 m).
std::vector<Box> map1() {
  std::vector<Box> w = {{{0, 2.55}, 0, 5.2, 0.1},
                        {{0, -2.55}, 0, 5.2, 0.1},
                        {{2.55, 0}, kPi / 2, 5.2, 0.1},
                        {{-2.55, 0}, kPi / 2, 5.2, 0.1}};
  const double walls[10][4] = {{0.58, -1.09, 0, 1},
                               {-2.13, -0.49999, 1.5708, 4},
                               {-1.09, 1.46, 0, 2},
                               {-0.03, -2.32, 0, 1},
                               {-0.130006, 0.49001, 1.5708, 2},
                               {0.33, -0.48, 0, 1},
                               {0.300002, 1.50001, 1.5708, 2},
                               {0.76, 0.46, 0, 1},
                               {-0.91, 2.46, 0, 3.2},
                               {0.65999, 1.5, 1.5708, 2}};
  for (const auto& v : walls) w.push_back({{v[0], v[1]}, v[2], v[3], 0.08});
  const double boxes[3][3] = {{-0.632595, -1.325, 0.523599},
                              {1.38219, -0.0347126, 0.523599},
                              {1.76719, -1.75155, -4.69282e-06}};
  for (const auto& v : boxes) w.push_back({{v[0], v[1]}, v[2], 0.3, 0.3});
  return w;
}

// A grid in a frame placed at `frame` in the world: each cell whose centre lies in the world's
// `region` (and within the arena's outer faces) is Occupied (clamped high) inside a box, else
// Free (clamped low), as a robot's grid is after many readings.
OccupancyGrid raster(const std::vector<Box>& world, const Pose2& frame,
                     const std::function<bool(Vec2)>& region, double extent_m = 6.0,
                     double half_side_m = 2.6) {
  OccupancyGrid g;
  const double c = g.cell_m();
  const int n = static_cast<int>(extent_m / c);
  Grid<std::int16_t> cells(2 * n, 2 * n, 0);
  for (int y = -n; y < n; ++y)
    for (int x = -n; x < n; ++x) {
      const Vec2 p = frame.transform({(x + 0.5) * c, (y + 0.5) * c});
      if (std::abs(p.x) > half_side_m || std::abs(p.y) > half_side_m || !region(p)) continue;
      bool occ = false;
      for (const Box& b : world) occ = occ || b.contains(p);
      cells(x + n, y + n) = occ ? g.max_log_odds() : g.min_log_odds();
    }
  g.add_log_odds(-n, -n, cells);
  return g;
}

double position_error(const Pose2& a, const Pose2& b) {
  return (a.position - b.position).norm();
}
double yaw_error_deg(const Pose2& a, const Pose2& b) {
  return std::abs(rad2deg(wrap_angle(a.yaw - b.yaw)));
}

TEST(MapAlignment, AgreementCountsEveryOverlappingKnownCell) {
  // A: 10 x 10 free cells at (0..9, 0..9). B: the same cells one column east in B's frame is
  // A's cell x; 5 of them occupied, and 10 more cells (x = 10) that A does not know.
  OccupancyGrid a, b;
  Grid<std::int16_t> fa(10, 10, a.min_log_odds()), fb(11, 10, b.min_log_odds());
  for (int k = 0; k < 5; ++k) fb(k, 2) = b.max_log_odds();
  a.add_log_odds(0, 0, fa);
  b.add_log_odds(1, 0, fb);  // B's cells (1..11, 0..9)
  const MapAlignment r = agreement(a, b, Pose2(-a.cell_m(), 0.0, 0.0));
  EXPECT_EQ(r.agree, 95);
  EXPECT_EQ(r.disagree, 5);
  EXPECT_EQ(r.overlap_cells, 100);
  EXPECT_EQ(r.occupied_agree, 0);
  EXPECT_DOUBLE_EQ(r.omega, 0.95);
  // Unshifted: B's cells x = 1..9 meet A's (column 0 of A meets nothing, B's x = 10, 11 meet
  // nothing); B's occupied (1..5, 2) all lie over A's free cells.
  const MapAlignment s = agreement(a, b, Pose2(0.0, 0.0, 0.0));
  EXPECT_EQ(s.overlap_cells, 90);
  EXPECT_EQ(s.agree, 85);
  EXPECT_EQ(s.disagree, 5);
}

TEST(MapAlignment, RecoversAKnownTransformBetweenTwoOverlappingPartsOfMap1) {
  const std::vector<Box> w = map1();
  const Pose2 truth(1.3, -0.7, deg2rad(37.0));  // B's frame in A's (= the world's)
  const OccupancyGrid a = raster(w, Pose2(), [](Vec2 p) { return p.x < 0.6; });
  const OccupancyGrid b = raster(w, truth, [](Vec2 p) { return p.x > -0.6; });
  const MapAlignment r = align_grids(a, b);
  std::printf(
      "synthetic map 1: error %.4f m %.3f deg, omega %.4f (occupied %.4f), overlap %lld, rotations "
      "%lld, nodes "
      "%lld, points %lld\n",
      position_error(r.b_to_a, truth), yaw_error_deg(r.b_to_a, truth), r.omega, r.omega_occupied,
      static_cast<long long>(r.overlap_cells), static_cast<long long>(r.rotations),
      static_cast<long long>(r.nodes), static_cast<long long>(r.b_occupied_cells));
  EXPECT_TRUE(r.accepted) << r.reason;
  EXPECT_LE(position_error(r.b_to_a, truth), 0.05);
  EXPECT_LE(yaw_error_deg(r.b_to_a, truth), 2.0);
  // Both parts were rasterised from one world: the cells both know disagree only where the
  // two lattices (37 deg apart) put a wall's edge on different sides of a cell centre.
  EXPECT_GT(r.omega, 0.95);
  EXPECT_GT(r.overlap_cells, 5000);
}

TEST(MapAlignment, RecoversAHalfTurnWithTheRotationSearchedWhole) {
  const std::vector<Box> w = map1();
  const Pose2 truth(-0.4, 0.9, deg2rad(-171.0));
  const OccupancyGrid a = raster(w, Pose2(), [](Vec2 p) { return p.y < 0.8; });
  const OccupancyGrid b = raster(w, truth, [](Vec2 p) { return p.y > -0.8; });
  const MapAlignment r = align_grids(a, b);
  std::printf("synthetic half turn: error %.4f m %.3f deg, omega %.4f (occupied %.4f)\n",
              position_error(r.b_to_a, truth), yaw_error_deg(r.b_to_a, truth), r.omega,
              r.omega_occupied);
  EXPECT_TRUE(r.accepted) << r.reason;
  EXPECT_LE(position_error(r.b_to_a, truth), 0.05);
  EXPECT_LE(yaw_error_deg(r.b_to_a, truth), 2.0);
}

TEST(MapAlignment, RejectsTwoDisjointPartsOfTheWorld) {
  const std::vector<Box> w = map1();
  const Pose2 frame(0.8, 0.2, deg2rad(20.0));
  const OccupancyGrid a = raster(w, Pose2(), [](Vec2 p) { return p.x < -0.4; });
  const OccupancyGrid b = raster(w, frame, [](Vec2 p) { return p.x > 0.4; });
  const MapAlignment r = align_grids(a, b);
  std::printf("disjoint: omega %.4f (occupied %.4f) overlap %lld occupied agree %lld reason '%s'\n",
              r.omega, r.omega_occupied, static_cast<long long>(r.overlap_cells),
              static_cast<long long>(r.occupied_agree), r.reason.c_str());
  EXPECT_FALSE(r.accepted);
  EXPECT_FALSE(r.reason.empty());
}

// A corridor 0.5 m wide whose walls have a 0.3 m doorway every 1 m (door centres at integer x):
// any shift by whole metres, and a half turn about a door or a wall's middle, maps it onto
// itself. Two grids of it overlap by 2 m.
TEST(MapAlignment, SelfSimilarCorridorsAreRejectedAsAmbiguous) {
  std::vector<Box> w;
  for (int k = -4; k < 4; ++k)
    for (const double y : {-0.25, 0.25}) w.push_back({{k + 0.5, y}, 0.0, 0.7, 0.05});
  const Pose2 truth(0.5, 0.1, deg2rad(90));
  const auto near_corridor = [](Vec2 p) { return std::abs(p.y) < 0.6; };
  const OccupancyGrid a = raster(
      w, Pose2(), [&](Vec2 p) { return near_corridor(p) && p.x > -2 && p.x < 1; }, 6.0, 4.0);
  const OccupancyGrid b = raster(
      w, truth, [&](Vec2 p) { return near_corridor(p) && p.x > -1 && p.x < 2; }, 6.0, 4.0);
  const MapAlignment r = align_grids(a, b);
  // The world motion between the found and the true placement of B.
  const Pose2 d = r.b_to_a.compose(truth.inverse());
  const double yaw_deg = rad2deg(std::abs(d.yaw));
  const double shift = d.position.x;
  std::printf(
      "corridor: accepted %d omega %.4f (occupied %.4f) overlap %lld, found minus truth: %.3f m "
      "%.3f m %.1f deg\n",
      r.accepted ? 1 : 0, r.omega, r.omega_occupied, static_cast<long long>(r.overlap_cells),
      d.position.x, d.position.y, yaw_deg);
  // What the aligner found is the truth or one of the corridor's symmetries: a shift by whole
  // metres along it (or a half turn about a door or a wall's middle), never anything else.
  EXPECT_TRUE(yaw_deg < 2.0 || yaw_deg > 178.0) << yaw_deg;
  EXPECT_NEAR(d.position.y, 0.0, 0.05);
  EXPECT_NEAR(shift, std::round(shift), 0.05);
  // The acceptance index cannot tell the symmetries apart: a wrong shift agrees as well as the
  // right one, so the match is rejected as ambiguous rather than merged one period off.
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("ambiguous"), std::string::npos) << r.reason;
  EXPECT_GE(r.second_omega, 0.95);
  // Without the uniqueness test omega alone accepts one of the symmetric placements.
  MapAlignmentConfig lax;
  lax.reject_ambiguous = false;
  const MapAlignment l = align_grids(a, b, lax);
  EXPECT_TRUE(l.accepted) << l.reason;
  EXPECT_GE(l.second_omega, 0.95);
}

TEST(MapAlignment, AReusedAlignerGivesTheSameResultAsAFreshOne) {
  const std::vector<Box> w = map1();
  const Pose2 truth(0.3, 0.2, deg2rad(-12.0));
  const OccupancyGrid a = raster(w, Pose2(), [](Vec2 p) { return p.x < -0.5 && p.y < 0.5; });
  const OccupancyGrid b = raster(w, truth, [](Vec2 p) { return p.x < -0.9 && p.y > -0.5; });
  MapAligner aligner;
  const MapAlignment first = aligner.align(a, b);
  const MapAlignment again = aligner.align(a, b);
  const MapAlignment fresh = align_grids(a, b);
  EXPECT_GT(first.omega, 0.9);
  for (const MapAlignment* r : {&again, &fresh}) {
    EXPECT_EQ(r->accepted, first.accepted);
    EXPECT_EQ(r->omega, first.omega);
    EXPECT_EQ(r->agree, first.agree);
    EXPECT_EQ(r->b_to_a, first.b_to_a);
  }
}

TEST(MapAlignment, AGridWithoutWallsIsRejectedNotAnError) {
  OccupancyGrid a, b;
  a.add_log_odds(0, 0, Grid<std::int16_t>(20, 20, a.min_log_odds()));
  b.add_log_odds(0, 0, Grid<std::int16_t>(20, 20, b.min_log_odds()));
  const MapAlignment r = align_grids(a, b);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.reason, "grid B has no occupied cell");
}

TEST(MapAlignment, BadConfigAndMismatchedCellsAreErrors) {
  MapAlignmentConfig c;
  c.min_omega = 0.0;
  EXPECT_THROW(MapAligner{c}, Error);
  c = {};
  c.sigma_m = -1;
  EXPECT_THROW(MapAligner{c}, Error);
  OccupancyGridConfig coarse;
  coarse.cell_m = 0.05;
  EXPECT_THROW(align_grids(OccupancyGrid{}, OccupancyGrid{coarse}), Error);
}

}  // namespace
}  // namespace swarmmap::mapping
