// Stage worldfiles (`.world`, the Player/Stage simulator, Vaughan 2008; syntax as the Stage
// manual's "World file" page describes it) read as worlds:
//  - syntax: `#` comments, "strings", words and numbers, tuples `[a b c]`, entities `type ( ... )`
//    nesting entities and `key value` properties, `include "file"`, `define NAME PARENT ( ... )`
//    macros (a chain of defines, each adding or overriding properties and child entities);
//  - a model with a `bitmap` (Stage's `floorplan`, or any define of `model` with one): its
//    picture stretched over `size [x y z]` and centred on `pose [x y z a]` (a in degrees), dark
//    pixels walls (bitmap_world.hpp), `boundary 1` a wall round it (floorplan's default, as the
//    map.inc shipped with Stage sets it);
//  - a `position` model (pioneer2dx, roomba, ... through their defines): a start named after its
//    `name`, at its `pose`; a plain `model` with `obstacle_return` on: a box of its size;
//  - `window` and the global `resolution` (the ray-trace grid) are ignored with a note; the
//    simulation clock settings (interval_sim, speedup, ...) silently.
// An include that is not found is a warning: the common robot types of Stage's own include files
// (pioneer2dx, pioneer3dx, pioneer3at, roomba, create, ...) and floorplan are known without them.
// Anything the reader cannot read is an Error(file, line, what), never guessed.
#pragma once

#include <string>
#include <vector>

#include "world/world.hpp"

namespace swarmmap::world {

struct StageOptions {
  double obstacle_height_m = 0.5;  ///< walls of a floorplan whose size gives no z (m)
};

/// Reads a .world file (and the files it includes, relative to the including file).
World load_stage_world(const std::string& path, const StageOptions& opt,
                       std::vector<std::string>& warnings);
/// The same from text; `name` stands for the file and its folder resolves includes and bitmaps.
World parse_stage_world(const std::string& text, const std::string& name, const StageOptions& opt,
                        std::vector<std::string>& warnings);

}  // namespace swarmmap::world
