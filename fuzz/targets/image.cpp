// A map image: the input is read as a PGM (P5 or P2) and as a PNG (libpng), as bitmap worlds
// and ROS maps read theirs.
#include "fuzz_support.hpp"
#include "world/gray_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string pgm = swarmmap::fuzz::write_input(data, size, "image.pgm");
  swarmmap::fuzz::expect_loaded_or_refused([&] { swarmmap::world::read_pgm(pgm); });
  const std::string png = swarmmap::fuzz::write_input(data, size, "image.png");
  swarmmap::fuzz::expect_loaded_or_refused([&] { swarmmap::world::read_png(png); });
  return 0;
}
