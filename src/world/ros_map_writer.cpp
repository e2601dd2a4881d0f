#include "world/ros_map_writer.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "core/atomic_file.hpp"

namespace swarmmap::world {

void write_ros_map(const std::string& yaml_path, const Grid<MapCell>& cells, double resolution_m,
                   Vec2 origin) {
  const std::filesystem::path yaml(yaml_path);
  const std::filesystem::path pgm = std::filesystem::path(yaml).replace_extension(".pgm");
  const int w = cells.width(), h = cells.height();
  std::string img = fmt::format("P5\n{} {}\n255\n", w, h);
  img.reserve(img.size() + static_cast<std::size_t>(w) * h);
  for (int row = 0; row < h; ++row) {
    const int y = h - 1 - row;  // the image's first row is the north-most
    for (int x = 0; x < w; ++x) {
      const MapCell c = cells(x, y);
      img += static_cast<char>(c == MapCell::Occupied ? 0 : c == MapCell::Free ? 254 : 205);
    }
  }
  write_file_atomic(pgm.string(), img);
  write_file_atomic(yaml.string(),
                    fmt::format("image: {}\nresolution: {}\norigin: [{}, {}, 0.0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n",
                                pgm.filename().string(), resolution_m, origin.x, origin.y));
}

}  // namespace swarmmap::world
