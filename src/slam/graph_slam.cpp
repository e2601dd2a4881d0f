#include "slam/graph_slam.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace swarmmap::slam {

struct GraphSlam::Submap {
  Submap(const Pose2& origin, const SlamOptions& o, int v)
      : origin_local(origin), grid(o.resolution_m, o.return_sigma_m), vertex(v) {}
  Pose2 origin_local;        ///< submap frame in the local frame
  LikelihoodGrid grid;       ///< in the submap frame
  PrecomputedGrids pyramid;  ///< when finished
  int vertex;
  int keyframes = 0;
  bool finished = false;
  Vec2 centre_sum;  ///< sum of member keyframe positions (submap frame)
  std::vector<int> members;
  Vec2 centre() const { return keyframes ? centre_sum / keyframes : Vec2{}; }
};

struct GraphSlam::Node {
  Pose2 local;
  Pose2 odometry;
  int vertex;
  std::vector<Vec2> returns;  ///< robot frame, for loop closure search
  double sigma_yaw_rad;
  bool absolute_yaw = false;  ///< has a yaw prior (a heading-referenced odometry)
};

namespace {

double mean_range(std::span<const Vec2> pts) {
  double s = 0;
  for (const Vec2& p : pts) s += p.norm();
  return pts.empty() ? 1.0 : s / pts.size();
}

// Levels of the pyramid: the coarsest window (2^(L-1) cells) about a quarter of the loop
// window, so a search starts from some tens of translations per yaw.
int pyramid_levels(const SlamOptions& o) {
  const double cells = o.loop_window.linear_m / o.resolution_m;
  int l = 1;
  while ((1 << l) < cells / 2 && l < 8) ++l;
  return l;
}

// The information matrix (x, y, yaw) of a match at `pose`: J^T J / s^2 of the residuals
// 1 - M(T p), s^2 their variance at the optimum (Gauss-Newton's covariance estimate).
Eigen::Matrix3d match_information(const LikelihoodGrid& grid, std::span<const Vec2> pts,
                                  const Pose2& pose) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  double rr = 0;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (const Vec2& p : pts) {
    Vec2 g;
    const double m = grid.interpolate(pose.transform(p), &g);
    const Eigen::Vector3d j(g.x, g.y, g.x * (-s * p.x - c * p.y) + g.y * (c * p.x - s * p.y));
    h += j * j.transpose();
    rr += (1 - m) * (1 - m);
  }
  const double n = static_cast<double>(pts.size());
  const double var = n > 3 ? std::max(rr / (n - 3), 1e-4) : 1.0;
  return h / var;
}

// (H^-1 + F)^-1 with F the floor's covariance (floor_m in x and y, the yaw that moves a return
// at r_mean by floor_m), as (I + H F)^-1 H: defined for a singular H too (a blank corridor).
Eigen::Matrix3d floored_information(const Eigen::Matrix3d& h, double floor_m, double r_mean) {
  if (!(floor_m > 0)) return h;
  const double fyaw = std::atan2(floor_m, r_mean);
  const Eigen::Matrix3d floor =
      Eigen::Vector3d(floor_m * floor_m, floor_m * floor_m, fyaw * fyaw).asDiagonal();
  const Eigen::Matrix3d inf = (Eigen::Matrix3d::Identity() + h * floor).partialPivLu().solve(h);
  return inf.allFinite() ? inf : h;
}

}  // namespace

GraphSlam::GraphSlam(SlamOptions options) : o_(options) {
  if (!(o_.resolution_m > 0) || !(o_.return_sigma_m > 0) || o_.submap_keyframes < 2 ||
      !(o_.keyframe_distance_m > 0) || !(o_.keyframe_angle_rad > 0) ||
      o_.optimize_every_n_nodes < 1 || o_.loop_every_n_nodes < 1)
    throw std::invalid_argument("GraphSlam: options out of range");
}

GraphSlam::~GraphSlam() = default;

Pose2 GraphSlam::global_from_local() const {
  if (nodes_.empty()) return {};
  const Node& n = nodes_.back();
  return graph_.pose(n.vertex).compose(n.local.inverse());
}

Pose2 GraphSlam::add_scan(const Pose2& odometry, std::span<const Vec2> returns,
                          double odometry_yaw_sigma_rad) {
  ++stats_.scans;
  if (!have_last_) first_odometry_yaw_ = odometry.yaw;
  Pose2 local =
      have_last_ ? last_local_.compose(last_odometry_.inverse().compose(odometry)) : Pose2{};
  const double r_mean = mean_range(returns);
  // The yaw that moves the mean return by half a cell: the match's yaw uncertainty.
  const double sigma_yaw = std::atan2(0.5 * o_.resolution_m, r_mean);
  if (!active_.empty() && !returns.empty()) {
    Submap& s = *submaps_[static_cast<std::size_t>(active_.front())];
    if (s.grid.returns() > 0) {
      SearchWindow w = o_.local_window;
      if (w.angular_step_rad <= 0) w.angular_step_rad = angular_step(o_.resolution_m, r_mean);
      const Pose2 in_submap = s.origin_local.inverse().compose(local);
      const MatchResult m = match_correlative(s.grid, returns, in_submap, w);
      const RefineResult r = refine(s.grid, returns, m.pose);
      Pose2 fused = r.pose;
      if (o_.odometry_prior && have_last_) {
        // The prediction's information from the odometry step since the previous scan.
        const Pose2 d = last_odometry_.inverse().compose(odometry);
        const double sxy = o_.odometry_translation_noise * d.position.norm() + o_.prior_floor_m;
        const double syaw = o_.odometry_rotation_noise * std::abs(d.yaw) +
                            0.5 * o_.odometry_rotation_noise * d.position.norm() +
                            o_.prior_floor_rad;
        const Eigen::Matrix3d q = Eigen::Vector3d(sxy * sxy, sxy * sxy, syaw * syaw).asDiagonal();
        // The local frame's covariance in the submap's (a rotation by the submap's yaw).
        Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
        const double cs = std::cos(s.origin_local.yaw), sn = std::sin(s.origin_local.yaw);
        t.topLeftCorner<2, 2>() << cs, -sn, sn, cs;
        // The prediction's covariance: the step's, plus (kalman_prior) the previous estimate's.
        const Eigen::Matrix3d p_pred =
            o_.kalman_prior ? Eigen::Matrix3d(t.transpose() * local_cov_ * t + q) : q;
        Eigen::Matrix3d info = p_pred.inverse();
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();  // information-weighted corrections
        // A heading-referenced odometry's yaw also holds in absolute terms: its yaw in the graph
        // frame, brought into the submap's through the local frame's correction.
        if (odometry_yaw_sigma_rad > 0) {
          const double abs_yaw = wrap_angle(odometry.yaw - first_odometry_yaw_ -
                                            global_from_local().yaw - s.origin_local.yaw);
          const double ha = 1 / (odometry_yaw_sigma_rad * odometry_yaw_sigma_rad);
          info(2, 2) += ha;
          rhs(2) += ha * wrap_angle(abs_yaw - in_submap.yaw);
        }
        // The match's covariance: Gauss-Newton's (H^-1, the residuals' spread) plus a floor
        // from the laser's range noise at the scan's mean range, sigma_r = match_floor_m +
        // match_floor_rel r (and the yaw that moves the mean return by sigma_r). H^-1 treats
        // the returns as independent, but a wall's returns blurred by sigma_r make a ridge as
        // wide as sigma_r in the likelihood field, along which the match slides whatever the
        // number of returns; along a corridor H^-1 stays the larger term.
        const Eigen::Matrix3d hm =
            floored_information(match_information(s.grid, returns, r.pose),
                                o_.match_floor_m + o_.match_floor_rel * r_mean, r_mean);
        const Eigen::Vector3d dm(r.pose.position.x - in_submap.position.x,
                                 r.pose.position.y - in_submap.position.y,
                                 wrap_angle(r.pose.yaw - in_submap.yaw));
        info += hm;
        rhs += hm * dm;
        const Eigen::Vector3d x = info.ldlt().solve(rhs);
        const Eigen::Matrix3d post = info.inverse();
        if (x.allFinite() && post.allFinite()) {
          fused = Pose2(in_submap.position.x + x(0), in_submap.position.y + x(1),
                        wrap_angle(in_submap.yaw + x(2)));
          local_cov_ = t * post * t.transpose();
        }
      }
      local = s.origin_local.compose(fused);
      local_score_sum_ += r.score;
      ++local_matches_;
    }
  }
  const bool first = nodes_.empty();
  bool keyframe = first;
  if (!first) {
    const Pose2 d = nodes_.back().local.inverse().compose(local);
    keyframe =
        d.position.norm() >= o_.keyframe_distance_m || std::abs(d.yaw) >= o_.keyframe_angle_rad;
  }
  if (keyframe && !returns.empty())
    add_keyframe(local, odometry, returns, sigma_yaw, odometry_yaw_sigma_rad);
  if (nodes_.empty()) {
    // No returns yet: nothing to anchor; keep the odometry.
    scan_refs_.push_back({-1, local});
  } else {
    const Node& n = nodes_.back();
    scan_refs_.push_back({static_cast<int>(nodes_.size()) - 1, n.local.inverse().compose(local)});
  }
  have_last_ = true;
  last_local_ = local;
  last_odometry_ = odometry;
  stats_.mean_local_score = local_matches_ ? local_score_sum_ / local_matches_ : 0;
  return local;
}

void GraphSlam::add_keyframe(const Pose2& local, const Pose2& odometry,
                             std::span<const Vec2> returns, double sigma_yaw,
                             double odometry_yaw_sigma_rad) {
  const Pose2 g = global_from_local().compose(local);
  const int v = graph_.add_vertex(g);
  if (odometry_yaw_sigma_rad > 0)
    graph_.add_yaw_prior(
        {v, wrap_angle(odometry.yaw - first_odometry_yaw_), odometry_yaw_sigma_rad});
  const int id = static_cast<int>(nodes_.size());
  if (!nodes_.empty()) {
    const Node& prev = nodes_.back();
    const Pose2 d = prev.odometry.inverse().compose(odometry);
    Constraint c;
    c.from = prev.vertex;
    c.to = v;
    c.relative = d;
    // Wheel slip grows with travel and turning; the floor keeps a still robot's edge finite.
    c.sigma_xy_m = o_.odometry_translation_noise * d.position.norm() + 0.01;
    c.sigma_yaw_rad = o_.odometry_rotation_noise * std::abs(d.yaw) +
                      0.5 * o_.odometry_rotation_noise * d.position.norm() + 0.005;
    c.kind = ConstraintKind::Odometry;
    graph_.add_constraint(c);
  }
  nodes_.push_back({local, odometry, v, std::vector<Vec2>(returns.begin(), returns.end()),
                    sigma_yaw, odometry_yaw_sigma_rad > 0});
  ++stats_.keyframes;

  // Submaps: start a new one when there is none or the newest is half full.
  if (active_.empty() ||
      submaps_[static_cast<std::size_t>(active_.back())]->keyframes >= o_.submap_keyframes / 2) {
    const Pose2 sg = global_from_local().compose(local);
    const int sv = submaps_.empty() ? graph_.add_vertex(sg) : graph_.add_vertex(sg);
    submaps_.push_back(std::make_unique<Submap>(local, o_, sv));
    active_.push_back(static_cast<int>(submaps_.size()) - 1);
    ++stats_.submaps;
    if (submaps_.size() == 1) {
      graph_.set_fixed(0, false);
      graph_.set_fixed(sv, true);  // the first submap pins the gauge
    }
  }
  for (int si : active_) {
    Submap& s = *submaps_[static_cast<std::size_t>(si)];
    const Pose2 in_submap = s.origin_local.inverse().compose(local);
    for (const Vec2& p : returns) s.grid.add_return(in_submap.transform(p));
    s.centre_sum += in_submap.position;
    ++s.keyframes;
    s.members.push_back(id);
    Constraint c;
    c.from = s.vertex;
    c.to = v;
    c.relative = in_submap;
    c.sigma_xy_m = 0.5 * o_.resolution_m;
    c.sigma_yaw_rad = sigma_yaw;
    c.kind = ConstraintKind::ScanMatch;
    graph_.add_constraint(c);
  }
  // The oldest submap is finished when full: freeze it and build its search pyramid.
  Submap& oldest = *submaps_[static_cast<std::size_t>(active_.front())];
  if (oldest.keyframes >= o_.submap_keyframes) {
    oldest.finished = true;
    oldest.pyramid = PrecomputedGrids(oldest.grid, pyramid_levels(o_));
    stats_.grid_bytes += oldest.pyramid.bytes();
    active_.erase(active_.begin());
  }
  if (o_.loop_closure && id % o_.loop_every_n_nodes == 0) search_loops(id);
  if (++nodes_since_optimize_ >= o_.optimize_every_n_nodes) optimize();
}

void GraphSlam::search_loops(int id) {
  const Node& n = nodes_[static_cast<std::size_t>(id)];
  const Pose2 ng = graph_.pose(n.vertex);
  // A submap is a candidate when the node could see it: its keyframes' centre within the
  // search window plus the laser's reach of the node's returns.
  double reach = 0;
  for (const Vec2& p : n.returns) reach = std::max(reach, p.norm());
  // A node whose heading the graph holds by a yaw prior (an odometry referenced to a compass,
  // to about a milliradian) needs no wider a yaw search than a scan's local match.
  SearchWindow window = o_.loop_window;
  if (n.absolute_yaw)
    window.angular_rad = std::min(window.angular_rad, o_.local_window.angular_rad);
  for (auto& sp : submaps_) {
    Submap& s = *sp;
    if (!s.finished) continue;
    if (std::find(s.members.begin(), s.members.end(), id) != s.members.end()) continue;
    // Submaps the node's own chain just left are tied to it by local SLAM already.
    if (!s.members.empty() && id - s.members.back() < o_.submap_keyframes) continue;
    const Pose2 sg = graph_.pose(s.vertex);
    const Vec2 centre = sg.transform(s.centre());
    if ((centre - ng.position).norm() > o_.loop_window.linear_m + 0.5 * reach) continue;
    ++stats_.loop_searches;
    const Pose2 guess = sg.inverse().compose(ng);
    const MatchResult m =
        match_branch_and_bound(s.pyramid, n.returns, guess, window, o_.loop_min_score);
    if (!m.found) continue;
    const RefineResult r = refine(s.grid, n.returns, m.pose);
    if (r.score < o_.loop_min_score) continue;
    Constraint c;
    c.from = s.vertex;
    c.to = n.vertex;
    c.relative = r.pose;
    c.sigma_xy_m = 0.5 * o_.resolution_m;
    c.sigma_yaw_rad = n.sigma_yaw_rad;
    c.kind = ConstraintKind::Loop;
    c.robust = true;
    if (o_.loop_match_information) {
      // The match's own information, floored as the front end's: along a corridor the closure
      // then leaves the position to the odometry. A weak prior (1 m, 1 rad) keeps it positive
      // definite.
      const double r_mean = mean_range(n.returns);
      Eigen::Matrix3d info =
          floored_information(match_information(s.grid, n.returns, r.pose),
                              o_.match_floor_m + o_.match_floor_rel * r_mean, r_mean);
      info += Eigen::Matrix3d::Identity();
      const Eigen::LLT<Eigen::Matrix3d> llt(info);
      if (llt.info() == Eigen::Success) {
        const Eigen::Matrix3d w = llt.matrixU();  // W^T W = info
        c.full_information = true;
        for (int k = 0; k < 9; ++k)
          c.sqrt_information[static_cast<std::size_t>(k)] = w(k / 3, k % 3);
      }
    }
    graph_.add_constraint(c);
    ++stats_.loop_closures;
  }
}

void GraphSlam::optimize() {
  nodes_since_optimize_ = 0;
  if (graph_.constraints().empty()) return;
  graph_.optimize();
  ++stats_.optimizations;
}

void GraphSlam::finish() {
  optimize();
}

Pose2 GraphSlam::scan_pose(std::size_t i) const {
  const ScanRef& r = scan_refs_.at(i);
  if (r.node < 0) return r.rel;
  const Node& n = nodes_[static_cast<std::size_t>(r.node)];
  return graph_.pose(n.vertex).compose(r.rel);
}

}  // namespace swarmmap::slam
