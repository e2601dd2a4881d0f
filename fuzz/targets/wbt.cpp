// A Webots .wbt world: the VRML-like parser, then the world reader (arena, solids, robots).
#include <vector>

#include "fuzz_support.hpp"
#include "world/wbt_parser.hpp"
#include "world/wbt_world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swarmmap::fuzz::expect_loaded_or_refused([&] {
    const auto doc =
        swarmmap::world::wbt::parse_wbt(swarmmap::fuzz::as_text(data, size), "fuzz.wbt");
    std::vector<std::string> warnings;
    swarmmap::world::read_wbt_world(doc, warnings);
  });
  return 0;
}
