// The thesis's map sharing (FACTS.md section 1.8): after exploring, each robot sends its obstacle
// points (in its own frame: it starts at (0, 0), axes aligned with the world by the compass) and
// its start offset (where it was placed, in the world frame, known from deployment) to a central
// fusion node; the node merges all points in world coordinates and sends back the merged points
// and the goal (the checkpoint disc).
#pragma once

#include <optional>
#include <vector>

#include "core/message.hpp"
#include "core/vec2.hpp"
#include "mapping/map.hpp"

namespace swarmmap::team {

inline constexpr const char* kTopicObstaclePoints = "map_points";
inline constexpr const char* kTopicMergedMap = "merged_map";

struct ObstaclePointsMsg {
  int robot = 0;
  Vec2 start_offset_m;       ///< world position of the robot frame's origin (m)
  std::vector<Vec2> points;  ///< robot frame (m)
};

struct GoalDisc {
  Vec2 center;  ///< world frame (m)
  double radius_m = 0.0;
};

struct MergedMapMsg {
  std::vector<Vec2> points;  ///< world frame (m)
  GoalDisc goal;
  int contributors = 0;  ///< how many robots' points are merged
};

/// A robot's report of its map: its obstacle points (robot frame) and start offset.
ObstaclePointsMsg points_report(const mapping::Map& map, int robot, Vec2 start_offset_m);
/// The merged map in a robot's frame (world points minus its start offset) replaces `map`.
void adopt_merged_map(const MergedMapMsg& merged, Vec2 start_offset_m, mapping::Map& map);

Message encode(const ObstaclePointsMsg& m, int from, int to);
Message encode(const MergedMapMsg& m, int from, int to);
/// Decoders: nullopt when the topic does not match; WireError for a malformed payload.
std::optional<ObstaclePointsMsg> decode_obstacle_points(const Message& m);
std::optional<MergedMapMsg> decode_merged_map(const Message& m);

}  // namespace swarmmap::team
