// A Stage worldfile (.world): the tokenizer, includes, define chains, models and robot poses.
// Includes and bitmaps resolve relative to the fuzzer's working directory; a missing one is a
// warning or an Error, both of which count as refused.
#include <vector>

#include "fuzz_support.hpp"
#include "world/stage_world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swarmmap::fuzz::expect_loaded_or_refused([&] {
    std::vector<std::string> warnings;
    swarmmap::world::parse_stage_world(swarmmap::fuzz::as_text(data, size), "fuzz.world", {},
                                       warnings);
  });
  return 0;
}
