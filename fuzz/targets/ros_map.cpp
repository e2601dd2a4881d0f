// A ROS map_server YAML (image, resolution, origin, thresholds, mode) beside a valid 4 x 3 PGM
// image, loaded into a World.
#include <vector>

#include "fuzz_support.hpp"
#include "world/ros_map.hpp"

namespace {
// P5, 4 x 3, maxval 255: a free border around two occupied cells.
const std::uint8_t kImage[] = {'P', '5', '\n', '4', ' ', '3', '\n', '2', '5', '5', '\n', 254,
                               254, 254, 254,  254, 0,   0,   254,  254, 254, 254, 254};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string image = swarmmap::fuzz::write_input(kImage, sizeof kImage, "map.pgm");
  (void)image;
  const std::string yaml = swarmmap::fuzz::write_input(data, size, "map.yaml");
  swarmmap::fuzz::expect_loaded_or_refused([&] {
    std::vector<std::string> warnings;
    swarmmap::world::load_ros_map(yaml, swarmmap::world::RosMapOptions{}, warnings);
  });
  return 0;
}
