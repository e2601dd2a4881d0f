#include "team/fusion_centre.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace swarmmap::team {

FusionCentre::FusionCentre(int node_id, FusionCentreConfig config) : id_(node_id), cfg_(config) {}

std::vector<int> FusionCentre::reporters() const {
  std::vector<int> r;
  for (const auto& [k, v] : reports_) r.push_back(k);
  return r;
}

std::vector<Vec2> FusionCentre::merge(const std::vector<ObstaclePointsMsg>& reports,
                                      double cell_m) {
  std::vector<Vec2> out;
  std::unordered_set<std::uint64_t> seen;
  for (const auto& rep : reports) {
    for (const auto& p : rep.points) {
      const Vec2 w = p + rep.start_offset_m;
      const auto cx = static_cast<std::int64_t>(std::floor(w.x / cell_m));
      const auto cy = static_cast<std::int64_t>(std::floor(w.y / cell_m));
      const std::uint64_t key =
          (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cy);
      if (seen.insert(key).second) out.push_back(w);
    }
  }
  return out;
}

std::vector<Message> FusionCentre::step(double time_s, const std::vector<Message>& inbox) {
  std::vector<Message> out;
  for (const auto& m : inbox) {
    if (m.to != id_ && m.to != -1) continue;
    auto rep = decode_obstacle_points(m);
    if (!rep) continue;
    if (answered_) {
      // A report after the merge (late, or sent again because the answer was lost): the map is
      // fused once, so the sender gets the merged map as it stands.
      out.push_back(encode(merged_, id_, m.from));
      continue;
    }
    reply_to_[rep->robot] = m.from;
    reports_[rep->robot] = std::move(*rep);
    if (!first_report_s_) first_report_s_ = time_s;
  }
  if (answered_ || reports_.empty()) return out;
  const bool all = static_cast<int>(reports_.size()) >= cfg_.expected_robots;
  const bool late = first_report_s_ && time_s - *first_report_s_ >= cfg_.deadline_s;
  if (!all && !late) return out;
  std::vector<ObstaclePointsMsg> list;
  for (const auto& [k, v] : reports_) list.push_back(v);
  merged_.points = merge(list, cfg_.merge_cell_m);
  merged_.goal = cfg_.goal;
  merged_.contributors = static_cast<int>(list.size());
  for (const auto& [robot, addr] : reply_to_) out.push_back(encode(merged_, id_, addr));
  answered_ = true;
  return out;
}

}  // namespace swarmmap::team
