// Stage-style bitmap worlds: a PNG or PGM picture whose dark pixels are walls, stretched over a
// size in metres the caller gives (Stage's `size [16 16]`), centred on the origin as Stage does.
#pragma once

#include <string>

#include "world/world.hpp"

namespace swarmmap::world {

struct BitmapOptions {
  double width_m = 0.0;            ///< the picture's width in metres (> 0)
  double height_m = 0.0;           ///< the picture's height in metres (> 0)
  double dark_threshold = 0.5;     ///< a pixel darker than this (0 black .. 1 white) is a wall
  double obstacle_height_m = 0.5;  ///< height of the wall boxes
  /// Stage's floorplan `boundary 1`: an arena wall (one pixel thick) around the picture, so a
  /// picture without a dark border (Stage's cave.png) is closed. Off by default.
  bool boundary = false;
};

/// Error when the sizes are not positive or the pixels are not square within 1 %.
World load_bitmap_world(const std::string& path, const BitmapOptions& opt);

}  // namespace swarmmap::world
