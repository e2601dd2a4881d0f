#include "planning/random_map.hpp"

#include "core/error.hpp"
#include "core/rng.hpp"

namespace swarmmap::planning {

Grid<std::uint8_t> random_map(int width, int height, double density, std::uint64_t seed) {
  if (width < 1 || height < 1 || width > 65536 || height > 65536)
    throw Error("random map: width and height must be in 1..65536");
  if (!(density >= 0 && density <= 1)) throw Error("random map: density must be in [0, 1]");
  Grid<std::uint8_t> g(width, height, 0);
  Rng rng = Rng::stream(seed, "planning/random_map");
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = rng.uniform() < density ? 1 : 0;
  return g;
}

}  // namespace swarmmap::planning
