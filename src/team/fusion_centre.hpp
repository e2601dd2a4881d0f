// The central fusion node of the thesis's team run (its Webots supervisor): it collects each
// robot's obstacle points with its start offset, merges them in world coordinates, and once
// every expected robot has reported (or a deadline passes) sends the merged points and the goal
// back to all. Merging keeps one point per `merge_cell_m` square, so three robots that saw the
// same wall do not triple the map.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "core/message.hpp"
#include "team/map_share.hpp"

namespace swarmmap::team {

struct FusionCentreConfig {
  int expected_robots = 3;
  double merge_cell_m = 0.01;  ///< points closer than this merge into one
  double deadline_s = 30.0;    ///< after the first report, answer anyway after this long
  GoalDisc goal;
};

class FusionCentre {
 public:
  /// `node_id` is the centre's address on the radio (robots send to it).
  FusionCentre(int node_id, FusionCentreConfig config);

  /// Handles the messages received this step; returns what to send: the merged map to each
  /// contributing robot once, and to any robot that reports after the merge.
  std::vector<Message> step(double time_s, const std::vector<Message>& inbox);

  bool answered() const { return answered_; }
  /// The merged map (valid once answered).
  const MergedMapMsg& merged() const { return merged_; }
  /// Robots that reported, by robot index.
  std::vector<int> reporters() const;

  /// Merges point sets (each in its robot frame plus offset) into world points, one per cell.
  static std::vector<Vec2> merge(const std::vector<ObstaclePointsMsg>& reports, double cell_m);

 private:
  int id_;
  FusionCentreConfig cfg_;
  std::map<int, ObstaclePointsMsg> reports_;  ///< by robot; ordered, so merging is deterministic
  std::map<int, int> reply_to_;               ///< robot -> sender address
  std::optional<double> first_report_s_;
  bool answered_ = false;
  MergedMapMsg merged_;
};

}  // namespace swarmmap::team
