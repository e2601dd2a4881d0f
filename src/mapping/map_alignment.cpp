#include "mapping/map_alignment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "core/angle.hpp"
#include "core/error.hpp"

namespace swarmmap::mapping {

namespace {

int floor_int(double v) {
  return static_cast<int>(std::floor(v));
}

}  // namespace

CellBox known_box(const OccupancyGrid& g) {
  const CellBox& w = g.window();
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1;
  for (int y = w.y0; y < w.y1; ++y)
    for (int x = w.x0; x < w.x1; ++x)
      if (g.state(x, y) != CellState::Unknown) {
        x0 = std::min(x0, x), y0 = std::min(y0, y);
        x1 = std::max(x1, x + 1), y1 = std::max(y1, y + 1);
      }
  if (x0 > x1) return {};
  return {x0, y0, x1, y1};
}

MapAlignment agreement(const OccupancyGrid& a, const OccupancyGrid& b, const Pose2& b_to_a) {
  MapAlignment r;
  r.b_to_a = b_to_a;
  const CellBox box = known_box(b);
  const double c = b.cell_m();
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const CellState sb = b.state(x, y);
      if (sb == CellState::Unknown) continue;
      const Vec2 p = b_to_a.transform({(x + 0.5) * c, (y + 0.5) * c});
      const CellState sa = a.state(a.cell_index(p.x), a.cell_index(p.y));
      if (sa == CellState::Unknown) continue;
      if (sa == sb) {
        ++r.agree;
        r.occupied_agree += sa == CellState::Occupied;
      } else {
        ++r.disagree;
      }
    }
  r.overlap_cells = r.agree + r.disagree;
  r.omega = r.overlap_cells > 0 ? static_cast<double>(r.agree) / r.overlap_cells : 0.0;
  const std::int64_t occ = r.occupied_agree + r.disagree;
  r.omega_occupied = occ > 0 ? static_cast<double>(r.occupied_agree) / occ : 0.0;
  return r;
}

MapAligner::MapAligner(MapAlignmentConfig config) : cfg_(config) {
  const auto& c = cfg_;
  if (!(c.sigma_m > 0) || !std::isfinite(c.sigma_m))
    throw Error("map alignment: sigma_m must be > 0");
  if (!(c.free_penalty >= 0) || !std::isfinite(c.free_penalty))
    throw Error("map alignment: free_penalty must be >= 0");
  if (!(c.rotation_step_cells > 0) || !std::isfinite(c.rotation_step_cells))
    throw Error("map alignment: rotation_step_cells must be > 0");
  if (!std::isfinite(c.rotation_guess_rad) || !(c.max_rotation_rad >= 0) ||
      !std::isfinite(c.max_rotation_rad))
    throw Error("map alignment: rotation_guess_rad must be finite, max_rotation_rad >= 0");
  if (c.point_stride_cells < 1 || c.point_stride_cells > 8)
    throw Error("map alignment: point_stride_cells must be in [1, 8]");
  if (c.levels < 0 || c.levels > 10) throw Error("map alignment: levels must be in [0, 10]");
  if (!(c.min_omega > 0 && c.min_omega <= 1))
    throw Error("map alignment: min_omega must be in (0, 1]");
  if (c.candidates < 1 || c.candidates > 64)
    throw Error("map alignment: candidates must be in [1, 64]");
  if (!(c.distinct_m >= 0) || !(c.distinct_rad >= 0))
    throw Error("map alignment: distinct_m and distinct_rad must be >= 0");
  if (c.min_overlap_cells < 1 || c.min_occupied_agreement < 0)
    throw Error("map alignment: min_overlap_cells must be >= 1, min_occupied_agreement >= 0");
  leaves_.reserve(static_cast<std::size_t>(c.candidates));
}

void MapAligner::build_tables(const OccupancyGrid& a, const CellBox& a_box) {
  const int pad = 1 << cfg_.levels;
  tab_x0_ = a_box.x0 - pad;
  tab_y0_ = a_box.y0 - pad;
  tab_w_ = a_box.x1 - a_box.x0 + pad;
  tab_h_ = a_box.y1 - a_box.y0 + pad;
  const std::size_t n = static_cast<std::size_t>(tab_w_) * tab_h_;
  tables_.resize(static_cast<std::size_t>(cfg_.levels) + 1);
  for (auto& t : tables_) t.assign(n, 0.0f);
  // Level 0: the likelihood field of A's occupied cells, cut at 3 sigma, less the penalty on
  // A's free cells.
  std::vector<float>& t0 = tables_[0];
  const double c = cell_m_;
  const int rad = static_cast<int>(std::ceil(3.0 * cfg_.sigma_m / c));
  const int kw = 2 * rad + 1;
  std::vector<float> kernel(static_cast<std::size_t>(kw) * kw);
  for (int dy = -rad; dy <= rad; ++dy)
    for (int dx = -rad; dx <= rad; ++dx) {
      const double d2 = (dx * dx + dy * dy) * c * c;
      kernel[static_cast<std::size_t>(dy + rad) * kw + (dx + rad)] =
          static_cast<float>(std::exp(-d2 / (2 * cfg_.sigma_m * cfg_.sigma_m)));
    }
  for (int y = a_box.y0; y < a_box.y1; ++y)
    for (int x = a_box.x0; x < a_box.x1; ++x) {
      if (a.state(x, y) != CellState::Occupied) continue;
      for (int dy = -rad; dy <= rad; ++dy) {
        const int ty = y + dy - tab_y0_;
        if (ty < 0 || ty >= tab_h_) continue;
        for (int dx = -rad; dx <= rad; ++dx) {
          const int tx = x + dx - tab_x0_;
          if (tx < 0 || tx >= tab_w_) continue;
          float& v = t0[static_cast<std::size_t>(ty) * tab_w_ + tx];
          v = std::max(v, kernel[static_cast<std::size_t>(dy + rad) * kw + (dx + rad)]);
        }
      }
    }
  const float pen = static_cast<float>(cfg_.free_penalty);
  for (int y = a_box.y0; y < a_box.y1; ++y)
    for (int x = a_box.x0; x < a_box.x1; ++x)
      if (a.state(x, y) == CellState::Free)
        t0[static_cast<std::size_t>(y - tab_y0_) * tab_w_ + (x - tab_x0_)] -= pen;
  // Level k: the max of level k-1 over a 2 x 2 block of its 2^(k-1) squares (outside: 0).
  for (int k = 1; k <= cfg_.levels; ++k) {
    const std::vector<float>& lo = tables_[k - 1];
    std::vector<float>& hi = tables_[k];
    const int h = 1 << (k - 1);
    auto at = [&](int x, int y) {
      return (x < tab_w_ && y < tab_h_) ? lo[static_cast<std::size_t>(y) * tab_w_ + x] : 0.0f;
    };
    for (int y = 0; y < tab_h_; ++y)
      for (int x = 0; x < tab_w_; ++x)
        hi[static_cast<std::size_t>(y) * tab_w_ + x] =
            std::max(std::max(at(x, y), at(x + h, y)), std::max(at(x, y + h), at(x + h, y + h)));
  }
}

void MapAligner::rotate_points(double theta) {
  const double cs = std::cos(theta), sn = std::sin(theta);
  rot_min_x_ = rot_min_y_ = std::numeric_limits<int>::max();
  rot_max_x_ = rot_max_y_ = std::numeric_limits<int>::min();
  for (std::size_t i = 0; i < px_.size(); ++i) {
    const int x = floor_int(cs * px_[i] - sn * py_[i]);
    const int y = floor_int(sn * px_[i] + cs * py_[i]);
    rx_[i] = x;
    ry_[i] = y;
    rot_min_x_ = std::min(rot_min_x_, x), rot_max_x_ = std::max(rot_max_x_, x);
    rot_min_y_ = std::min(rot_min_y_, y), rot_max_y_ = std::max(rot_max_y_, y);
  }
}

float MapAligner::score_level(int level, int tx, int ty) const {
  // The hot loop: flat arrays, one unsigned compare per axis, no allocation.
  const float* t = tables_[static_cast<std::size_t>(level)].data();
  const int ox = tx - tab_x0_, oy = ty - tab_y0_;
  const auto w = static_cast<unsigned>(tab_w_), h = static_cast<unsigned>(tab_h_);
  const int* xs = rx_.data();
  const int* ys = ry_.data();
  const std::size_t n = rx_.size();
  float s = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    const auto ux = static_cast<unsigned>(xs[i] + ox), uy = static_cast<unsigned>(ys[i] + oy);
    if (ux < w && uy < h) s += t[static_cast<std::size_t>(uy) * w + ux];
  }
  return s;
}

double MapAligner::score_continuous(double theta, double tx_cells, double ty_cells) const {
  const double cs = std::cos(theta), sn = std::sin(theta);
  const float* t = tables_[0].data();
  auto at = [&](int x, int y) -> double {
    return (x >= 0 && y >= 0 && x < tab_w_ && y < tab_h_)
               ? t[static_cast<std::size_t>(y) * tab_w_ + x]
               : 0.0;
  };
  double s = 0.0;
  for (std::size_t i = 0; i < px_.size(); ++i) {
    // Table cells' values stand at their centres: interpolate between the four around u.
    const double ux = cs * px_[i] - sn * py_[i] + tx_cells - tab_x0_ - 0.5;
    const double uy = sn * px_[i] + cs * py_[i] + ty_cells - tab_y0_ - 0.5;
    const int x0 = floor_int(ux), y0 = floor_int(uy);
    const double fx = ux - x0, fy = uy - y0;
    s += (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
  }
  return s;
}

MapAlignment MapAligner::align(const OccupancyGrid& a, const OccupancyGrid& b) {
  if (a.cell_m() != b.cell_m())
    throw Error("map alignment: the grids' cell sizes differ (" + std::to_string(a.cell_m()) +
                " and " + std::to_string(b.cell_m()) + " m)");
  cell_m_ = a.cell_m();
  MapAlignment result;
  const CellBox a_box = known_box(a), b_box = known_box(b);
  // B's occupied cells, as cell-unit offsets of their centres from their centroid (rotating
  // about the centroid keeps the farthest cell, which sets the rotation step, near).
  px_.clear();
  py_.clear();
  // One point per point_stride_cells square holding occupied cells: their centroid.
  double cx = 0, cy = 0;
  const int st = cfg_.point_stride_cells;
  for (int by = b_box.y0; by < b_box.y1; by += st)
    for (int bx = b_box.x0; bx < b_box.x1; bx += st) {
      double sx = 0, sy = 0;
      int n = 0;
      for (int y = by; y < std::min(by + st, b_box.y1); ++y)
        for (int x = bx; x < std::min(bx + st, b_box.x1); ++x)
          if (b.state(x, y) == CellState::Occupied) sx += x + 0.5, sy += y + 0.5, ++n;
      if (n == 0) continue;
      px_.push_back(sx / n);
      py_.push_back(sy / n);
      cx += sx / n;
      cy += sy / n;
    }
  result.b_occupied_cells = static_cast<std::int64_t>(px_.size());
  bool a_has_occupied = false;
  for (int y = a_box.y0; y < a_box.y1 && !a_has_occupied; ++y)
    for (int x = a_box.x0; x < a_box.x1; ++x)
      if (a.state(x, y) == CellState::Occupied) {
        a_has_occupied = true;
        break;
      }
  if (px_.empty() || !a_has_occupied) {
    result.reason = px_.empty() ? "grid B has no occupied cell" : "grid A has no occupied cell";
    return result;
  }
  cx /= static_cast<double>(px_.size());
  cy /= static_cast<double>(px_.size());
  double r_max = 1.0;
  for (std::size_t i = 0; i < px_.size(); ++i) {
    px_[i] -= cx;
    py_[i] -= cy;
    r_max = std::max(r_max, std::hypot(px_[i], py_[i]));
  }
  rx_.resize(px_.size());
  ry_.resize(px_.size());
  build_tables(a, a_box);

  // The rotations: steps moving the farthest cell by rotation_step_cells.
  const double step = cfg_.rotation_step_cells / r_max;
  int n_rot;
  double first, delta;
  if (cfg_.max_rotation_rad >= kPi) {
    n_rot = std::max(1, static_cast<int>(std::ceil(2 * kPi / step)));
    delta = 2 * kPi / n_rot;
    first = cfg_.rotation_guess_rad;
  } else {
    const int half = static_cast<int>(std::ceil(cfg_.max_rotation_rad / step));
    n_rot = 2 * half + 1;
    delta = half > 0 ? cfg_.max_rotation_rad / half : step;
    first = cfg_.rotation_guess_rad - half * delta;
  }
  result.rotations = n_rot;

  const int top = cfg_.levels;
  const int block = 1 << top;
  // Every rotation's top-level candidates, best first over all rotations: the first descents
  // find good transforms early, so the bound cuts most of the rest (Hess et al. 2016,
  // with the rotations pooled).
  top_.clear();
  for (int r = 0; r < n_rot; ++r) {
    rotate_points(first + r * delta);
    // Translations that bring at least one of B's cells onto A's known box.
    const int lo_x = a_box.x0 - rot_max_x_, hi_x = a_box.x1 - 1 - rot_min_x_;
    const int lo_y = a_box.y0 - rot_max_y_, hi_y = a_box.y1 - 1 - rot_min_y_;
    for (int ty = lo_y - (block - 1); ty <= hi_y; ty += block)
      for (int tx = lo_x - (block - 1); tx <= hi_x; tx += block)
        top_.push_back({r, tx, ty, score_level(top, tx, ty)});
  }
  std::int64_t nodes = static_cast<std::int64_t>(top_.size());
  std::sort(top_.begin(), top_.end(),
            [](const Candidate& p, const Candidate& q) { return p.score > q.score; });

  // The best `candidates` leaves that are distinct (apart by more than distinct_m or
  // distinct_rad): the highest score is not always the right transform (a big overlap of
  // partly wrong walls can outscore a small right one), so the leaves go on to Birk & Carpin's
  // test and the best omega wins.
  const int k_max = cfg_.candidates;
  leaves_.clear();
  const double distinct_cells = cfg_.distinct_m / cell_m_;
  auto bound = [&]() {
    return static_cast<int>(leaves_.size()) < k_max ? 0.0f : leaves_.back().score;
  };
  auto offer = [&](const Candidate& c) {
    for (std::size_t i = 0; i < leaves_.size(); ++i) {
      int dr = std::abs(leaves_[i].rot - c.rot);
      dr = std::min(dr, n_rot - dr);
      if (dr * delta <= cfg_.distinct_rad &&
          std::hypot(leaves_[i].tx - c.tx, leaves_[i].ty - c.ty) <= distinct_cells) {
        if (c.score > leaves_[i].score) leaves_[i] = c;  // the same transform, better placed
        std::sort(leaves_.begin(), leaves_.end(),
                  [](const Candidate& p, const Candidate& q) { return p.score > q.score; });
        return;
      }
    }
    if (static_cast<int>(leaves_.size()) == k_max) leaves_.pop_back();
    leaves_.push_back(c);
    std::sort(leaves_.begin(), leaves_.end(),
              [](const Candidate& p, const Candidate& q) { return p.score > q.score; });
  };
  // Depth-first branch and bound below one top-level candidate (after Hess et al. 2016).
  auto descend = [&](auto&& self, int level, const Candidate& c) -> void {
    if (level == 0) {
      if (c.score > bound()) offer(c);
      return;
    }
    const int h = 1 << (level - 1);
    std::array<Candidate, 4> kids{{{c.rot, c.tx, c.ty, 0.0f},
                                   {c.rot, c.tx + h, c.ty, 0.0f},
                                   {c.rot, c.tx, c.ty + h, 0.0f},
                                   {c.rot, c.tx + h, c.ty + h, 0.0f}}};
    for (Candidate& k : kids) k.score = score_level(level - 1, k.tx, k.ty);
    nodes += 4;
    std::sort(kids.begin(), kids.end(),
              [](const Candidate& p, const Candidate& q) { return p.score > q.score; });
    for (const Candidate& k : kids) {
      if (k.score <= bound()) break;
      self(self, level - 1, k);
    }
  };
  int rotated = -1;
  for (const Candidate& c : top_) {
    if (c.score <= bound()) break;
    if (c.rot != rotated) rotate_points(first + c.rot * delta), rotated = c.rot;
    descend(descend, top, c);
  }
  result.nodes = nodes;
  if (leaves_.empty()) {
    result.reason = "no transform scores above zero (no overlap of walls)";
    return result;
  }

  MapAlignment chosen;
  bool chosen_passes = false;
  std::vector<MapAlignment> passing;  // refined leaves that would be accepted on their own
  for (const Candidate& leaf : leaves_) {
    // Refinement below a cell and a rotation step: pattern search on the interpolated table.
    double th = first + leaf.rot * delta, tx = leaf.tx, ty = leaf.ty;
    double s = score_continuous(th, tx, ty);
    double dt = 0.5, dth = delta / 2;
    for (int it = 0; it < 400 && dt > 0.01; ++it) {
      const double moves[6][3] = {{dt, 0, 0},  {-dt, 0, 0}, {0, dt, 0},
                                  {0, -dt, 0}, {0, 0, dth}, {0, 0, -dth}};
      int pick = -1;
      double pick_s = s;
      for (int m = 0; m < 6; ++m) {
        const double v = score_continuous(th + moves[m][2], tx + moves[m][0], ty + moves[m][1]);
        if (v > pick_s) pick_s = v, pick = m;
      }
      if (pick < 0) {
        dt /= 2;
        dth /= 2;
        continue;
      }
      tx += moves[pick][0];
      ty += moves[pick][1];
      th += moves[pick][2];
      s = pick_s;
    }
    // p_a = R (p_b / c - centroid) + t in cells; in metres the position is c (t - R centroid).
    const double cs = std::cos(th), sn = std::sin(th);
    const Vec2 pos{cell_m_ * (tx - (cs * cx - sn * cy)), cell_m_ * (ty - (sn * cx + cs * cy))};
    MapAlignment m = agreement(a, b, Pose2(pos, wrap_angle(th)));
    m.score = s;
    const bool passes = m.overlap_cells >= cfg_.min_overlap_cells &&
                        m.occupied_agree >= cfg_.min_occupied_agreement;
    if (passes && m.omega >= cfg_.min_omega) passing.push_back(m);
    // Among leaves with enough overlap the best omega; with none, the best score (the first).
    if (&leaf == &leaves_.front() || (passes && (!chosen_passes || m.omega > chosen.omega))) {
      chosen = m;
      chosen_passes = passes;
    }
  }
  chosen.b_occupied_cells = result.b_occupied_cells;
  chosen.rotations = result.rotations;
  chosen.nodes = result.nodes;
  chosen.candidates = static_cast<int>(leaves_.size());
  if (chosen.overlap_cells < cfg_.min_overlap_cells)
    chosen.reason = "overlap " + std::to_string(chosen.overlap_cells) + " cells < " +
                    std::to_string(cfg_.min_overlap_cells);
  else if (chosen.occupied_agree < cfg_.min_occupied_agreement)
    chosen.reason = "occupied agreement " + std::to_string(chosen.occupied_agree) + " cells < " +
                    std::to_string(cfg_.min_occupied_agreement);
  else if (chosen.omega < cfg_.min_omega)
    chosen.reason =
        "omega " + std::to_string(chosen.omega) + " < " + std::to_string(cfg_.min_omega);
  // Uniqueness: omega says a transform fits, not that it is the only one that does. A second
  // distinct transform that passes as well (a shift along parallel walls, a symmetric room, or
  // two grids of look-alike places) makes the match ambiguous; it is retried as the maps grow.
  for (const MapAlignment& other : passing) {
    const double d = (other.b_to_a.position - chosen.b_to_a.position).norm();
    const double dyaw = std::abs(wrap_angle(other.b_to_a.yaw - chosen.b_to_a.yaw));
    if (d <= cfg_.distinct_m && dyaw <= cfg_.distinct_rad) continue;  // the same transform
    chosen.second_omega = std::max(chosen.second_omega, other.omega);
    if (cfg_.reject_ambiguous && chosen.reason.empty())
      chosen.reason = fmt::format(
          "ambiguous: a second transform {:.2f} m and {:.1f} deg away passes too (omega {:.4f})", d,
          rad2deg(dyaw), other.omega);
  }
  chosen.accepted = chosen.reason.empty();
  return chosen;
}

MapAlignment align_grids(const OccupancyGrid& a, const OccupancyGrid& b,
                         const MapAlignmentConfig& config) {
  return MapAligner(config).align(a, b);
}

}  // namespace swarmmap::mapping
