// 2D graph SLAM from a laser and wheel odometry, fed one scan at a time, so the same object
// serves a log replay and (later) a robot's brain step by step.
//
// Local SLAM (per scan): predict the pose from the odometry increment, correlative search in a
// small window around it against the current submap, Gauss-Newton refinement. Keyframes (the
// robot moved keyframe_distance_m or turned keyframe_angle_rad since the last one) are inserted
// into the submaps and become nodes of the pose graph. Submaps (Hess et al. 2016): each holds
// submap_keyframes keyframes; two overlap, scans match against the older one, so it is always
// at least half full.
// Global SLAM: each node is constrained to its submaps (the local matches), to the previous
// node (wheel odometry), and, by loop closure, to older finished submaps near it (branch and
// bound in a wide window, accepted above loop_min_score, under a Cauchy loss). The graph is
// optimised every optimize_every_n_nodes nodes and once at the end.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "slam/likelihood_grid.hpp"
#include "slam/pose_graph.hpp"
#include "slam/scan_matcher.hpp"

namespace swarmmap::slam {

/// Every default is argued in docs/slam.md from the laser and the robot, not from a dataset.
struct SlamOptions {
  double resolution_m = 0.05;                  ///< submap cell edge (m)
  double return_sigma_m = 0.05;                ///< std of a return's position in a submap (m)
  double keyframe_distance_m = 0.2;            ///< a keyframe after this much travel (m)
  double keyframe_angle_rad = 0.1745;          ///< ... or this much turning (rad, 10 degrees)
  int submap_keyframes = 40;                   ///< keyframes per submap
  SearchWindow local_window{0.15, 0.0873, 0};  ///< per-scan search (m, rad: 5 degrees)
  SearchWindow loop_window{2.0, 0.3491, 0};    ///< loop-closure search (m, rad: 20 degrees)
  double loop_min_score = 0.55;                ///< mean likelihood a closure must reach
  double odometry_translation_noise = 0.1;     ///< std of wheel travel per metre (fraction)
  double odometry_rotation_noise = 0.1;        ///< std of wheel yaw per radian turned (fraction)
  int optimize_every_n_nodes = 100;
  int loop_every_n_nodes = 3;  ///< a node in this many searches for closures
  bool loop_closure = true;    ///< false: local SLAM and odometry only (an ablation)
  /// Fuse each scan's match with the odometry's prediction, weighting each by its information
  /// (the match's from the Gauss-Newton Hessian, the odometry's from the noise figures above
  /// over the step since the previous scan, plus prior_floor_*): along a corridor, where the
  /// walls do not fix the position, the odometry keeps it. Off (the replay's default): the
  /// match alone, as before.
  bool odometry_prior = false;
  /// With odometry_prior, a Kalman filter of the local pose: the prediction's covariance is
  /// the previous estimate's plus the step's. Off: the step's alone.
  bool kalman_prior = false;
  /// With odometry_prior: the match's covariance is Gauss-Newton's plus a floor of the laser's
  /// range noise at the scan's mean range r, match_floor_m + match_floor_rel r (m), and in yaw
  /// the angle that moves the mean return by it. Both 0: Gauss-Newton's alone.
  double match_floor_m = 0;
  double match_floor_rel = 0;
  /// A loop closure's constraint carries its match's information (Gauss-Newton's, floored as
  /// above) instead of the fixed half-cell sigmas: loose along a corridor.
  bool loop_match_information = false;
  double prior_floor_m = 0.001;    ///< least std of the prediction per scan (m)
  double prior_floor_rad = 0.001;  ///< ... in yaw (rad)
};

struct SlamStats {
  long scans = 0;
  long keyframes = 0;
  long submaps = 0;
  long loop_searches = 0;  ///< (node, submap) pairs searched
  long loop_closures = 0;  ///< accepted
  long optimizations = 0;
  double mean_local_score = 0;  ///< mean refined score of the local matches
  std::size_t grid_bytes = 0;   ///< likelihood grids and pyramids held
};

class GraphSlam {
 public:
  explicit GraphSlam(SlamOptions options = {});
  ~GraphSlam();
  GraphSlam(const GraphSlam&) = delete;
  GraphSlam& operator=(const GraphSlam&) = delete;

  /// One scan: the robot's wheel-odometry pose at the scan, the returns (m, robot frame; no
  /// "nothing seen" readings). Returns the scan's pose in the local (drifting) frame.
  /// odometry_yaw_sigma_rad > 0: the odometry's yaw is absolute (referenced to a compass) with
  /// that standard deviation; a keyframe made of this scan gets a yaw prior in the graph (its
  /// odometry yaw less the first scan's), so the graph's heading cannot wander from it. 0: the
  /// odometry is relative only (the replay's wheels).
  Pose2 add_scan(const Pose2& odometry, std::span<const Vec2> returns,
                 double odometry_yaw_sigma_rad = 0.0);
  /// Final loop-closure pass and optimisation.
  void finish();

  /// The global pose of scan i (0-based, in add_scan order) at the current graph solution.
  Pose2 scan_pose(std::size_t i) const;
  std::size_t scans() const { return scan_refs_.size(); }
  const SlamStats& stats() const { return stats_; }
  const PoseGraph& graph() const { return graph_; }

 private:
  struct Submap;
  struct Node;
  void add_keyframe(const Pose2& local, const Pose2& odometry, std::span<const Vec2> returns,
                    double match_sigma_yaw, double odometry_yaw_sigma_rad);
  void search_loops(int node);
  void optimize();
  Pose2 global_from_local() const;

  SlamOptions o_;
  PoseGraph graph_;
  std::vector<std::unique_ptr<Submap>> submaps_;
  std::vector<int> active_;  ///< indices into submaps_, oldest first
  std::vector<Node> nodes_;
  struct ScanRef {
    int node;   ///< latest keyframe at or before the scan
    Pose2 rel;  ///< scan pose in that keyframe's frame (local SLAM)
  };
  std::vector<ScanRef> scan_refs_;
  bool have_last_ = false;
  Pose2 last_local_, last_odometry_;
  double first_odometry_yaw_ = 0;  ///< the odometry's yaw at the first scan (the graph's 0)
  Eigen::Matrix3d local_cov_ = Eigen::Matrix3d::Zero();  ///< of the local pose (kalman_prior)
  double local_score_sum_ = 0;
  long local_matches_ = 0;
  int nodes_since_optimize_ = 0;
  SlamStats stats_;
};

}  // namespace swarmmap::slam
