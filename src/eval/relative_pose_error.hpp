// Relative pose error per metre travelled (rpe_m_per_m): how much an estimate's motion between
// two instants differs from the true motion, per metre of true path between them. The
// relative-error idea of Kümmerle et al. 2009 ("On measuring the accuracy of SLAM
// algorithms", Autonomous Robots 27) and Sturm et al. 2012 (the RPE of the TUM RGB-D
// benchmark, IROS), with segments of fixed travelled distance rather than fixed time, as the
// KITTI odometry benchmark does (Geiger et al. 2012), so a robot standing still adds nothing.
//
// Definition. Samples i = 0..n-1 hold the true pose Q_i, the estimate P_i, and the true path
// length d_i from the first sample (non-decreasing). For each i, j(i) is the first sample with
// d_j - d_i >= L (the segment length); segments without such a j are not counted. The error
// of the segment is E_i = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j), and
//   rpe_m_per_m   = mean over segments of |trans(E_i)| / (d_j - d_i)      (m per m)
//   rpe_rad_per_m = mean over segments of |rot(E_i)|   / (d_j - d_i)      (rad per m).
// Every sample starts a segment (overlapping segments, as in both benchmarks).
#pragma once

#include <cstddef>
#include <vector>

#include "core/pose2.hpp"

namespace swarmmap::eval {

struct PoseSample {
  Pose2 truth;
  Pose2 estimate;
};

struct RelativePoseError {
  double rpe_m_per_m = 0.0;    ///< mean translational error per metre of true path
  double rpe_rad_per_m = 0.0;  ///< mean rotational error per metre of true path
  std::size_t segments = 0;    ///< segments counted (0: the path is shorter than L)
};

/// The relative pose error over segments of `segment_m` metres of true path (> 0; an Error
/// otherwise). Samples in time order.
RelativePoseError relative_pose_error(const std::vector<PoseSample>& samples, double segment_m);

}  // namespace swarmmap::eval
