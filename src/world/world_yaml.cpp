#include "world/world_yaml.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/text.hpp"
#include "world/polygon_ops.hpp"

namespace swarmmap::world {
namespace {

constexpr double kMaxCoord = 1e6;  // m; anything larger is a typo, not a world

Vec2 read_vec2(const ConfigNode& n) {
  n.require_sequence(2, 2);
  const auto v = n.as_vector<double>();
  for (double c : v)
    if (std::abs(c) > kMaxCoord) throw n.error(fmt::format("coordinate {} is out of range", c));
  return {v[0], v[1]};
}

Pose2 read_pose(const ConfigNode& n) {
  n.require_sequence(3, 3);
  const auto v = n.as_vector<double>();
  for (int i = 0; i < 2; ++i)
    if (std::abs(v[i]) > kMaxCoord)
      throw n.error(fmt::format("coordinate {} is out of range", v[i]));
  if (std::abs(v[2]) > 4 * kPi) throw n.error(fmt::format("yaw {} rad is out of range", v[2]));
  return {v[0], v[1], wrap_angle(v[2])};
}

std::vector<Vec2> read_points(const ConfigNode& n, std::size_t min_count) {
  n.require_sequence(min_count);
  std::vector<Vec2> out;
  for (const auto& p : n.items()) out.push_back(read_vec2(p));
  return out;
}

Surface read_surface(ConfigNode& n, double default_height) {
  Surface s;
  s.height_m = n.get_in_range("height", default_height, 1e-6, 1e3);
  s.reflectance = n.get_in_range("reflectance", 1.0, 0.0, 1.0);
  return s;
}

void check_name(const ConfigNode& where, std::set<std::string>& seen, const std::string& name,
                const char* what) {
  if (name.empty()) throw where.error(fmt::format("{} name must not be empty", what));
  if (!seen.insert(name).second)
    throw where.error(fmt::format("duplicate {} name {}", what, quote_text(name)));
}

// A misspelt key is reported as such before any "missing key" it causes.
void known_keys(const ConfigNode& n, std::initializer_list<const char*> allowed) {
  n.require_map();
  for (const auto& kv : n.yaml()) {
    const auto key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(a non-scalar key)");
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      const std::vector<std::string> names(allowed.begin(), allowed.end());
      const YAML::Mark m = kv.first.Mark();
      throw Error(n.file(), m.is_null() ? 0 : m.line + 1,
                  fmt::format("unknown key {} in {} (known: {}){}", quote_text(key),
                              n.key_path().empty() ? "the world" : n.key_path(),
                              fmt::join(names, ", "), did_you_mean(key, names)));
    }
  }
}

Arena read_arena(ConfigNode n) {
  known_keys(n, {"center", "size", "wall_thickness", "wall_height"});
  Arena a;
  if (auto c = n.find("center")) a.center = read_vec2(*c);
  auto size = n.at("size");
  const Vec2 s = read_vec2(size);
  if (s.x <= 0 || s.y <= 0) throw size.error("arena size must be positive");
  a.size_x = s.x;
  a.size_y = s.y;
  a.wall_thickness = n.get_in_range("wall_thickness", 0.01, 1e-6, 1e3);
  a.wall_height = n.get_in_range("wall_height", 0.1, 1e-6, 1e3);
  n.finish();
  return a;
}

OrientedBox read_wall(ConfigNode n, int index) {
  known_keys(
      n, {"name", "center", "yaw", "length", "from", "to", "thickness", "height", "reflectance"});
  OrientedBox w;
  w.source_line = n.line();
  w.name = n.get<std::string>("name", fmt::format("wall{}", index));
  const bool has_ends = n.has("from") || n.has("to");
  if (has_ends) {
    if (n.has("center") || n.has("yaw") || n.has("length"))
      throw n.error("give a wall either from/to or center/yaw/length, not both");
    const Vec2 a = read_vec2(n.at("from")), b = read_vec2(n.at("to"));
    if (distance(a, b) <= 0) throw n.error("wall from and to are the same point");
    w.center = (a + b) * 0.5;
    w.yaw = (b - a).angle();
    w.length = distance(a, b);
  } else {
    w.center = read_vec2(n.at("center"));
    w.yaw = wrap_angle(n.get_in_range("yaw", 0.0, -4 * kPi, 4 * kPi));
    w.length = n.get_in_range("length", 1e-6, kMaxCoord);
  }
  w.thickness = n.get_in_range("thickness", 0.1, 1e-6, 1e3);
  w.surface = read_surface(n, 2.4);
  n.finish();
  return w;
}

OrientedBox read_box(ConfigNode n, int index) {
  known_keys(n, {"name", "center", "yaw", "size", "height", "reflectance"});
  OrientedBox b;
  b.source_line = n.line();
  b.name = n.get<std::string>("name", fmt::format("box{}", index));
  b.center = read_vec2(n.at("center"));
  b.yaw = wrap_angle(n.get_in_range("yaw", 0.0, -4 * kPi, 4 * kPi));
  auto size = n.at("size");
  if (size.is_scalar()) {
    b.length = b.thickness = size.as<double>();
  } else {
    const Vec2 s = read_vec2(size);
    b.length = s.x;
    b.thickness = s.y;
  }
  if (!(b.length > 0 && b.thickness > 0)) throw size.error("box size must be positive");
  b.surface = read_surface(n, 0.6);
  n.finish();
  return b;
}

Polygon read_polygon(ConfigNode n, int index) {
  known_keys(n, {"name", "vertices", "height", "reflectance"});
  Polygon p;
  p.source_line = n.line();
  p.name = n.get<std::string>("name", fmt::format("polygon{}", index));
  auto verts = n.at("vertices");
  p.vertices = read_points(verts, 3);
  const double area = signed_area(p.vertices);
  if (std::abs(area) < 1e-12) throw verts.error("polygon has zero area");
  if (area < 0) std::reverse(p.vertices.begin(), p.vertices.end());
  p.surface = read_surface(n, 0.6);
  n.finish();
  return p;
}

Disc read_disc(ConfigNode n, int index) {
  known_keys(n, {"name", "center", "radius", "height", "reflectance"});
  Disc d;
  d.source_line = n.line();
  d.name = n.get<std::string>("name", fmt::format("disc{}", index));
  d.center = read_vec2(n.at("center"));
  d.radius = n.get_in_range("radius", 1e-6, kMaxCoord);
  d.surface = read_surface(n, 0.6);
  n.finish();
  return d;
}

Region read_section(ConfigNode n) {
  known_keys(n, {"name", "rect", "polygon"});
  Region r;
  r.name = n.get<std::string>("name");
  const bool has_rect = n.has("rect"), has_poly = n.has("polygon");
  if (has_rect == has_poly) throw n.error("a section needs exactly one of 'rect' or 'polygon'");
  if (has_rect) {
    auto rect = n.at("rect");
    rect.require_sequence(4, 4);
    const auto v = rect.as_vector<double>();
    if (!(v[2] > v[0] && v[3] > v[1]))
      throw rect.error("rect must be [x_min, y_min, x_max, y_max] with max > min");
    r.polygon = {{v[0], v[1]}, {v[2], v[1]}, {v[2], v[3]}, {v[0], v[3]}};
  } else {
    auto poly = n.at("polygon");
    r.polygon = read_points(poly, 3);
    const double area = signed_area(r.polygon);
    if (std::abs(area) < 1e-12) throw poly.error("section polygon has zero area");
    if (area < 0) std::reverse(r.polygon.begin(), r.polygon.end());
  }
  n.finish();
  return r;
}

StartSet read_start(const std::string& name, const ConfigNode& n) {
  StartSet s;
  s.name = name;
  n.require_sequence(1);
  if (n.item(0).is_sequence()) {
    for (const auto& p : n.items()) s.poses.push_back(read_pose(p));
  } else {
    s.poses.push_back(read_pose(n));
  }
  return s;
}

Goal read_goal(const std::string& name, ConfigNode n) {
  known_keys(n, {"center", "radius"});
  Goal g;
  g.name = name;
  g.center = read_vec2(n.at("center"));
  g.radius = n.get_in_range("radius", 1e-6, kMaxCoord);
  n.finish();
  return g;
}

template <typename F>
void for_each_item(ConfigNode& root, const char* key, F f) {
  auto list = root.find(key);
  if (!list || list->is_null()) return;
  list->require_sequence();
  int i = 0;
  for (auto& item : list->items()) f(item, i++);
}

}  // namespace

World read_world_yaml(ConfigNode root) {
  known_keys(root, {"name", "arena", "walls", "boxes", "polygons", "discs", "sections", "starts",
                    "goals"});
  World w;
  w.source_path = root.file();
  w.name = root.get<std::string>("name", std::filesystem::path(root.file()).stem().string());
  if (auto a = root.find("arena"); a && !a->is_null()) w.arena = read_arena(*a);
  std::set<std::string> obstacle_names;
  for_each_item(root, "walls", [&](ConfigNode& n, int i) {
    w.walls.push_back(read_wall(n, i));
    check_name(n, obstacle_names, w.walls.back().name, "obstacle");
  });
  for_each_item(root, "boxes", [&](ConfigNode& n, int i) {
    w.boxes.push_back(read_box(n, i));
    check_name(n, obstacle_names, w.boxes.back().name, "obstacle");
  });
  for_each_item(root, "polygons", [&](ConfigNode& n, int i) {
    w.polygons.push_back(read_polygon(n, i));
    check_name(n, obstacle_names, w.polygons.back().name, "obstacle");
  });
  for_each_item(root, "discs", [&](ConfigNode& n, int i) {
    w.discs.push_back(read_disc(n, i));
    check_name(n, obstacle_names, w.discs.back().name, "obstacle");
  });
  std::set<std::string> section_names;
  for_each_item(root, "sections", [&](ConfigNode& n, int) {
    w.sections.push_back(read_section(n));
    check_name(n, section_names, w.sections.back().name, "section");
  });
  if (auto starts = root.find("starts"); starts && !starts->is_null()) {
    starts->require_map();
    for (const auto& key : starts->keys()) w.starts.push_back(read_start(key, starts->at(key)));
  }
  if (auto goals = root.find("goals"); goals && !goals->is_null()) {
    goals->require_map();
    for (const auto& key : goals->keys()) w.goals.push_back(read_goal(key, goals->at(key)));
  }
  root.finish();
  return w;
}

World load_world_yaml(const std::string& path) {
  return read_world_yaml(ConfigNode::load_file(path));
}

namespace {
YAML::Node flow_vec(std::initializer_list<double> v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (double x : v) n.push_back(x);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}
void put_surface(YAML::Node& n, const Surface& s) {
  n["height"] = s.height_m;
  if (s.reflectance != 1.0) n["reflectance"] = s.reflectance;
}
}  // namespace

std::string world_to_yaml(const World& w) {
  YAML::Node root(YAML::NodeType::Map);
  root["name"] = w.name;
  if (w.arena) {
    YAML::Node a;
    a["center"] = flow_vec({w.arena->center.x, w.arena->center.y});
    a["size"] = flow_vec({w.arena->size_x, w.arena->size_y});
    a["wall_thickness"] = w.arena->wall_thickness;
    a["wall_height"] = w.arena->wall_height;
    root["arena"] = a;
  } else {
    root["arena"] = YAML::Node(YAML::NodeType::Null);
  }
  auto boxes = [](const std::vector<OrientedBox>& list, bool wall) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& b : list) {
      YAML::Node n;
      n["name"] = b.name;
      n["center"] = flow_vec({b.center.x, b.center.y});
      n["yaw"] = b.yaw;
      if (wall) {
        n["length"] = b.length;
        n["thickness"] = b.thickness;
      } else {
        n["size"] = flow_vec({b.length, b.thickness});
      }
      put_surface(n, b.surface);
      n.SetStyle(YAML::EmitterStyle::Flow);
      seq.push_back(n);
    }
    return seq;
  };
  if (!w.walls.empty()) root["walls"] = boxes(w.walls, true);
  if (!w.boxes.empty()) root["boxes"] = boxes(w.boxes, false);
  if (!w.polygons.empty()) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& p : w.polygons) {
      YAML::Node n, verts(YAML::NodeType::Sequence);
      n["name"] = p.name;
      for (const auto& v : p.vertices) verts.push_back(flow_vec({v.x, v.y}));
      verts.SetStyle(YAML::EmitterStyle::Flow);
      n["vertices"] = verts;
      put_surface(n, p.surface);
      seq.push_back(n);
    }
    root["polygons"] = seq;
  }
  if (!w.discs.empty()) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& d : w.discs) {
      YAML::Node n;
      n["name"] = d.name;
      n["center"] = flow_vec({d.center.x, d.center.y});
      n["radius"] = d.radius;
      put_surface(n, d.surface);
      n.SetStyle(YAML::EmitterStyle::Flow);
      seq.push_back(n);
    }
    root["discs"] = seq;
  }
  if (!w.sections.empty()) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& r : w.sections) {
      YAML::Node n, verts(YAML::NodeType::Sequence);
      n["name"] = r.name;
      for (const auto& v : r.polygon) verts.push_back(flow_vec({v.x, v.y}));
      verts.SetStyle(YAML::EmitterStyle::Flow);
      n["polygon"] = verts;
      seq.push_back(n);
    }
    root["sections"] = seq;
  }
  YAML::Node starts(YAML::NodeType::Map);
  auto pose_node = [](const Pose2& p) { return flow_vec({p.x(), p.y(), p.yaw}); };
  for (const auto& s : w.starts) {
    if (s.poses.size() == 1) {
      starts[s.name] = pose_node(s.poses[0]);
    } else {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (const auto& p : s.poses) seq.push_back(pose_node(p));
      starts[s.name] = seq;
    }
  }
  // Robots placed by the source (a .wbt) keep their poses as starts named after them.
  for (const auto& r : w.robots)
    if (!w.find_start(r.name)) starts[r.name] = pose_node(r.pose);
  if (starts.size() > 0) root["starts"] = starts;
  if (!w.goals.empty()) {
    YAML::Node goals(YAML::NodeType::Map);
    for (const auto& g : w.goals) {
      YAML::Node n;
      n["center"] = flow_vec({g.center.x, g.center.y});
      n["radius"] = g.radius;
      n.SetStyle(YAML::EmitterStyle::Flow);
      goals[g.name] = n;
    }
    root["goals"] = goals;
  }
  return to_yaml_text(root);
}

}  // namespace swarmmap::world
