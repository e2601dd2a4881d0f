#include "agent/keyframe_map.hpp"

namespace swarmmap::agent {

void KeyframeMap::sync(const estimation::Estimator& e, mapping::OccupancyGridMap& map,
                       bool allow_rebuild) {
  const std::vector<estimation::KeyframeScan>* kfs = e.keyframe_scans();
  if (!kfs) return;
  const std::uint64_t revision = e.keyframe_revision();
  if (!started_) {
    started_ = true;
    revision_ = revision;
  }
  if (revision != revision_) {
    revision_ = revision;
    if (allow_rebuild) {
      map.clear();
      inserted_ = 0;
      ++stats_.rebuilds;
    }
  }
  if (inserted_ > kfs->size()) inserted_ = 0;  // the estimator was reset
  for (; inserted_ < kfs->size(); ++inserted_) {
    const estimation::KeyframeScan& k = (*kfs)[inserted_];
    map.insert_lidar_scan(k.pose, k.lidar, k.scan, k.knots);
    ++stats_.inserted;
  }
}

}  // namespace swarmmap::agent
