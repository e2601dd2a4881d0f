// What a team robot explores and plans on (issue 12 section 4): its own occupancy grid with the
// team's fused grid overlaid where its own grid knows nothing. The fused grid is in the common
// frame (known start poses: the robot frame's origin lies at the start offset) and already holds
// this robot's evidence as of the last fusion, so the robot's own cells win where it has any: the
// view never counts its own readings twice, and what it senses now is never masked by an older
// fused value. Readings go into the view as into the own grid (insert), so between two fused
// grids it stays up to date at the cost of one more insert per step; each new fused grid (its
// pointer or version changed) is overlaid again from scratch by adding only the differences, so
// the view's version moves on as a map's does and a frontier explorer sees a change. Without a
// fused grid (no master answers: searching, or a new master that has not fused yet) the view is
// brought back to the own grid: the robot explores alone.
#pragma once

#include <cstdint>

#include "core/vec2.hpp"
#include "mapping/occupancy_grid_map.hpp"

namespace swarmmap::agent {

class TeamView {
 public:
  /// A view of `own` (copied) for a robot whose frame origin is at start_offset_m (common frame).
  TeamView(const mapping::OccupancyGridMap& own, Vec2 start_offset_m);

  /// Overlays `fused` (common frame; null: none) when it is another grid or version than the one
  /// overlaid last; cheap otherwise. `own` is the robot's own grid, with every reading the view
  /// got.
  void sync(const mapping::OccupancyGridMap& own, const mapping::OccupancyGrid* fused);
  /// This step's readings, as the own grid takes them.
  void insert(const Pose2& pose, const SensorFrame& frame) { view_.insert(pose, frame); }

  const mapping::OccupancyGridMap& map() const { return view_; }
  /// Cells of the last overlay taken from the fused grid (own grid unknown there, fused known).
  std::int64_t overlaid_cells() const { return overlaid_; }
  /// Overlays done (a new fused grid, or back to the own grid).
  std::int64_t overlays() const { return overlays_; }
  bool has_fused() const { return fused_ != nullptr; }

 private:
  mapping::OccupancyGridMap view_;
  Vec2 offset_;
  const mapping::OccupancyGrid* fused_ = nullptr;
  std::uint64_t fused_version_ = 0;
  std::int64_t overlaid_ = 0;
  std::int64_t overlays_ = 0;
};

}  // namespace swarmmap::agent
