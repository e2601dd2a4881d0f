#include "slam/scan_matcher.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

namespace swarmmap::slam {
namespace {

// The scan's returns rotated by one candidate yaw, in fine cells relative to the grid origin
// (before the candidate translation).
struct RotatedScan {
  double yaw = 0;
  std::vector<int> cx, cy;
};

// The rotated scans live in a per-thread scratch buffer that keeps its capacity, so a search
// allocates nothing once the buffer has grown to the largest window.
const std::vector<RotatedScan>& rotations(const LikelihoodGrid& grid, std::span<const Vec2> points,
                                          const Pose2& prediction, const SearchWindow& window,
                                          double* step_out, int* n_out) {
  thread_local std::vector<RotatedScan> out;
  double max_r = 0;
  for (const Vec2& p : points) max_r = std::max(max_r, p.norm());
  const double step = window.angular_step_rad > 0
                          ? window.angular_step_rad
                          : angular_step(grid.resolution_m(), std::max(max_r, grid.resolution_m()));
  const int n = static_cast<int>(std::ceil(window.angular_rad / step));
  if (out.size() < static_cast<std::size_t>(2 * n + 1))
    out.resize(static_cast<std::size_t>(2 * n + 1));
  const double inv = 1.0 / grid.resolution_m();
  for (int k = -n; k <= n; ++k) {
    RotatedScan& r = out[static_cast<std::size_t>(k + n)];
    r.yaw = prediction.yaw + k * step;
    const Pose2 t(prediction.position, r.yaw);
    r.cx.resize(points.size());
    r.cy.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec2 w = t.transform(points[i]) - grid.origin();
      r.cx[i] = static_cast<int>(std::floor(w.x * inv));
      r.cy[i] = static_cast<int>(std::floor(w.y * inv));
    }
  }
  *step_out = step;
  *n_out = n;
  return out;
}

long sum_fine(const Grid<Likelihood>& g, const RotatedScan& r, int dx, int dy) {
  const unsigned w = static_cast<unsigned>(g.width()), h = static_cast<unsigned>(g.height());
  const Likelihood* d = g.data();
  long s = 0;
  for (std::size_t i = 0; i < r.cx.size(); ++i) {
    const unsigned x = static_cast<unsigned>(r.cx[i] + dx), y = static_cast<unsigned>(r.cy[i] + dy);
    if (x < w && y < h) s += d[static_cast<std::size_t>(y) * w + x];
  }
  return s;
}

long sum_level(const PrecomputedGrids& g, int level, const RotatedScan& r, int dx, int dy) {
  const Likelihood* d = g.level_data(level);
  const unsigned w = static_cast<unsigned>(g.stride()), h = static_cast<unsigned>(g.rows());
  const int ox = dx + g.pad(), oy = dy + g.pad();
  long s = 0;
  for (std::size_t i = 0; i < r.cx.size(); ++i) {
    const unsigned x = static_cast<unsigned>(r.cx[i] + ox), y = static_cast<unsigned>(r.cy[i] + oy);
    if (x < w && y < h) s += d[static_cast<std::size_t>(y) * w + x];
  }
  return s;
}

}  // namespace

double angular_step(double resolution_m, double max_range_m) {
  const double c = 1.0 - (resolution_m * resolution_m) / (2.0 * max_range_m * max_range_m);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

double score_at(const LikelihoodGrid& grid, std::span<const Vec2> points, const Pose2& pose) {
  if (points.empty()) return 0;
  const SearchWindow none{0, 0, 1};
  double step = 0;
  int n = 0;
  const auto& rot = rotations(grid, points, pose, none, &step, &n);
  return sum_fine(grid.cells(), rot[0], 0, 0) / (kLikelihoodScale * points.size());
}

MatchResult match_correlative(const LikelihoodGrid& grid, std::span<const Vec2> points,
                              const Pose2& prediction, const SearchWindow& window) {
  MatchResult best{prediction, 0, false};
  if (points.empty() || grid.empty()) return best;
  double step = 0;
  int n = 0;
  const auto& rot = rotations(grid, points, prediction, window, &step, &n);
  const int wl = static_cast<int>(std::ceil(window.linear_m / grid.resolution_m()));
  long best_sum = -1;
  double best_cost = 0;
  for (int k = 0; k <= 2 * n; ++k)
    for (int dy = -wl; dy <= wl; ++dy)
      for (int dx = -wl; dx <= wl; ++dx) {
        const RotatedScan& r = rot[static_cast<std::size_t>(k)];
        const long s = sum_fine(grid.cells(), r, dx, dy);
        // Ties go to the candidate nearest the prediction (Olson's prior, in its simplest form).
        const double cost = std::hypot(dx, dy) + std::abs(r.yaw - prediction.yaw) / step;
        if (s > best_sum || (s == best_sum && cost < best_cost)) {
          best_sum = s;
          best_cost = cost;
          best.pose = Pose2(prediction.position + Vec2(dx, dy) * grid.resolution_m(), r.yaw);
        }
      }
  best.score = best_sum / (kLikelihoodScale * points.size());
  best.found = true;
  return best;
}

MatchResult match_branch_and_bound(const PrecomputedGrids& grids, std::span<const Vec2> points,
                                   const Pose2& prediction, const SearchWindow& window,
                                   double min_score) {
  MatchResult best{prediction, 0, false};
  const LikelihoodGrid& grid = *grids.fine();
  if (points.empty() || grid.empty()) return best;
  double step = 0;
  int n = 0;
  const auto& rot = rotations(grid, points, prediction, window, &step, &n);
  const int wl = static_cast<int>(std::ceil(window.linear_m / grid.resolution_m()));
  const int top = grids.levels() - 1;
  struct Candidate {
    int r, dx, dy;
    long sum;
  };
  long best_sum = static_cast<long>(std::ceil(min_score * kLikelihoodScale * points.size())) - 1;
  int best_r = -1, best_dx = 0, best_dy = 0;

  // Depth-first, best child first; a node is cut when its bound cannot beat the best leaf.
  auto search = [&](auto&& self, Candidate* cands, std::size_t count, int level) -> void {
    std::sort(cands, cands + count,
              [](const Candidate& a, const Candidate& b) { return a.sum > b.sum; });
    for (std::size_t ci = 0; ci < count; ++ci) {
      const Candidate& c = cands[ci];
      if (c.sum <= best_sum) return;
      if (level == 0) {
        best_sum = c.sum;
        best_r = c.r;
        best_dx = c.dx;
        best_dy = c.dy;
        continue;
      }
      const int half = 1 << (level - 1);
      std::array<Candidate, 4> kids{};
      std::size_t nk = 0;
      for (int oy : {0, half})
        for (int ox : {0, half}) {
          const int dx = c.dx + ox, dy = c.dy + oy;
          if (dx > wl || dy > wl) continue;
          kids[nk++] = {c.r, dx, dy,
                        sum_level(grids, level - 1, rot[static_cast<std::size_t>(c.r)], dx, dy)};
        }
      self(self, kids.data(), nk, level - 1);
    }
  };
  thread_local std::vector<Candidate> roots;
  roots.clear();
  const int width = 1 << top;
  for (int r = 0; r <= 2 * n; ++r)
    for (int dy = -wl; dy <= wl; dy += width)
      for (int dx = -wl; dx <= wl; dx += width)
        roots.push_back(
            {r, dx, dy, sum_level(grids, top, rot[static_cast<std::size_t>(r)], dx, dy)});
  // Roots whose bound is below min_score can hold no answer: drop them before sorting.
  const auto keep = std::partition(roots.begin(), roots.end(),
                                   [&](const Candidate& c) { return c.sum > best_sum; });
  search(search, roots.data(), static_cast<std::size_t>(keep - roots.begin()), top);
  if (best_r < 0) return best;
  best.pose = Pose2(prediction.position + Vec2(best_dx, best_dy) * grid.resolution_m(),
                    rot[static_cast<std::size_t>(best_r)].yaw);
  best.score = best_sum / (kLikelihoodScale * points.size());
  best.found = true;
  return best;
}

namespace {
double interpolated_cost(const LikelihoodGrid& grid, std::span<const Vec2> points, const Pose2& t) {
  double c = 0;
  for (const Vec2& p : points) {
    const double r = 1.0 - grid.interpolate(t.transform(p));
    c += r * r;
  }
  return c;
}
}  // namespace

RefineResult refine(const LikelihoodGrid& grid, std::span<const Vec2> points, const Pose2& start,
                    int max_iterations) {
  RefineResult out{start, 0, 0};
  if (points.empty() || grid.empty()) return out;
  Pose2 pose = start;
  double cost = interpolated_cost(grid, points, pose);
  double lambda = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    for (const Vec2& p : points) {
      Vec2 grad;
      const double m = grid.interpolate(pose.transform(p), &grad);
      const double r = 1.0 - m;
      // d(T p)/d(x, y, yaw) = [1 0 -s px - c py; 0 1 c px - s py]
      Eigen::Vector3d J(-grad.x, -grad.y,
                        -(grad.x * (-s * p.x - c * p.y) + grad.y * (c * p.x - s * p.y)));
      H += J * J.transpose();
      g += J * r;
    }
    Eigen::Matrix3d A = H;
    A.diagonal() += lambda * H.diagonal() + Eigen::Vector3d::Constant(1e-9);
    const Eigen::Vector3d delta = A.ldlt().solve(-g);
    const Pose2 trial(pose.position + Vec2(delta(0), delta(1)), wrap_angle(pose.yaw + delta(2)));
    const double trial_cost = interpolated_cost(grid, points, trial);
    out.iterations = it + 1;
    if (trial_cost < cost) {
      const bool small =
          std::abs(delta(0)) + std::abs(delta(1)) < 1e-4 && std::abs(delta(2)) < 1e-5;
      pose = trial;
      cost = trial_cost;
      lambda = std::max(1e-6, lambda * 0.3);
      if (small) break;
    } else {
      lambda *= 10;
      if (lambda > 1e4) break;
    }
  }
  out.pose = pose;
  double sum = 0;
  for (const Vec2& p : points) sum += grid.interpolate(pose.transform(p));
  out.score = sum / static_cast<double>(points.size());
  return out;
}

}  // namespace swarmmap::slam
