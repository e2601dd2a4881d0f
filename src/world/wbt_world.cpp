#include "world/wbt_world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "core/error.hpp"
#include "core/text.hpp"
#include "world/wbt_fields.hpp"
#include "world/wbt_geometry.hpp"
#include "world/wbt_robot.hpp"

namespace swarmmap::world {
namespace {

using wbt::Conventions;
using wbt::Node;

// Nodes that only affect the picture: skipped without a word.
const std::set<std::string> kVisualOnly{"Viewpoint",
                                        "Background",
                                        "TexturedBackground",
                                        "TexturedBackgroundLight",
                                        "DirectionalLight",
                                        "PointLight",
                                        "SpotLight",
                                        "Fog",
                                        "Shape",
                                        "CadShape"};
constexpr double kFloorLevel = 1e-3;  // m: an obstacle whose top is this low lies on the floor

// Webots version from "#VRML_SIM R2023a utf8": year * 10 + letter index (R2022a -> 20220).
int version_of(const std::string& header) {
  const auto r = header.find(" R");
  if (r == std::string::npos || r + 6 >= header.size()) return 0;
  const int year = std::atoi(header.substr(r + 2, 4).c_str());
  return year * 10 + (header[r + 6] - 'a');
}

// Robot PROTOs of the Webots library that worlds place (their bodies are inside the PROTO file,
// which is not read): placed as starts. Any other PROTO that sets a Robot's `controller` field
// is one as well.
const std::set<std::string> kRobotProtos{"E-puck",   "E-puck2",          "Thymio2",    "Khepera1",
                                         "Khepera3", "Khepera4",         "Pioneer3dx", "Pioneer3at",
                                         "Elisa3",   "TurtleBot3Burger", "Create",     "Hemisson",
                                         "Koala",    "Rosbot",           "Robotino3",  "Moose"};

struct Reader {
  const wbt::Document& doc;
  Conventions conv;
  std::vector<std::string>& warnings;
  World world;
  Affine3 root;                        // file frame -> ENU
  std::vector<StartSet> proto_starts;  // robot PROTOs (robot_proto)

  void warn(int line, const std::string& what) {
    warnings.push_back(wbt::warning_at(conv, line, what));
  }

  static std::string name_of(const Node& n, const std::string& fallback, const std::string& path) {
    if (!n.def_name.empty()) return n.def_name;
    return wbt::string(n, "name", fallback, path);
  }

  void add_footprints(const Node& owner, const std::vector<wbt::Footprint>& fps, bool as_wall,
                      double reflectance) {
    const std::string name = name_of(owner, owner.type == "Wall" ? "wall" : "solid", conv.path);
    int k = 0;
    for (const auto& f0 : fps) {
      auto f = f0;
      if (f.top_z <= kFloorLevel) {
        warn(f.line,
             fmt::format("{}: geometry lies on the floor (top at z = {:.4g} m): not an obstacle",
                         wbt::describe(owner), f.top_z));
        continue;
      }
      const std::string nm = fps.size() > 1 ? fmt::format("{}/{}", name, k++) : name;
      Surface s;
      s.height_m = f.top_z;
      s.reflectance = reflectance;
      switch (f.kind) {
        case wbt::Footprint::Kind::Box:
          f.box.name = nm;
          f.box.surface = s;
          (as_wall ? world.walls : world.boxes).push_back(f.box);
          break;
        case wbt::Footprint::Kind::Disc:
          f.disc.name = nm;
          f.disc.surface = s;
          world.discs.push_back(f.disc);
          break;
        case wbt::Footprint::Kind::Polygon:
          f.polygon.name = nm;
          f.polygon.surface = s;
          world.polygons.push_back(f.polygon);
          break;
      }
    }
  }

  // Red channel of the first explicit appearance among a Solid's Shape children (Webots
  // infra-red sensors read it as reflectance); 1 when there is none.
  double reflectance_of(const Node& solid) {
    for (const Node* c : wbt::children(solid, "children")) {
      if (c->type != "Shape") continue;
      const Node* app = wbt::child(*c, "appearance");
      if (!app) continue;
      if (app->type == "PBRAppearance") return wbt::vec3(*app, "baseColor", {1, 1, 1}, conv.path).x;
      if (app->type == "Appearance") {
        const Node* mat = wbt::child(*app, "material");
        if (mat) return wbt::vec3(*mat, "diffuseColor", {0.8, 0.8, 0.8}, conv.path).x;
      }
    }
    return 1.0;
  }

  void arena(const Node& n, const Affine3& parent) {
    const Affine3 A = parent * wbt::local_transform(n, conv.path);
    const auto fs = wbt::numbers(n, "floorSize", conv.path);
    if (!fs.empty() && fs.size() != 2)
      throw Error(conv.path, n.field("floorSize")->line,
                  "RectangleArena field 'floorSize': expected 2 numbers");
    const double sx = fs.empty() ? 1.0 : fs[0], sy = fs.empty() ? 1.0 : fs[1];
    const double t = wbt::number(n, "wallThickness", 0.01, conv.path);
    const double h = wbt::number(n, "wallHeight", 0.1, conv.path);
    if (!(sx > 0 && sy > 0 && t > 0 && h > 0))
      throw Error(conv.path, n.line,
                  "RectangleArena: floorSize, wallThickness and wallHeight must be positive");
    // The floor spans local x and y (z up), or x and z in y-up files.
    const Vec3 ax = A.column(0), ay = A.column(conv.up_axis() == 1 ? 2 : 1);
    const double yaw = std::atan2(ax.y, ax.x);
    const double quarter = yaw / (kPi / 2);
    const double len_x = std::hypot(ax.x, ax.y) * sx, len_y = std::hypot(ay.x, ay.y) * sy;
    if (std::abs(quarter - std::round(quarter)) < 1e-4 && !world.arena) {
      Arena a;
      a.center = {A.t.x, A.t.y};
      const bool swap = static_cast<long>(std::llround(quarter)) % 2 != 0;
      a.size_x = swap ? len_y : len_x;
      a.size_y = swap ? len_x : len_y;
      a.wall_thickness = t;
      a.wall_height = h;
      world.arena = a;
      return;
    }
    warn(n.line,
         fmt::format("{}: a second or rotated arena is kept as four walls", wbt::describe(n)));
    for (int side = 0; side < 4; ++side) {
      OrientedBox b;
      b.name = fmt::format("arena{}_{}", world.walls.size(), side);
      const bool ns = side < 2;
      const double off = (ns ? len_y : len_x) / 2 + t / 2;
      const Vec2 dir = Vec2::from_angle(yaw + (ns ? kPi / 2 : 0.0)) * (side % 2 ? -off : off);
      b.center = Vec2{A.t.x, A.t.y} + dir;
      b.yaw = wrap_angle(yaw + (ns ? 0.0 : kPi / 2));
      b.length = ns ? len_x + 2 * t : len_y;
      b.thickness = t;
      b.surface.height_m = h;
      b.source_line = n.line;
      world.walls.push_back(b);
    }
  }

  // The Wall PROTO (apartment_structure): a Box of `size` standing on its translation.
  void wall(const Node& n, const Affine3& parent) {
    const Affine3 A = parent * wbt::local_transform(n, conv.path);
    const Vec3 s = wbt::vec3(n, "size", {1, 0.1, 2.4}, conv.path);
    auto box = std::make_shared<Node>();
    box->type = "Box";
    box->line = n.line;
    box->fields.push_back(
        {"size", wbt::Value{{s.x, s.y, s.z}, {}, {}, {}, false, false, n.line}, n.line});
    const Vec3 lift = conv.up_axis() == 1 ? Vec3{0, s.y / 2, 0} : Vec3{0, 0, s.z / 2};
    std::vector<wbt::Footprint> fps;
    wbt::collect_bounding(*box, A * Affine3::translation(lift), conv, fps, warnings);
    add_footprints(n, fps, true, 1.0);
  }

  // WoodenBox PROTO: a Box of `size` (default 0.6 m cube) centred on its translation.
  void wooden_box(const Node& n, const Affine3& parent) {
    const Affine3 A = parent * wbt::local_transform(n, conv.path);
    const Vec3 s = wbt::vec3(n, "size", {0.6, 0.6, 0.6}, conv.path);
    auto box = std::make_shared<Node>();
    box->type = "Box";
    box->line = n.line;
    box->fields.push_back(
        {"size", wbt::Value{{s.x, s.y, s.z}, {}, {}, {}, false, false, n.line}, n.line});
    std::vector<wbt::Footprint> fps;
    wbt::collect_bounding(*box, A, conv, fps, warnings);
    add_footprints(n, fps, false, 1.0);
  }

  void solid(const Node& n, const Affine3& parent) {
    const Affine3 A = parent * wbt::local_transform(n, conv.path);
    if (const Node* bo = wbt::child(n, "boundingObject")) {
      std::vector<wbt::Footprint> fps;
      wbt::collect_bounding(*bo, A, conv, fps, warnings);
      add_footprints(n, fps, false, reflectance_of(n));
    }
    for (const Node* c : wbt::children(n, "children")) visit(*c, A);
  }

  void robot(const Node& n, const Affine3& parent) {
    const Affine3 A = parent * wbt::local_transform(n, conv.path);
    if (wbt::boolean(n, "supervisor", false, conv.path) && !wbt::child(n, "boundingObject")) {
      bool has_body = false;
      for (const Node* c : wbt::children(n, "children"))
        has_body |= c->type != "Emitter" && c->type != "Receiver";
      if (!has_body) {
        warn(n.line, fmt::format("{}: a supervisor with no body (a world controller): not a robot",
                                 wbt::describe(n)));
        return;
      }
    }
    PlacedRobot r = read_wbt_robot(n, A, conv, warnings);
    std::string base = r.name;
    for (int k = 1; std::any_of(world.robots.begin(), world.robots.end(),
                                [&](const PlacedRobot& o) { return o.name == r.name; });
         ++k)
      r.name = fmt::format("{}#{}", base, k);
    world.robots.push_back(std::move(r));
  }

  // A robot PROTO: its name (the E-puck PROTO's default "e-puck", else the type) and its pose.
  // Since R2022a Webots robots face their +x; older files are read the same way, with a warning.
  void robot_proto(const Node& n, const Affine3& parent) {
    const Affine3 A = parent * wbt::local_transform(n, conv.path);
    const std::string fallback = n.type == "E-puck" ? "e-puck" : n.type;
    std::string name = wbt::string(n, "name", fallback, conv.path);
    const std::string base = name;
    for (int k = 1; std::any_of(proto_starts.begin(), proto_starts.end(),
                                [&](const StartSet& o) { return o.name == name; }) ||
                    std::any_of(world.robots.begin(), world.robots.end(),
                                [&](const PlacedRobot& o) { return o.name == name; });
         ++k)
      name = fmt::format("{}#{}", base, k);
    const Vec3 f = A.column(0);
    proto_starts.push_back({name, {Pose2(A.t.x, A.t.y, wrap_angle(std::atan2(f.y, f.x)))}});
    if (conv.y_up_geometry)
      warn(n.line, fmt::format("{}: a world older than R2022a: its heading is taken as the "
                               "PROTO's +x, check it",
                               wbt::describe(n)));
    warn(n.line, fmt::format("{}: robot PROTO placed as start '{}' (its devices come from the "
                             "scenario's profile{})",
                             wbt::describe(n), name, n.type == "E-puck" ? ", e.g. e-puck" : ""));
  }

  void visit(const Node& n, const Affine3& parent) {
    const std::string& t = n.type;
    if (kVisualOnly.count(t) || t == "WorldInfo") return;
    if (t == "RectangleArena") return arena(n, parent);
    if (t == "Wall") return wall(n, parent);
    if (t == "WoodenBox") return wooden_box(n, parent);
    if (t == "Solid") return solid(n, parent);
    if (t == "Robot") return robot(n, parent);
    if (t == "Transform" || t == "Pose" || t == "Group") {
      const Affine3 A = t == "Group" ? parent : parent * wbt::local_transform(n, conv.path);
      for (const Node* c : wbt::children(n, "children")) visit(*c, A);
      return;
    }
    if (kRobotProtos.count(t) || n.field("controller")) return robot_proto(n, parent);
    warn(n.line, fmt::format("{} is not understood: skipped", wbt::describe(n)));
  }
};

}  // namespace

World read_wbt_world(const wbt::Document& doc, std::vector<std::string>& warnings) {
  Reader r{doc, {}, warnings, {}, {}, {}};
  r.conv.path = doc.path;
  const int version = version_of(doc.header);
  r.conv.y_up_geometry = version > 0 && version < 20220;
  r.conv.nue = r.conv.y_up_geometry;
  for (const auto& n : doc.nodes) {
    if (n->type != "WorldInfo") continue;
    const std::string cs =
        wbt::string(*n, "coordinateSystem", r.conv.nue ? "NUE" : "ENU", doc.path);
    if (cs == "ENU")
      r.conv.nue = false;
    else if (cs == "NUE")
      r.conv.nue = true;
    else
      throw Error(doc.path, n->field("coordinateSystem")->line,
                  fmt::format("WorldInfo coordinateSystem {} is not supported (ENU or NUE)",
                              quote_text(cs)));
  }
  if (r.conv.nue) {
    // NUE -> ENU: east = z, north = x, up = y (a proper rotation).
    r.root.m = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}};
  }
  for (const auto& n : doc.nodes) r.visit(*n, r.root);
  World w = std::move(r.world);
  w.source_path = doc.path;
  w.name = std::filesystem::path(doc.path).stem().string();
  for (const auto& rb : w.robots) w.starts.push_back({rb.name, {rb.pose}});
  for (const auto& st : r.proto_starts) w.starts.push_back(st);
  if (w.robots.size() + r.proto_starts.size() > 1) {
    StartSet all{"robots", {}};
    for (const auto& rb : w.robots) all.poses.push_back(rb.pose);
    for (const auto& st : r.proto_starts) all.poses.push_back(st.poses[0]);
    if (!w.find_start("robots")) w.starts.push_back(all);
  }
  return w;
}

World load_wbt_world(const std::string& path, std::vector<std::string>& warnings) {
  return read_wbt_world(wbt::load_wbt(path), warnings);
}

}  // namespace swarmmap::world
