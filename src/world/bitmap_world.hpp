// Stage-style bitmap worlds: a PNG or PGM picture whose dark pixels are walls, stretched over a
// size in metres the caller gives (Stage's `size [16 16]`), or a resolution in m/pixel (as
// map_server's `resolution`), centred on a point (Stage's `pose`, default the origin).
#pragma once

#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "world/world.hpp"

namespace swarmmap::world {

struct BitmapOptions {
  double width_m = 0.0;       ///< the picture's width in metres (> 0), or 0 with resolution_m
  double height_m = 0.0;      ///< the picture's height in metres (> 0), or 0 with resolution_m
  double resolution_m = 0.0;  ///< m per pixel (> 0) instead of a size; 0 = use the size
  Vec2 center{0.0, 0.0};      ///< where the picture's centre lies (m; Stage's floorplan pose)
  double yaw_rad = 0.0;       ///< the picture turned about its centre (rad); != 0 drops source_grid
  double dark_threshold = 0.5;     ///< a pixel darker than this (0 black .. 1 white) is a wall
  double obstacle_height_m = 0.5;  ///< height of the wall boxes
  /// Stage's floorplan `boundary 1`: an arena wall (one pixel thick) around the picture, so a
  /// picture without a dark border (Stage's cave.png) is closed. Off by default.
  bool boundary = false;
};

/// Error when neither a positive size nor a positive resolution is given, or both are. A size
/// whose aspect differs from the picture's by more than 1 % is what Stage does with it: the
/// picture is stretched. It is resampled (nearest pixel) onto square cells of the finer of the
/// two pixel sizes, and a warning says which way it stretched and which sizes would not.
World load_bitmap_world(const std::string& path, const BitmapOptions& opt,
                        std::vector<std::string>* warnings = nullptr);

}  // namespace swarmmap::world
