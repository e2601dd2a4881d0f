#include "viewer/run_topics.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/data_path.hpp"
#include "core/error.hpp"
#include "sim/robot_profile.hpp"
#include "world/gray_image.hpp"
#include "world/load_world.hpp"
#include "world/rasterize.hpp"

namespace swarmmap::viewer {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::int64_t to_ns(double t_s) {
  return static_cast<std::int64_t>(std::llround(t_s * 1e9));
}

json stamp(std::int64_t t_ns) {
  return {{"sec", t_ns / 1000000000}, {"nsec", t_ns % 1000000000}};
}

json pose_json(double x, double y, double yaw) {
  return {{"position", {{"x", x}, {"y", y}, {"z", 0.0}}},
          {"orientation",
           {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2)}, {"w", std::cos(yaw / 2)}}}};
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = line.find(',', start);
    out.push_back(line.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

double parse_double(const std::string& s, const std::string& file, int line) {
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw Error(file, line, fmt::format("'{}' is not a number", s));
  return v;
}

// A ROS map (YAML + PGM, as world::write_ros_map writes them) as a foxglove.Grid at time t.
// Cells: 100 occupied, 0 free, -1 unknown (trinary thresholds 0.65 / 0.196 on p = 1 - v/max).
std::string ros_map_grid(const fs::path& yaml_path, std::int64_t t_ns) {
  const std::string file = yaml_path.string();
  YAML::Node y;
  try {
    y = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw Error(file, e.mark.line + 1, e.msg);
  }
  if (!y["image"] || !y["resolution"] || !y["origin"] || y["origin"].size() < 2)
    throw Error(file, 0, "a ROS map needs image, resolution and origin");
  const double res = y["resolution"].as<double>();
  const double ox = y["origin"][0].as<double>(), oy = y["origin"][1].as<double>();
  const world::GrayImage img =
      world::read_gray_image((yaml_path.parent_path() / y["image"].as<std::string>()).string());
  std::string cells(static_cast<std::size_t>(img.width) * img.height, '\0');
  for (int row = 0; row < img.height; ++row) {
    const int gy = img.height - 1 - row;  // image row 0 is the north edge; grid row 0 the south
    for (int x = 0; x < img.width; ++x) {
      const double p = 1.0 - img.value(x, row);
      const std::int8_t c = p > 0.65 ? 100 : p < 0.196 ? 0 : -1;
      cells[static_cast<std::size_t>(gy) * img.width + x] = static_cast<char>(c);
    }
  }
  const json g{{"timestamp", stamp(t_ns)},
               {"frame_id", "world"},
               {"pose", pose_json(ox, oy, 0.0)},
               {"column_count", img.width},
               {"cell_size", {{"x", res}, {"y", res}}},
               {"row_stride", img.width},
               {"cell_stride", 1},
               {"fields", json::array({{{"name", "occupancy"}, {"offset", 0}, {"type", 2}}})},
               {"data", base64(cells)}};
  return g.dump();
}

GridGeometry ros_map_geometry(const fs::path& yaml_path) {
  const YAML::Node y = YAML::LoadFile(yaml_path.string());
  const world::GrayImage img =
      world::read_gray_image((yaml_path.parent_path() / y["image"].as<std::string>()).string());
  return {y["origin"][0].as<double>(), y["origin"][1].as<double>(), y["resolution"].as<double>(),
          img.width, img.height};
}

// A foxglove.Grid of int8 occupancy cells (-1 unknown, 0 free, 100 occupied) over `g`.
std::string grid_message(const std::string& cells, const GridGeometry& g, std::int64_t t_ns) {
  const json m{{"timestamp", stamp(t_ns)},
               {"frame_id", "world"},
               {"pose", pose_json(g.x0, g.y0, 0.0)},
               {"column_count", g.width},
               {"cell_size", {{"x", g.cell}, {"y", g.cell}}},
               {"row_stride", g.width},
               {"cell_stride", 1},
               {"fields", json::array({{{"name", "occupancy"}, {"offset", 0}, {"type", 2}}})},
               {"data", base64(cells)}};
  return m.dump();
}

// Obstacle points (world frame) as a Grid over `g`: a cell holding a point is occupied (100),
// every other cell unknown (-1), as the runner's map_<robot> files are made.
std::string points_grid(const std::vector<std::array<double, 2>>& pts, const GridGeometry& g,
                        std::int64_t t_ns) {
  std::string cells(static_cast<std::size_t>(g.width) * g.height, static_cast<char>(-1));
  for (const auto& p : pts) {
    const int x = static_cast<int>(std::floor((p[0] - g.x0) / g.cell));
    const int y = static_cast<int>(std::floor((p[1] - g.y0) / g.cell));
    if (x >= 0 && y >= 0 && x < g.width && y < g.height)
      cells[static_cast<std::size_t>(y) * g.width + x] = static_cast<char>(100);
  }
  return grid_message(cells, g, t_ns);
}

json rgba(double r, double g, double b, double a) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}

json xyz(double x, double y) {
  return {{"x", x}, {"y", y}, {"z", 0.0}};
}

// A SceneUpdate line primitive (0 strip, 1 loop, 2 list) in the world frame.
json line_prim(int type, json points, double thickness, json color) {
  return {{"type", type},
          {"pose", pose_json(0, 0, 0)},
          {"thickness", thickness},
          {"scale_invariant", false},
          {"points", std::move(points)},
          {"color", std::move(color)},
          {"colors", json::array()},
          {"indices", json::array()}};
}

json entity(std::int64_t t_ns, const std::string& id, json lines, json cubes = json::array(),
            json metadata = json::array()) {
  return {
      {"timestamp", stamp(t_ns)},  {"frame_id", "world"},      {"id", id},
      {"lifetime", stamp(0)},      {"frame_locked", false},    {"metadata", std::move(metadata)},
      {"lines", std::move(lines)}, {"cubes", std::move(cubes)}};
}

// A whole SceneUpdate; delete_all first removes what this topic drew before (Foxglove keeps
// entities by id until deleted), for topics whose entities come and go (frontiers).
std::string scene(std::int64_t t_ns, json entities, bool delete_all = false) {
  json del = json::array();
  if (delete_all) del.push_back({{"timestamp", stamp(t_ns)}, {"type", 1}, {"id", ""}});
  return json{{"deletions", std::move(del)}, {"entities", std::move(entities)}}.dump();
}

std::string log_message(std::int64_t t_ns, const std::string& kind, const std::string& robot,
                        const std::string& detail, int line_no) {
  const bool warn = kind == "collision" || kind == "emergency_brake";
  const json m{{"timestamp", stamp(t_ns)},
               {"level", warn ? 3 : 2},
               {"message", detail.empty() ? kind : kind + ": " + detail},
               {"name", robot},
               {"file", "events.jsonl"},
               {"line", line_no}};
  return m.dump();
}

// The route message: the first route planned (grey, dashed in the page) and the one followed now
// (orange), each a line strip of world points.
std::string route_message(const std::string& robot, std::int64_t t_ns, json first, json last) {
  return scene(t_ns,
               json::array({entity(
                   t_ns, robot + "/route",
                   json::array({line_prim(0, std::move(first), 0.02, rgba(0.6, 0.6, 0.6, 1.0)),
                                line_prim(0, std::move(last), 0.02, rgba(0.9, 0.4, 0.1, 1.0))}))}));
}

json points_xyz(const json& pts, const std::string& where, int line_no) {
  json out = json::array();
  for (const json& q : pts) {
    if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number())
      throw Error(where, line_no, "a point is [x, y]");
    out.push_back(xyz(q[0].get<double>(), q[1].get<double>()));
  }
  return out;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

WorldGrid world_grid(const std::string& world_path, double cell_m,
                     const world::LoadOptions& options) {
  const world::LoadedWorld lw = world::load_world(world_path, options);
  const world::SourceGrid g = world::rasterize(lw.world, cell_m);
  std::string cells(static_cast<std::size_t>(g.occupied.width()) * g.occupied.height(), '\0');
  for (int y = 0; y < g.occupied.height(); ++y)
    for (int x = 0; x < g.occupied.width(); ++x)
      cells[static_cast<std::size_t>(y) * g.occupied.width() + x] =
          static_cast<char>(g.occupied(x, y) ? 100 : 0);
  WorldGrid w;
  w.geometry = {g.origin.x, g.origin.y, g.resolution_m, g.occupied.width(), g.occupied.height()};
  w.message = grid_message(cells, w.geometry, 0);
  return w;
}

// The records of viewer.jsonl (and a live run's pose and event lines) turned into messages, in
// the order they come: replay (load) and live mode go through this one path, so replay shows
// what live showed. Messages go to `out` by topic; poses and the topology into the RunTopics.
struct RunTopics::Ingest {
  std::map<std::string, int> robot;          // name -> index
  std::map<std::string, GridGeometry> grid;  // a robot's map grid (else default_grid)
  std::optional<GridGeometry> default_grid;  // the world's bounds
  std::optional<GridGeometry> team_grid;     // the merged map's grid (else default_grid)
  struct Points {
    std::vector<std::array<double, 2>> points;
    double map_second = -1;  // floor(t) of the last map message
    bool pending = false;    // points changed since it
    double pending_t = 0;
  };
  std::map<std::string, Points> points;
  std::map<std::string, std::vector<TimedMessage>> out;  // by topic
  std::map<std::string, int> topic_ids;                  // live: topic -> channel id

  const GridGeometry* grid_of(const std::string& r) const {
    const auto it = grid.find(r);
    if (it != grid.end()) return &it->second;
    return default_grid ? &*default_grid : nullptr;
  }

  void map_message(const std::string& r, Points& p, double t) {
    p.pending = false;
    p.map_second = std::floor(t);
    if (const GridGeometry* g = grid_of(r))
      out["/" + r + "/map"].push_back(
          {to_ns(t), std::make_shared<const std::string>(points_grid(p.points, *g, to_ns(t)))});
  }

  void flush() {
    for (auto& [r, p] : points)
      if (p.pending) map_message(r, p, p.pending_t);
  }

  void record(RunTopics& rt, const std::string& line, const std::string& where, int line_no) {
    const json r = json::parse(line, nullptr, false);
    if (r.is_discarded() || !r.is_object() || !r.contains("t_s") || !r["t_s"].is_number() ||
        !r.contains("robot") || !r["robot"].is_string() || !r.contains("kind") ||
        !r["kind"].is_string())
      throw Error(where, line_no, "not a viewer record (t_s, robot, kind)");
    const double t = r["t_s"].get<double>();
    const std::int64_t tn = to_ns(t);
    const std::string name = r["robot"].get<std::string>();
    const std::string kind = r["kind"].get<std::string>();
    rt.end_ns_ = std::max(rt.end_ns_, tn);
    try {
      if (kind == "rays") {
        json pts = json::array();
        for (const json& ray : r.at("rays")) {
          if (!ray.is_array() || ray.size() != 5)
            throw Error(where, line_no, "a ray is [x0,y0,x1,y1,hit]");
          pts.push_back(xyz(ray[0].get<double>(), ray[1].get<double>()));
          pts.push_back(xyz(ray[2].get<double>(), ray[3].get<double>()));
        }
        out["/" + name + "/rays"].push_back(
            {tn,
             std::make_shared<const std::string>(scene(
                 tn, json::array({entity(tn, name + "/rays",
                                         json::array({line_prim(2, std::move(pts), 0.005,
                                                                rgba(1.0, 0.55, 0.0, 0.8))}))})))});
      } else if (kind == "points") {
        Points& p = points[name];
        const std::size_t from = r.at("from").get<std::size_t>();
        if (from > p.points.size())
          throw Error(where, line_no, "points from beyond those recorded");
        p.points.resize(from);
        for (const json& q : r.at("points"))
          p.points.push_back({q.at(0).get<double>(), q.at(1).get<double>()});
        // A map message at most once per simulated second: the first change in each second
        // goes out at once, later ones wait for the next second (or the end).
        if (std::floor(t) != p.map_second) {
          map_message(name, p, t);
        } else {
          p.pending = true;
          p.pending_t = t;
        }
      } else if (kind == "route") {
        out["/" + name + "/route"].push_back(
            {tn, std::make_shared<const std::string>(
                     route_message(name, tn, points_xyz(r.at("first"), where, line_no),
                                   points_xyz(r.at("route"), where, line_no)))});
      } else if (kind == "frontiers") {
        const double cell = r.at("cell_m").get<double>();
        json ents = json::array();
        int k = 0;
        for (const json& f : r.at("frontiers")) {
          const std::string status = f.at("status").get<std::string>();
          const json col = status == "chosen"      ? rgba(0.1, 0.8, 0.2, 0.9)
                           : status == "candidate" ? rgba(0.0, 0.7, 0.9, 0.8)
                                                   : rgba(0.5, 0.5, 0.5, 0.6);
          json cubes = json::array();
          for (const json& c : f.at("cells"))
            cubes.push_back({{"pose", pose_json(c.at(0).get<double>(), c.at(1).get<double>(), 0)},
                             {"size", {{"x", cell}, {"y", cell}, {"z", 0.01}}},
                             {"color", col}});
          ents.push_back(entity(tn, fmt::format("{}/frontier/{}", name, k++), json::array(),
                                std::move(cubes),
                                json::array({{{"key", "status"}, {"value", status}}})));
        }
        const json& goal = r.at("goal");
        if (!goal.is_null()) {
          const double gx = goal.at(0).get<double>(), gy = goal.at(1).get<double>();
          json ring = json::array();
          for (int i = 0; i < 16; ++i) {
            const double a = 2 * std::numbers::pi * i / 16;
            ring.push_back(xyz(gx + 0.06 * std::cos(a), gy + 0.06 * std::sin(a)));
          }
          ents.push_back(
              entity(tn, name + "/goal",
                     json::array({line_prim(1, std::move(ring), 0.015, rgba(0.9, 0.1, 0.7, 1.0))}),
                     json::array(), json::array({{{"key", "goal"}, {"value", "1"}}})));
        }
        out["/" + name + "/frontiers"].push_back(
            {tn, std::make_shared<const std::string>(scene(tn, std::move(ents), true))});
      } else if (kind == "grid") {
        // Run-length cells ("u12f3o1", row 0 the south one) to Grid.data's int8 cells.
        GridGeometry g;
        g.cell = r.at("cell_m").get<double>();
        g.x0 = r.at("origin").at(0).get<double>();
        g.y0 = r.at("origin").at(1).get<double>();
        g.width = r.at("width").get<int>();
        g.height = r.at("height").get<int>();
        if (g.width < 0 || g.height < 0 || !(g.cell > 0))
          throw Error(where, line_no, "a grid's width, height and cell_m");
        const std::string rle = r.at("rle").get<std::string>();
        const std::size_t n = static_cast<std::size_t>(g.width) * g.height;
        std::string cells;
        cells.reserve(n);
        for (std::size_t p = 0; p < rle.size();) {
          const char s = rle[p];
          const char v = s == 'f' ? 0 : s == 'o' ? 100 : s == 'u' ? -1 : 1;
          std::size_t count = 0;
          const auto res = std::from_chars(rle.data() + p + 1, rle.data() + rle.size(), count);
          if (v == 1 || res.ec != std::errc() || count == 0 || count > n - cells.size())
            throw Error(where, line_no, "a grid's rle is runs of u, f or o and a length");
          cells.append(count, v);
          p = static_cast<std::size_t>(res.ptr - rle.data());
        }
        if (cells.size() != n) throw Error(where, line_no, "a grid's rle is not width x height");
        out["/" + name + "/grid"].push_back(
            {tn, std::make_shared<const std::string>(grid_message(cells, g, tn))});
      } else if (kind == "topology") {
        TopologyState s;
        s.t_ns = tn;
        for (const json& n : r.at("nodes")) s.nodes.push_back(n.get<std::string>());
        if (!r.at("fusion").is_null())
          s.fusion = std::array<double, 2>{r["fusion"].at(0).get<double>(),
                                           r["fusion"].at(1).get<double>()};
        for (const json& l : r.at("links")) {
          const int a = l.at(0).get<int>(), b = l.at(1).get<int>();
          const int n = static_cast<int>(s.nodes.size());
          if (a < 0 || b < 0 || a >= n || b >= n) throw Error(where, line_no, "a link's node");
          s.links.push_back({a, b});
        }
        rt.topology_.push_back(std::move(s));
      } else if (kind == "merged") {
        const GridGeometry* g = team_grid ? &*team_grid : default_grid ? &*default_grid : nullptr;
        std::vector<std::array<double, 2>> pts;
        for (const json& q : r.at("points"))
          pts.push_back({q.at(0).get<double>(), q.at(1).get<double>()});
        if (g)
          out["/team/map"].push_back(
              {tn, std::make_shared<const std::string>(points_grid(pts, *g, tn))});
      } else if (kind == "pose") {
        const auto it = robot.find(name);
        const json& v = r.at("pose");
        if (it == robot.end() || !v.is_array() || v.size() != 6)
          throw Error(where, line_no, "a pose of a known robot: [x, y, yaw, est x, y, yaw]");
        PoseSample p;
        p.t_s = t;
        p.true_x = v[0].get<double>(), p.true_y = v[1].get<double>();
        p.true_yaw = v[2].get<double>();
        p.est_x = v[3].get<double>(), p.est_y = v[4].get<double>();
        p.est_yaw = v[5].get<double>();
        rt.poses_[it->second].push_back(p);
      } else if (kind == "event") {
        out["/events"].push_back({tn, std::make_shared<const std::string>(log_message(
                                          tn, r.at("event").get<std::string>(), name,
                                          r.value("detail", ""), r.at("line").get<int>()))});
      }
      // Other kinds: from a newer swarmmap; skipped.
    } catch (const json::exception& e) {
      throw Error(where, line_no, fmt::format("malformed {} record: {}", kind, e.what()));
    }
  }
};

RunTopics::RunTopics() = default;
RunTopics::~RunTopics() = default;
RunTopics::RunTopics(RunTopics&&) noexcept = default;
RunTopics& RunTopics::operator=(RunTopics&&) noexcept = default;

void RunTopics::add_channel(std::string topic, std::string schema, ChannelKind kind, int robot,
                            std::vector<TimedMessage> msgs, bool every) {
  Channel c;
  c.id = static_cast<int>(channels_.size()) + 1;
  c.topic = std::move(topic);
  c.schema_name = std::move(schema);
  c.kind = kind;
  c.robot = robot;
  c.every_message = every;
  channels_.push_back(std::move(c));
  timed_.resize(channels_.size() + 1);
  timed_[channels_.back().id] = std::move(msgs);
}

RunTopics RunTopics::live(const LiveSetup& setup) {
  RunTopics rt;
  rt.live_ = true;
  rt.ingest_ = std::make_unique<Ingest>();
  rt.name_ = setup.name;
  rt.robots_ = setup.robots;
  rt.poses_.resize(rt.robots_.size());
  rt.robot_radius_m_ = setup.robot_radius_m;
  Ingest& in = *rt.ingest_;
  for (int r = 0; r < static_cast<int>(rt.robots_.size()); ++r) in.robot[rt.robots_[r]] = r;
  if (setup.world) {
    in.default_grid = setup.world->geometry;
    rt.add_channel("/world/map", "foxglove.Grid", ChannelKind::Timed, -1,
                   {{0, std::make_shared<const std::string>(setup.world->message)}});
  }
  if (setup.team) rt.add_channel("/team/map", "foxglove.Grid", ChannelKind::Timed, -1);
  if (setup.topology)
    rt.add_channel("/team/topology", "foxglove.SceneUpdate", ChannelKind::Topology, -1);
  rt.add_channel("/events", "foxglove.Log", ChannelKind::Timed, -1, {}, true);
  for (int r = 0; r < static_cast<int>(rt.robots_.size()); ++r) {
    const std::string& n = rt.robots_[r];
    rt.add_channel("/" + n + "/tf", "foxglove.FrameTransform", ChannelKind::TrueTransform, r);
    rt.add_channel("/" + n + "/true_pose", "foxglove.PoseInFrame", ChannelKind::TruePose, r);
    rt.add_channel("/" + n + "/estimated_pose", "foxglove.PoseInFrame", ChannelKind::EstimatedPose,
                   r);
    if (setup.world) rt.add_channel("/" + n + "/map", "foxglove.Grid", ChannelKind::Timed, r);
    if (r < static_cast<int>(setup.grids.size()) && setup.grids[r])
      rt.add_channel("/" + n + "/grid", "foxglove.Grid", ChannelKind::Timed, r);
    rt.add_channel("/" + n + "/route", "foxglove.SceneUpdate", ChannelKind::Timed, r);
    rt.add_channel("/" + n + "/rays", "foxglove.SceneUpdate", ChannelKind::Timed, r);
    if (r < static_cast<int>(setup.frontiers.size()) && setup.frontiers[r])
      rt.add_channel("/" + n + "/frontiers", "foxglove.SceneUpdate", ChannelKind::Timed, r);
  }
  for (const Channel& c : rt.channels_) in.topic_ids[c.topic] = c.id;
  return rt;
}

void RunTopics::ingest(const std::string& line, const std::string& where) {
  if (!ingest_) throw Error(where, 0, "not a live run");
  ingest_->record(*this, line, where, 0);
  drain_ingested();
}

void RunTopics::flush() {
  if (!ingest_) return;
  ingest_->flush();
  drain_ingested();
}

void RunTopics::drain_ingested() {
  for (auto& [topic, msgs] : ingest_->out) {
    const auto id = ingest_->topic_ids.find(topic);
    if (id != ingest_->topic_ids.end()) {
      auto& v = timed_[id->second];
      for (TimedMessage& m : msgs) {
        // Each list stays in time order (records come in time order; this only guards it).
        if (!v.empty() && m.t_ns < v.back().t_ns) m.t_ns = v.back().t_ns;
        v.push_back(std::move(m));
      }
    }
    msgs.clear();
  }
}

RunTopics RunTopics::load(const std::string& run_dir) {
  RunTopics rt;
  const fs::path dir(run_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(run_dir, 0, "not a run directory");

  // The resolved scenario: name, world, robot profiles (for the body radius), the map cell.
  std::string world_path;
  world::LoadOptions world_options;  // a bitmap's size, a Moving AI cell (world: {file: ...})
  double cell_m = 0.05;
  const fs::path resolved = dir / "scenario.resolved.yaml";
  if (fs::exists(resolved, ec)) {
    try {
      const YAML::Node s = YAML::LoadFile(resolved.string());
      if (s["name"]) rt.name_ = s["name"].as<std::string>();
      if (s["world"] && s["world"].IsMap()) {
        const world::WorldSource src = world::read_world_source(
            ConfigNode(s["world"], resolved.string(), "world"), dir.string());
        world_path = src.path;
        world_options = src.options;
      } else if (s["world"]) {
        world_path = s["world"].as<std::string>();
      }
      if (s["outputs"] && s["outputs"]["map_cell_m"])
        cell_m = s["outputs"]["map_cell_m"].as<double>();
      if (s["robots"] && s["robots"].size() > 0 && s["robots"][0]["profile"]) {
        try {
          rt.robot_radius_m_ =
              sim::load_robot_profile_named(s["robots"][0]["profile"].as<std::string>())
                  .description.body_radius_m;
        } catch (const Error& e) {
          rt.warnings_.push_back(std::string("robot profile: ") + e.what());
        }
      }
    } catch (const YAML::Exception& e) {
      throw Error(resolved.string(), e.mark.line + 1, e.msg);
    }
  }
  if (rt.name_.empty()) {
    fs::path a = fs::absolute(dir).lexically_normal();
    if (a.filename().empty()) a = a.parent_path();  // "runs/x/"
    rt.name_ = a.filename().string();
  }

  // trajectory.csv: t_s,robot,true_x_m,true_y_m,true_yaw_rad,est_x_m,est_y_m,est_yaw_rad,...
  const std::string traj = (dir / "trajectory.csv").string();
  std::ifstream in(traj);
  if (!in) throw Error(traj, 0, "cannot read (is this a run directory?)");
  std::string line;
  int line_no = 0;
  std::map<std::string, int> robot_index;
  double last_t = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1) {
      if (line.rfind("t_s,robot,true_x_m", 0) != 0)
        throw Error(traj, 1, "not a trajectory.csv header");
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    if (f.size() < 8) throw Error(traj, line_no, "expected at least 8 columns");
    auto [it, added] = robot_index.try_emplace(f[1], static_cast<int>(rt.robots_.size()));
    if (added) {
      rt.robots_.push_back(f[1]);
      rt.poses_.emplace_back();
    }
    PoseSample p;
    p.t_s = parse_double(f[0], traj, line_no);
    p.true_x = parse_double(f[2], traj, line_no);
    p.true_y = parse_double(f[3], traj, line_no);
    p.true_yaw = parse_double(f[4], traj, line_no);
    p.est_x = parse_double(f[5], traj, line_no);
    p.est_y = parse_double(f[6], traj, line_no);
    p.est_yaw = parse_double(f[7], traj, line_no);
    auto& series = rt.poses_[it->second];
    if (!series.empty() && p.t_s < series.back().t_s)
      throw Error(traj, line_no, "time goes backwards for robot " + f[1]);
    series.push_back(p);
    last_t = std::max(last_t, p.t_s);
  }
  rt.end_ns_ = to_ns(last_t);

  // events.jsonl, and the times the maps and routes appear.
  std::vector<TimedMessage> log;
  std::map<std::string, double> first_share, first_route;
  std::optional<double> fusion_t;
  const std::string events = (dir / "events.jsonl").string();
  std::ifstream ev(events);
  line_no = 0;
  while (ev && std::getline(ev, line)) {
    ++line_no;
    if (line.empty()) continue;
    const json e = json::parse(line, nullptr, false);
    if (e.is_discarded() || !e.is_object() || !e.contains("t_s") || !e["t_s"].is_number())
      throw Error(events, line_no, "not an event object with a numeric t_s");
    const double t = e["t_s"].get<double>();
    const std::string kind = e.value("kind", "");
    const std::string robot = e.value("robot", "");
    if (kind == "share") first_share.try_emplace(robot, t);
    if (kind == "route") first_route.try_emplace(robot, t);
    if (kind == "fusion" && !fusion_t) fusion_t = t;
    log.push_back({to_ns(t), std::make_shared<const std::string>(log_message(
                                 to_ns(t), kind, robot, e.value("detail", ""), line_no))});
    rt.end_ns_ = std::max(rt.end_ns_, to_ns(t));
  }
  std::stable_sort(log.begin(), log.end(),
                   [](const TimedMessage& a, const TimedMessage& b) { return a.t_ns < b.t_ns; });

  // Ground truth from the run's world, on the run's map cell.
  std::optional<WorldGrid> truth;
  if (!world_path.empty()) {
    try {
      // A relative world path is relative to where `swarmmap run` ran: try the current folder,
      // the run directory, then the data folders (the repository beside the binary).
      std::string wp = world_path;
      if (!fs::exists(wp, ec) && fs::path(wp).is_relative()) {
        if (fs::exists(dir / world_path, ec))
          wp = (dir / world_path).string();
        else if (const auto found = find_data_path(world_path))
          wp = *found;
      }
      truth = world_grid(wp, cell_m, world_options);
    } catch (const Error& e) {
      rt.warnings_.push_back(std::string("no ground-truth map: ") + e.what());
    }
  }

  // viewer.jsonl (runner/viewer_recording.hpp): what the viewer records, through the path live
  // mode takes. The robots' maps are drawn on the grids of their map files (else the world's).
  Ingest ing;
  for (int r = 0; r < static_cast<int>(rt.robots_.size()); ++r) {
    ing.robot[rt.robots_[r]] = r;
    const fs::path map = dir / ("map_" + rt.robots_[r] + ".yaml");
    if (fs::exists(map, ec)) ing.grid[rt.robots_[r]] = ros_map_geometry(map);
  }
  if (truth) ing.default_grid = truth->geometry;
  if (fs::exists(dir / "map_team.yaml", ec))
    ing.team_grid = ros_map_geometry(dir / "map_team.yaml");
  const std::string vj = (dir / "viewer.jsonl").string();
  std::ifstream vin(vj);
  line_no = 0;
  while (vin && std::getline(vin, line)) {
    ++line_no;
    if (!line.empty()) ing.record(rt, line, vj, line_no);
  }
  ing.flush();
  auto take = [&](const std::string& topic) {
    auto it = ing.out.find(topic);
    return it == ing.out.end() ? std::vector<TimedMessage>{} : std::move(it->second);
  };

  if (truth)
    rt.add_channel("/world/map", "foxglove.Grid", ChannelKind::Timed, -1,
                   {{0, std::make_shared<const std::string>(truth->message)}});
  if (auto merged = take("/team/map"); !merged.empty())
    rt.add_channel("/team/map", "foxglove.Grid", ChannelKind::Timed, -1, std::move(merged));
  else if (fs::exists(dir / "map_team.yaml", ec))
    rt.add_channel("/team/map", "foxglove.Grid", ChannelKind::Timed, -1,
                   {{to_ns(fusion_t.value_or(last_t)),
                     std::make_shared<const std::string>(
                         ros_map_grid(dir / "map_team.yaml", to_ns(fusion_t.value_or(last_t))))}});
  if (!rt.topology_.empty())
    rt.add_channel("/team/topology", "foxglove.SceneUpdate", ChannelKind::Topology, -1);
  rt.add_channel("/events", "foxglove.Log", ChannelKind::Timed, -1, std::move(log), true);

  for (int r = 0; r < static_cast<int>(rt.robots_.size()); ++r) {
    const std::string& n = rt.robots_[r];
    rt.add_channel("/" + n + "/tf", "foxglove.FrameTransform", ChannelKind::TrueTransform, r);
    rt.add_channel("/" + n + "/true_pose", "foxglove.PoseInFrame", ChannelKind::TruePose, r);
    rt.add_channel("/" + n + "/estimated_pose", "foxglove.PoseInFrame", ChannelKind::EstimatedPose,
                   r);
    const fs::path map = dir / ("map_" + n + ".yaml");
    if (auto maps = take("/" + n + "/map"); !maps.empty()) {
      rt.add_channel("/" + n + "/map", "foxglove.Grid", ChannelKind::Timed, r, std::move(maps));
    } else if (fs::exists(map, ec)) {
      const auto share = first_share.find(n);
      const std::int64_t t = to_ns(share != first_share.end() ? share->second : last_t);
      rt.add_channel("/" + n + "/map", "foxglove.Grid", ChannelKind::Timed, r,
                     {{t, std::make_shared<const std::string>(ros_map_grid(map, t))}});
    }
    if (auto grids = take("/" + n + "/grid"); !grids.empty())
      rt.add_channel("/" + n + "/grid", "foxglove.Grid", ChannelKind::Timed, r, std::move(grids));
    const fs::path route = dir / ("route_" + n + ".csv");
    if (auto routes = take("/" + n + "/route"); !routes.empty()) {
      rt.add_channel("/" + n + "/route", "foxglove.SceneUpdate", ChannelKind::Timed, r,
                     std::move(routes));
    } else if (fs::exists(route, ec)) {
      // Runs recorded before viewer.jsonl held routes: the first and last routes of the file.
      std::ifstream rin(route);
      json first = json::array(), last = json::array();
      int ln = 0;
      while (std::getline(rin, line)) {
        if (++ln == 1 || line.empty()) continue;
        const std::vector<std::string> f = split_csv(line);
        if (f.size() != 3) throw Error(route.string(), ln, "expected route,x_m,y_m");
        (f[0] == "first" ? first : last)
            .push_back(xyz(parse_double(f[1], route.string(), ln),
                           parse_double(f[2], route.string(), ln)));
      }
      const auto at = first_route.find(n);
      const std::int64_t t = to_ns(at != first_route.end() ? at->second : 0.0);
      rt.add_channel("/" + n + "/route", "foxglove.SceneUpdate", ChannelKind::Timed, r,
                     {{t, std::make_shared<const std::string>(route_message(n, t, first, last))}});
    }
    if (auto rays = take("/" + n + "/rays"); !rays.empty())
      rt.add_channel("/" + n + "/rays", "foxglove.SceneUpdate", ChannelKind::Timed, r,
                     std::move(rays));
    if (auto fr = take("/" + n + "/frontiers"); !fr.empty())
      rt.add_channel("/" + n + "/frontiers", "foxglove.SceneUpdate", ChannelKind::Timed, r,
                     std::move(fr));
  }
  return rt;
}

PoseSample RunTopics::pose_at(int robot, double t_s) const {
  const auto& s = poses_.at(static_cast<std::size_t>(robot));
  if (s.empty()) return {};
  auto it = std::upper_bound(s.begin(), s.end(), t_s,
                             [](double t, const PoseSample& p) { return t < p.t_s; });
  if (it == s.begin()) return s.front();
  if (it == s.end()) return s.back();
  const PoseSample& a = *(it - 1);
  const PoseSample& b = *it;
  const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
  auto lerp = [f](double x, double y) { return x + f * (y - x); };
  auto lerp_angle = [f](double x, double y) {
    double d = std::remainder(y - x, 2 * std::numbers::pi);
    return std::remainder(x + f * d, 2 * std::numbers::pi);
  };
  PoseSample p;
  p.t_s = t_s;
  p.true_x = lerp(a.true_x, b.true_x);
  p.true_y = lerp(a.true_y, b.true_y);
  p.true_yaw = f == 0 ? a.true_yaw : lerp_angle(a.true_yaw, b.true_yaw);
  p.est_x = lerp(a.est_x, b.est_x);
  p.est_y = lerp(a.est_y, b.est_y);
  p.est_yaw = f == 0 ? a.est_yaw : lerp_angle(a.est_yaw, b.est_yaw);
  return p;
}

std::shared_ptr<const std::string> RunTopics::state_at(int channel, std::int64_t t_ns) const {
  if (channel < 1 || channel > static_cast<int>(channels_.size())) return nullptr;
  const Channel& c = channels_[channel - 1];
  if (c.kind == ChannelKind::Timed) {
    const auto& v = timed_[channel];
    auto it = std::upper_bound(v.begin(), v.end(), t_ns,
                               [](std::int64_t t, const TimedMessage& m) { return t < m.t_ns; });
    if (it == v.begin()) return nullptr;
    return (it - 1)->json;
  }
  if (c.kind == ChannelKind::Topology) return topology_at(t_ns);
  const PoseSample p = pose_at(c.robot, static_cast<double>(t_ns) * 1e-9);
  json m;
  if (c.kind == ChannelKind::TrueTransform) {
    m = {{"timestamp", stamp(t_ns)},
         {"parent_frame_id", "world"},
         {"child_frame_id", robots_[c.robot]},
         {"translation", {{"x", p.true_x}, {"y", p.true_y}, {"z", 0.0}}},
         {"rotation", pose_json(0, 0, p.true_yaw)["orientation"]}};
  } else {
    const bool truth = c.kind == ChannelKind::TruePose;
    m = {{"timestamp", stamp(t_ns)},
         {"frame_id", "world"},
         {"pose", truth ? pose_json(p.true_x, p.true_y, p.true_yaw)
                        : pose_json(p.est_x, p.est_y, p.est_yaw)}};
  }
  return std::make_shared<const std::string>(m.dump());
}

// The links in force at t, drawn between where their nodes are at t (robots: the true pose
// interpolated at t; the fusion node: where it stands).
std::shared_ptr<const std::string> RunTopics::topology_at(std::int64_t t_ns) const {
  auto it = std::upper_bound(topology_.begin(), topology_.end(), t_ns,
                             [](std::int64_t t, const TopologyState& s) { return t < s.t_ns; });
  if (it == topology_.begin()) return nullptr;
  const TopologyState& s = *(it - 1);
  const double t_s = static_cast<double>(t_ns) * 1e-9;
  std::vector<std::optional<std::array<double, 2>>> at(s.nodes.size());
  for (std::size_t n = 0; n < s.nodes.size(); ++n) {
    if (s.nodes[n] == "fusion" && s.fusion) {
      at[n] = s.fusion;
      continue;
    }
    const auto r = std::find(robots_.begin(), robots_.end(), s.nodes[n]);
    if (r != robots_.end()) {
      const PoseSample p = pose_at(static_cast<int>(r - robots_.begin()), t_s);
      at[n] = std::array<double, 2>{p.true_x, p.true_y};
    }
  }
  json pts = json::array();
  std::string names;
  for (const auto& [a, b] : s.links) {
    if (!at[a] || !at[b]) continue;
    pts.push_back(xyz((*at[a])[0], (*at[a])[1]));
    pts.push_back(xyz((*at[b])[0], (*at[b])[1]));
    names += (names.empty() ? "" : " ") + s.nodes[a] + "-" + s.nodes[b];
  }
  return std::make_shared<const std::string>(scene(
      t_ns, json::array(
                {entity(t_ns, "team/topology",
                        json::array({line_prim(2, std::move(pts), 0.01, rgba(0.3, 0.5, 1.0, 0.7))}),
                        json::array(), json::array({{{"key", "links"}, {"value", names}}}))})));
}

std::vector<const TimedMessage*> RunTopics::between(int channel, std::int64_t from_ns,
                                                    std::int64_t to_ns) const {
  std::vector<const TimedMessage*> out;
  if (channel < 1 || channel > static_cast<int>(channels_.size())) return out;
  const auto& v = timed_[channel];
  auto it = std::upper_bound(v.begin(), v.end(), from_ns,
                             [](std::int64_t t, const TimedMessage& m) { return t < m.t_ns; });
  for (; it != v.end() && it->t_ns <= to_ns; ++it) out.push_back(&*it);
  return out;
}

}  // namespace swarmmap::viewer
