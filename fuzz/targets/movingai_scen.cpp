// A Moving AI .scen problem list (version line, then bucket, map, size, start, goal, optimum).
#include "fuzz_support.hpp"
#include "world/movingai_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swarmmap::fuzz::expect_loaded_or_refused([&] {
    swarmmap::world::parse_movingai_scen(swarmmap::fuzz::as_text(data, size), "fuzz.scen");
  });
  return 0;
}
