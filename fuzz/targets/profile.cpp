// A robot profile (docs/robot-profiles.md): body, wheels, motion model, sensors and their tables.
#include "fuzz_support.hpp"
#include "sim/robot_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swarmmap::fuzz::expect_loaded_or_refused([&] {
    swarmmap::sim::parse_robot_profile(swarmmap::fuzz::as_text(data, size), "fuzz.yaml");
  });
  return 0;
}
