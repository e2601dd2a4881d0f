// A Moving AI .map grid (type octile, height, width, map, then the rows).
#include "world/movingai_map.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swarmmap::fuzz::expect_loaded_or_refused([&] {
    swarmmap::world::parse_movingai_grid(swarmmap::fuzz::as_text(data, size), "fuzz.map");
  });
  return 0;
}
