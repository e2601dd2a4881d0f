#include "slam/pose_graph.hpp"

#include <ceres/ceres.h>

#include <cmath>
#include <stdexcept>

namespace swarmmap::slam {
namespace {

// r = W [R_i^T (t_j - t_i) - z_t ; wrap(yaw_j - yaw_i - z_yaw)], W = diag(1/sigma) or the
// constraint's full square-root information.
struct RelativePoseCost {
  double zx, zy, zyaw;
  std::array<double, 9> w;
  template <typename T>
  bool operator()(const T* const i, const T* const j, T* r) const {
    using std::atan2, std::cos, std::sin;
    const T c = cos(i[2]), s = sin(i[2]);
    const T dx = j[0] - i[0], dy = j[1] - i[1];
    const T e0 = c * dx + s * dy - T(zx);
    const T e1 = -s * dx + c * dy - T(zy);
    const T e = j[2] - i[2] - T(zyaw);
    const T e2 = atan2(sin(e), cos(e));
    for (int k = 0; k < 3; ++k)
      r[k] = T(w[3 * k]) * e0 + T(w[3 * k + 1]) * e1 + T(w[3 * k + 2]) * e2;
    return true;
  }
};

std::array<double, 9> whitening(const Constraint& c) {
  if (c.full_information) return c.sqrt_information;
  return {1.0 / c.sigma_xy_m, 0, 0, 0, 1.0 / c.sigma_xy_m, 0, 0, 0, 1.0 / c.sigma_yaw_rad};
}

// r = wrap(yaw - z) / sigma.
struct YawPriorCost {
  double z, w;
  template <typename T>
  bool operator()(const T* const v, T* r) const {
    using std::atan2, std::cos, std::sin;
    const T e = v[2] - T(z);
    r[0] = atan2(sin(e), cos(e)) * T(w);
    return true;
  }
};

}  // namespace

PoseGraph::PoseGraph(PoseGraphOptions options) : options_(options) {}
PoseGraph::~PoseGraph() = default;
PoseGraph::PoseGraph(PoseGraph&&) noexcept = default;
PoseGraph& PoseGraph::operator=(PoseGraph&&) noexcept = default;

int PoseGraph::add_vertex(const Pose2& p) {
  poses_.push_back({p.x(), p.y(), p.yaw});
  fixed_.push_back(poses_.size() == 1);
  return static_cast<int>(poses_.size()) - 1;
}

void PoseGraph::set_fixed(int v, bool fixed) {
  fixed_.at(static_cast<std::size_t>(v)) = fixed;
}

void PoseGraph::add_constraint(const Constraint& c) {
  if (c.from < 0 || c.to < 0 || static_cast<std::size_t>(c.from) >= poses_.size() ||
      static_cast<std::size_t>(c.to) >= poses_.size() || c.from == c.to)
    throw std::invalid_argument("PoseGraph: constraint between unknown or equal vertices");
  if (!(c.sigma_xy_m > 0) || !(c.sigma_yaw_rad > 0))
    throw std::invalid_argument("PoseGraph: constraint standard deviations must be > 0");
  constraints_.push_back(c);
}

void PoseGraph::add_yaw_prior(const YawPrior& p) {
  if (p.vertex < 0 || static_cast<std::size_t>(p.vertex) >= poses_.size())
    throw std::invalid_argument("PoseGraph: yaw prior on an unknown vertex");
  if (!(p.sigma_rad > 0)) throw std::invalid_argument("PoseGraph: yaw prior sigma must be > 0");
  yaw_priors_.push_back(p);
}

Pose2 PoseGraph::pose(int v) const {
  const auto& p = poses_.at(static_cast<std::size_t>(v));
  return {p[0], p[1], wrap_angle(p[2])};
}

void PoseGraph::set_pose(int v, const Pose2& p) {
  poses_.at(static_cast<std::size_t>(v)) = {p.x(), p.y(), p.yaw};
}

OptimizeStats PoseGraph::optimize() {
  OptimizeStats st;
  if (constraints_.empty()) return st;
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  for (const Constraint& c : constraints_) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseCost, 3, 3, 3>(
        new RelativePoseCost{c.relative.x(), c.relative.y(), c.relative.yaw, whitening(c)});
    ceres::LossFunction* loss = c.robust ? new ceres::CauchyLoss(options_.robust_scale) : nullptr;
    problem.AddResidualBlock(cost, loss, poses_[static_cast<std::size_t>(c.from)].data(),
                             poses_[static_cast<std::size_t>(c.to)].data());
  }
  for (const YawPrior& p : yaw_priors_)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<YawPriorCost, 1, 3>(
                                 new YawPriorCost{p.yaw_rad, 1.0 / p.sigma_rad}),
                             nullptr, poses_[static_cast<std::size_t>(p.vertex)].data());
  for (std::size_t v = 0; v < poses_.size(); ++v)
    if (fixed_[v] && problem.HasParameterBlock(poses_[v].data()))
      problem.SetParameterBlockConstant(poses_[v].data());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = options_.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  for (auto& p : poses_) p[2] = wrap_angle(p[2]);
  st.iterations = static_cast<int>(summary.iterations.size());
  st.initial_cost = summary.initial_cost;
  st.final_cost = summary.final_cost;
  st.converged = summary.termination_type == ceres::CONVERGENCE;
  return st;
}

double whitened_error(const Constraint& c, const Pose2& from, const Pose2& to) {
  const Pose2 rel = from.inverse().compose(to);
  const double e[3] = {rel.x() - c.relative.x(), rel.y() - c.relative.y(),
                       angle_diff(rel.yaw, c.relative.yaw)};
  const std::array<double, 9> w = whitening(c);
  double sq = 0;
  for (int k = 0; k < 3; ++k) {
    const double r = w[3 * k] * e[0] + w[3 * k + 1] * e[1] + w[3 * k + 2] * e[2];
    sq += r * r;
  }
  return std::sqrt(sq);
}

}  // namespace swarmmap::slam
