// A world YAML file (docs/world-format.md), parsed and read into a World.
#include "world/world_yaml.hpp"
#include "core/config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swarmmap::fuzz::expect_loaded_or_refused([&] {
    swarmmap::world::read_world_yaml(
        swarmmap::ConfigNode::parse(swarmmap::fuzz::as_text(data, size), "fuzz.yaml"));
  });
  return 0;
}
