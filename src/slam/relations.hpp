// The SLAM benchmark of Kummerle et al. 2009, "On measuring the accuracy of SLAM algorithms":
// relation files (one relation per line, `t1 t2 x y z roll pitch yaw`: the pose at laser stamp
// t2 seen from the pose at t1; m and rad) and the error of a trajectory against them.
//
// For each relation, delta = x(t1)^-1 (+) x(t2) is the estimate and delta* the relation; the
// error is delta (-) delta* = delta*^-1 (+) delta, whose translation norm (m) and |yaw| (deg)
// are the absolute translational and rotational errors (their squares the squared errors).
// Statistics are the mean, the population standard deviation and the maximum.
//
// Poses at the stamps: an estimated pose whose stamp equals the relation's is used as is
// ("exact"); otherwise the pose is interpolated (linearly in x, y and yaw) between the two
// trajectory poses around the stamp when both lie within max_gap_s ("interpolated"); else the
// relation is "unmatched": counted and reported, never used. A stamp outside the trajectory's
// time span (by more than max_gap_s) means the relations belong to another log: an Error.
#pragma once

#include <string>
#include <vector>

#include "core/pose2.hpp"

namespace swarmmap::slam {

struct Relation {
  double t1_s = 0, t2_s = 0;
  Pose2 relative;  ///< m, m, rad
  int line = 0;
};

/// Reads a relations file; Error (file, line, field) on a malformed line.
std::vector<Relation> read_relations(const std::string& path);

struct StampedPose {
  double t_s = 0;
  Pose2 pose;
};

struct ErrorStats {
  double mean = 0, std = 0, max = 0;
};

struct RelationMetrics {
  long relations = 0;     ///< in the file
  long used = 0;          ///< scored
  long unmatched = 0;     ///< a stamp with no pose near it
  long stamps_exact = 0;  ///< stamps of the used relations matched exactly (two per relation)
  long stamps_interpolated = 0;
  ErrorStats translation_m, translation_sq_m2, rotation_deg, rotation_sq_deg2;
};

/// trajectory: in any order (it is sorted by stamp here). source names the relations file for
/// errors.
RelationMetrics evaluate_relations(const std::vector<StampedPose>& trajectory,
                                   const std::vector<Relation>& relations,
                                   const std::string& source, double max_gap_s = 0.5);

}  // namespace swarmmap::slam
