// A scenario file (docs/scenarios.md), read with paths relative to the repository root (so its
// worlds, profiles and scenarios can be named), then resolved as scenario.resolved.yaml is.
#include "runner/scenario.hpp"
#include "core/config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swarmmap::fuzz::expect_loaded_or_refused([&] {
    const auto s = swarmmap::runner::parse_scenario(swarmmap::fuzz::as_text(data, size),
                                                    "fuzz.yaml", SWARMMAP_ROOT "/scenarios");
    swarmmap::to_yaml_text(swarmmap::runner::resolved_yaml(s));
  });
  return 0;
}
