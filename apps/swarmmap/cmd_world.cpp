// `swarmmap world FILE [--png OUT] [--info] [--yaml OUT] [--size WxH] [--cell-size M]`: loads any
// world (swarmmap YAML, Webots .wbt, ROS map YAML, PNG/PGM bitmap), prints what was skipped on
// stderr, renders it to PNG, prints a JSON summary (docs/world-format.md lists the keys) and/or
// converts it to the swarmmap YAML format.
#include <fmt/format.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "report/world_view.hpp"
#include "world/load_world.hpp"
#include "world/rasterize.hpp"
#include "world/world_yaml.hpp"

namespace swarmmap::cli {
namespace {

using nlohmann::json;

json xy(Vec2 v) {
  return json::array({v.x, v.y});
}
json pose(const Pose2& p) {
  return {{"x", p.x()}, {"y", p.y()}, {"yaw", p.yaw}};
}

json box_json(const world::OrientedBox& b) {
  return {{"name", b.name},
          {"center", xy(b.center)},
          {"yaw", b.yaw},
          {"length", b.length},
          {"thickness", b.thickness},
          {"height", b.surface.height_m},
          {"reflectance", b.surface.reflectance},
          {"line", b.source_line}};
}

json robot_json(const world::PlacedRobot& r) {
  const auto& d = r.description;
  json sensors = json::array();
  for (const auto& s : d.distance_sensors) {
    json table = json::array();
    for (const auto& row : s.lookup_table) table.push_back({row.distance_m, row.value, row.noise});
    sensors.push_back({{"name", s.name},
                       {"type", swarmmap::to_string(s.type)},
                       {"mount", pose(s.mount)},
                       {"angle_deg", rad2deg(s.mount.yaw)},
                       {"height_m", s.height_m},
                       {"lookup_table", table},
                       {"max_range_m", s.max_range_m()},
                       {"number_of_rays", s.number_of_rays},
                       {"aperture_rad", s.aperture_rad},
                       {"gaussian_width", s.gaussian_width},
                       {"resolution", s.resolution}});
  }
  return {{"name", r.name},
          {"pose", pose(r.pose)},
          {"body_radius_m", d.body_radius_m},
          {"wheel_radius_m", d.wheel_radius_m},
          {"axle_length_m", d.axle_length_m},
          {"max_wheel_speed_rad_s", d.max_wheel_speed_rad_s},
          {"compass", d.compass.present},
          {"gps", d.gps.present},
          {"sensors", sensors}};
}

json info_json(const world::World& w) {
  json j;
  j["name"] = w.name;
  const auto b = w.bounds();
  j["bounds"] = {{"min", xy(b.min)}, {"max", xy(b.max)}};
  if (w.arena)
    j["arena"] = {{"center", xy(w.arena->center)},
                  {"size", {w.arena->size_x, w.arena->size_y}},
                  {"wall_thickness", w.arena->wall_thickness},
                  {"wall_height", w.arena->wall_height}};
  else
    j["arena"] = nullptr;
  j["walls"] = json::array();
  for (const auto& o : w.walls) j["walls"].push_back(box_json(o));
  j["boxes"] = json::array();
  for (const auto& o : w.boxes) j["boxes"].push_back(box_json(o));
  j["polygons"] = json::array();
  for (const auto& p : w.polygons) {
    json v = json::array();
    for (const auto& q : p.vertices) v.push_back(xy(q));
    j["polygons"].push_back({{"name", p.name}, {"vertices", v}, {"height", p.surface.height_m}});
  }
  j["discs"] = json::array();
  for (const auto& d : w.discs)
    j["discs"].push_back({{"name", d.name},
                          {"center", xy(d.center)},
                          {"radius", d.radius},
                          {"height", d.surface.height_m}});
  j["sections"] = json::array();
  for (const auto& s : w.sections) {
    json v = json::array();
    for (const auto& q : s.polygon) v.push_back(xy(q));
    j["sections"].push_back({{"name", s.name}, {"polygon", v}, {"centroid", xy(s.centroid())}});
  }
  j["starts"] = json::object();
  for (const auto& s : w.starts) {
    json poses = json::array();
    for (const auto& p : s.poses) poses.push_back(pose(p));
    j["starts"][s.name] = poses;
  }
  j["goals"] = json::array();
  for (const auto& g : w.goals)
    j["goals"].push_back({{"name", g.name}, {"center", xy(g.center)}, {"radius", g.radius}});
  j["robots"] = json::array();
  for (const auto& r : w.robots) j["robots"].push_back(robot_json(r));
  if (w.source_grid)
    j["source_grid"] = {{"width", w.source_grid->occupied.width()},
                        {"height", w.source_grid->occupied.height()},
                        {"resolution_m", w.source_grid->resolution_m},
                        {"origin", xy(w.source_grid->origin)}};
  else
    j["source_grid"] = nullptr;
  j["free_area_m2"] = world::free_area(w);
  return j;
}

struct WorldArgs {
  std::string file;
  std::string png;
  std::string yaml;
  bool info = false;
  std::string size;
  double resolution = 0.0;
  double cell = 0.0;
};

const CommandRegistration reg{
    {"world", "Load a world (.yaml, .wbt, ROS map, .png/.pgm bitmap); render it or describe it", 50,
     [](CLI::App& app) -> CommandRunner {
       auto a = std::make_shared<WorldArgs>();
       app.add_option("FILE", a->file, "world file")->required();
       app.add_option("--png", a->png, "render the world to this PNG file");
       app.add_option("--yaml", a->yaml,
                      "write the world in the swarmmap YAML format to this file");
       app.add_flag("--info", a->info, "print a JSON summary of the world on stdout");
       app.add_option("--size", a->size,
                      "bitmap worlds: size in metres, WIDTHxHEIGHT (e.g. 16x16)");
       app.add_option("--resolution", a->resolution,
                      "bitmap worlds: metres per pixel instead of --size (as map_server)")
           ->check(positive_number());
       // --cell-size as in plan; --cell, its old name, stays an alias.
       app.add_option("--cell-size,--cell", a->cell,
                      "Moving AI maps: cell edge in metres (default 1; alias --cell)")
           ->check(positive_number());
       return [a] {
         // An option the world's kind has no use for is refused, not ignored.
         const world::LoadOptions opt =
             world::load_options_from_flags(a->file, a->size, a->resolution, a->cell);
         const world::LoadedWorld lw = world::load_world(a->file, opt);
         for (const auto& w : lw.warnings)
           std::fprintf(stderr, "swarmmap: warning: %s\n", w.c_str());
         AtomicWriteGroup outputs;  // --png and --yaml all or none (core/atomic_file.hpp)
         if (!a->png.empty()) report::render_world_png(lw.world, a->png);
         if (!a->yaml.empty()) write_file_atomic(a->yaml, world::world_to_yaml(lw.world));
         outputs.commit();
         // Success is said on stderr (stdout stays the --info JSON alone).
         if (!a->png.empty()) std::fprintf(stderr, "swarmmap: wrote %s\n", a->png.c_str());
         if (!a->yaml.empty()) std::fprintf(stderr, "swarmmap: wrote %s\n", a->yaml.c_str());
         if (a->info) std::fputs((info_json(lw.world).dump(2) + "\n").c_str(), stdout);
         if (a->png.empty() && a->yaml.empty() && !a->info)
           std::fprintf(stderr,
                        "swarmmap: world '%s' loaded (%zu walls, %zu boxes, %zu robots); "
                        "use --info, --png OUT or --yaml OUT\n",
                        lw.world.name.c_str(), lw.world.walls.size(), lw.world.boxes.size(),
                        lw.world.robots.size());
         return 0;
       };
     }}};

}  // namespace
}  // namespace swarmmap::cli
