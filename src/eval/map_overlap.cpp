#include "eval/map_overlap.hpp"

#include "core/error.hpp"

namespace swarmmap::eval {

MapOverlap map_overlap(const MapTruth& truth, const std::vector<PlacedMap>& maps) {
  for (const PlacedMap& m : maps)
    if (!m.map) throw Error("map overlap: a map is null");
  MapOverlap o;
  const int w = truth.reachable.width(), h = truth.reachable.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!truth.reachable(x, y)) continue;
      int seen = 0;
      for (const PlacedMap& m : maps)
        seen += compare_cell(truth, *m.map, m.map_to_world, x, y) == CellAgreement::CorrectFree;
      o.explored_cells += seen >= 1;
      o.overlap_cells += seen >= 2;
    }
  o.overlap_fraction =
      o.explored_cells > 0 ? static_cast<double>(o.overlap_cells) / o.explored_cells : 0.0;
  return o;
}

}  // namespace swarmmap::eval
