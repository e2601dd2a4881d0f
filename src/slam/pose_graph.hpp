// A 2D pose graph (sparse pose adjustment, Konolige et al. 2010) solved with Ceres. Vertices
// are poses (scan nodes and submap frames alike); a constraint says "vertex j seen from vertex
// i is at z", with a standard deviation per component. Loop closures carry a robust loss
// (Cauchy) so one wrong closure, however confidently matched, cannot bend the map: its pull
// falls off as 1/residual once it disagrees with the rest of the graph by several sigmas.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/pose2.hpp"

namespace swarmmap::slam {

enum class ConstraintKind : std::uint8_t {
  Odometry,   ///< between consecutive nodes, from the wheels
  ScanMatch,  ///< node in a submap it was matched into while the submap was being built
  Loop,       ///< node in an older submap, found by the loop-closure search
};

struct Constraint {
  int from = 0;                 ///< vertex i
  int to = 0;                   ///< vertex j
  Pose2 relative;               ///< measured pose of j in i's frame (m, m, rad)
  double sigma_xy_m = 0.05;     ///< std of each translational component (m)
  double sigma_yaw_rad = 0.01;  ///< std of the yaw (rad)
  ConstraintKind kind = ConstraintKind::ScanMatch;
  bool robust = false;  ///< under the Cauchy loss
  /// When set, the residual (x, y in i's frame, yaw) is whitened by this 3x3 matrix W
  /// (row-major, W^T W = the information) instead of the sigmas: a match's own information,
  /// loose along a corridor.
  bool full_information = false;
  std::array<double, 9> sqrt_information{};
};

/// An absolute heading for one vertex (a compass-referenced odometry's yaw at a node): the
/// residual is wrap(yaw_v - yaw_rad) / sigma_rad.
struct YawPrior {
  int vertex = 0;
  double yaw_rad = 0.0;
  double sigma_rad = 0.01;
};

struct PoseGraphOptions {
  /// Scale of the Cauchy loss on robust constraints, in standard deviations: a constraint
  /// whose whitened residual is well beyond this is treated as an outlier.
  double robust_scale = 3.0;
  int max_iterations = 50;
};

struct OptimizeStats {
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  bool converged = false;
};

class PoseGraph {
 public:
  explicit PoseGraph(PoseGraphOptions options = {});
  ~PoseGraph();
  PoseGraph(PoseGraph&&) noexcept;
  PoseGraph& operator=(PoseGraph&&) noexcept;

  /// Adds a vertex with its initial estimate; returns its index.
  int add_vertex(const Pose2& initial);
  /// Holds a vertex where it is (one vertex is fixed to pin the gauge; vertex 0 by default).
  void set_fixed(int v, bool fixed = true);
  void add_constraint(const Constraint& c);
  void add_yaw_prior(const YawPrior& p);

  std::size_t vertices() const { return poses_.size(); }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  const std::vector<YawPrior>& yaw_priors() const { return yaw_priors_; }
  Pose2 pose(int v) const;
  void set_pose(int v, const Pose2& p);

  /// Sparse Cholesky Levenberg-Marquardt from the current estimates.
  OptimizeStats optimize();

 private:
  PoseGraphOptions options_;
  std::vector<std::array<double, 3>> poses_;
  std::vector<bool> fixed_;
  std::vector<Constraint> constraints_;
  std::vector<YawPrior> yaw_priors_;
};

/// The residual of a constraint at the given poses, whitened (sigmas), for diagnostics.
double whitened_error(const Constraint& c, const Pose2& from, const Pose2& to);

}  // namespace swarmmap::slam
