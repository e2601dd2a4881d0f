#include "team/map_share.hpp"

#include "team/wire.hpp"

namespace swarmmap::team {

ObstaclePointsMsg points_report(const mapping::Map& map, int robot, Vec2 start_offset_m) {
  return {robot, start_offset_m, map.obstacle_points()};
}

void adopt_merged_map(const MergedMapMsg& merged, Vec2 start_offset_m, mapping::Map& map) {
  std::vector<Vec2> local;
  local.reserve(merged.points.size());
  for (const Vec2& p : merged.points) local.push_back(p - start_offset_m);
  map.assign_obstacle_points(local);
}

Message encode(const ObstaclePointsMsg& m, int from, int to) {
  WireWriter w;
  w.i32(m.robot);
  w.vec2(m.start_offset_m);
  w.points(m.points);
  return {from, to, kTopicObstaclePoints, w.take()};
}

Message encode(const MergedMapMsg& m, int from, int to) {
  WireWriter w;
  w.vec2(m.goal.center);
  w.f64(m.goal.radius_m);
  w.i32(m.contributors);
  w.points(m.points);
  return {from, to, kTopicMergedMap, w.take()};
}

std::optional<ObstaclePointsMsg> decode_obstacle_points(const Message& m) {
  if (m.topic != kTopicObstaclePoints) return std::nullopt;
  WireReader r(m.payload);
  ObstaclePointsMsg o;
  o.robot = r.i32();
  o.start_offset_m = r.vec2();
  o.points = r.points();
  if (!r.at_end()) throw WireError("trailing bytes in map_points payload");
  return o;
}

std::optional<MergedMapMsg> decode_merged_map(const Message& m) {
  if (m.topic != kTopicMergedMap) return std::nullopt;
  WireReader r(m.payload);
  MergedMapMsg o;
  o.goal.center = r.vec2();
  o.goal.radius_m = r.f64();
  o.contributors = r.i32();
  o.points = r.points();
  if (!r.at_end()) throw WireError("trailing bytes in merged_map payload");
  return o;
}

}  // namespace swarmmap::team
