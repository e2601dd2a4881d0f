// MLIF: layered filtering of the team's fused grid (the thesis's theory item 9, after Lu et al.
// 2021's multi-layer information filtering; FACTS.md). Three layers, each a separate step the
// master runs on its fused grid (team::fuse_log_odds), each returning how many cells it changed:
//
// (a) Departed robots: a per-cell source mask (bit i = grid i of the fusion knows the cell)
//     says which cells only robots that have left have seen; those cells' log-odds decay
//     linearly to 0 (unknown) over age_out_s after the robot left, so a departed robot's
//     stale view fades instead of standing for ever, while cells a live robot also saw stay.
// (b) Teammates' bodies: a robot's sensors see its teammates and mark them as walls ("today's
//     map shows phantoms where robots stood"). TeammateBodyFilter watches the fused grid with
//     the teammates' reported poses over time: a cell first Occupied while a teammate's body
//     (body_radius_m plus one cell) covered it, and not hit again once the teammate moved on,
//     is a phantom and is read as unknown. A cell Occupied with no teammate near, or hit again
//     (its log-odds rose) after the teammate left, is a wall and is kept.
// (c) Specks: 8-connected components of Occupied cells smaller than min_speck_cells are
//     spurious static specks (a stray reading) and are set to unknown.
//
// All three change cells by adding the difference to the wanted value (OccupancyGrid keeps no
// setter: add_log_odds is its one write path besides insert), so version() and the dirty box
// see the change and the deltas to the members carry it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/grid.hpp"
#include "core/vec2.hpp"
#include "mapping/grid_merge.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::team {

struct MlifConfig {
  double age_out_s = 30.0;      ///< a departed robot's own cells fade to unknown over this (s)
  double body_radius_m = 0.05;  ///< a teammate's body (3pi+: 0.0485 m), > 0
  int min_speck_cells = 3;      ///< Occupied components with fewer cells are removed, >= 1
};

/// Which fusion inputs know each cell of `box` (fused global cells): bit i set when grids[i]'s
/// cell holding the fused cell's centre (nearest neighbour, as fuse_log_odds reads it) lies in
/// its `cells` box and is not at even odds. At most 32 grids (Error beyond, or on a null grid).
Grid<std::uint32_t> source_mask(const std::vector<mapping::GridInFrame>& grids,
                                const mapping::CellBox& box, double cell_m);

/// Layer (a). `mask` covers `box` (as source_mask made it); `departed` has the bit of every grid
/// whose robot has left, `since_departure_s[i]` the seconds since robot i left (read for the
/// departed bits only). A cell every one of whose sources has departed takes
/// l * max(0, 1 - t / age_out_s), t the shortest time since one of its sources left (the most
/// recent evidence). Returns the cells changed.
std::int64_t age_out_departed(mapping::OccupancyGrid& fused, const Grid<std::uint32_t>& mask,
                              const mapping::CellBox& box, std::uint32_t departed,
                              std::span<const double> since_departure_s, const MlifConfig& config);

/// Layer (c): removes (sets to 0) every 8-connected Occupied component of fewer than
/// min_speck_cells cells in the stored window. Returns the cells removed.
std::int64_t remove_specks(mapping::OccupancyGrid& fused, const MlifConfig& config);

/// Layer (b), kept across fusions (one per master).
class TeammateBodyFilter {
 public:
  /// Error (swarmmap::Error) on body_radius_m <= 0.
  explicit TeammateBodyFilter(const MlifConfig& config);

  /// One look at the fused grid with every teammate's reported position now (common frame, m).
  /// Classifies each Occupied cell (wall, touched while a teammate covered it, phantom). Give it
  /// the fusion before apply() (each fuse period's fresh fuse_log_odds): a cell apply() has set
  /// to unknown reads as no longer occupied and is forgotten.
  void observe(const mapping::OccupancyGrid& fused, std::span<const Vec2> teammates);
  /// Sets the phantom cells of `fused` to unknown. Returns the cells changed.
  std::int64_t apply(mapping::OccupancyGrid& fused) const;
  /// Cells now classed as phantoms.
  std::int64_t phantoms() const;

 private:
  enum class Tag : std::uint8_t { None, Wall, Touched, Phantom };
  struct CellTag {
    Tag tag = Tag::None;
    std::int16_t log_odds = 0;  ///< the value when it was touched
  };
  void cover(const mapping::CellBox& window);
  double radius_m_;
  mapping::CellBox box_;
  std::vector<CellTag> tags_;
  std::vector<std::uint8_t> covered_;  ///< scratch: cells under a teammate this look
};

}  // namespace swarmmap::team
