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

struct GridGeometry {
  double x0 = 0, y0 = 0, cell = 0.05;
  int width = 0, height = 0;
};

GridGeometry ros_map_geometry(const fs::path& yaml_path) {
  const YAML::Node y = YAML::LoadFile(yaml_path.string());
  const world::GrayImage img =
      world::read_gray_image((yaml_path.parent_path() / y["image"].as<std::string>()).string());
  return {y["origin"][0].as<double>(), y["origin"][1].as<double>(), y["resolution"].as<double>(),
          img.width, img.height};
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

// What viewer.jsonl recorded for one robot.
struct Recorded {
  std::vector<TimedMessage> rays;  // SceneUpdate line lists
};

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

RunTopics RunTopics::load(const std::string& run_dir) {
  RunTopics rt;
  const fs::path dir(run_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(run_dir, 0, "not a run directory");

  // The resolved scenario: name, world, robot profiles (for the body radius).
  std::string world_path;
  const fs::path resolved = dir / "scenario.resolved.yaml";
  if (fs::exists(resolved, ec)) {
    try {
      const YAML::Node s = YAML::LoadFile(resolved.string());
      if (s["name"]) rt.name_ = s["name"].as<std::string>();
      if (s["world"]) world_path = s["world"].as<std::string>();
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
    const std::string detail = e.value("detail", "");
    if (kind == "share") first_share.try_emplace(robot, t);
    if (kind == "route") first_route.try_emplace(robot, t);
    if (kind == "fusion" && !fusion_t) fusion_t = t;
    const bool warn = kind == "collision" || kind == "emergency_brake";
    const json m{{"timestamp", stamp(to_ns(t))},
                 {"level", warn ? 3 : 2},
                 {"message", detail.empty() ? kind : kind + ": " + detail},
                 {"name", robot},
                 {"file", "events.jsonl"},
                 {"line", line_no}};
    log.push_back({to_ns(t), std::make_shared<const std::string>(m.dump())});
    rt.end_ns_ = std::max(rt.end_ns_, to_ns(t));
  }
  std::stable_sort(log.begin(), log.end(),
                   [](const TimedMessage& a, const TimedMessage& b) { return a.t_ns < b.t_ns; });

  // viewer.jsonl (runner/viewer_recording.hpp): rays and growing obstacle points per robot.
  std::map<std::string, Recorded> recorded;
  std::map<std::string, std::vector<std::array<double, 2>>> points;
  // Per robot, its points after each simulated second that added some (t, points).
  std::map<std::string, std::vector<std::pair<double, std::vector<std::array<double, 2>>>>>
      snapshots;
  const std::string vj = (dir / "viewer.jsonl").string();
  std::ifstream vin(vj);
  line_no = 0;
  while (vin && std::getline(vin, line)) {
    ++line_no;
    if (line.empty()) continue;
    const json r = json::parse(line, nullptr, false);
    if (r.is_discarded() || !r.is_object() || !r.contains("t_s") || !r["t_s"].is_number() ||
        !r.contains("robot") || !r["robot"].is_string() || !r.contains("kind"))
      throw Error(vj, line_no, "not a viewer record (t_s, robot, kind)");
    const double t = r["t_s"].get<double>();
    const std::string robot = r["robot"].get<std::string>();
    const std::string kind = r["kind"].get<std::string>();
    rt.end_ns_ = std::max(rt.end_ns_, to_ns(t));
    if (kind == "rays") {
      json pts = json::array();
      for (const json& ray : r.at("rays")) {
        if (!ray.is_array() || ray.size() != 5)
          throw Error(vj, line_no, "a ray is [x0,y0,x1,y1,hit]");
        pts.push_back({{"x", ray[0]}, {"y", ray[1]}, {"z", 0.0}});
        pts.push_back({{"x", ray[2]}, {"y", ray[3]}, {"z", 0.0}});
      }
      const json line_list{{"type", 2},
                           {"pose", pose_json(0, 0, 0)},
                           {"thickness", 0.005},
                           {"scale_invariant", false},
                           {"points", pts},
                           {"color", {{"r", 1.0}, {"g", 0.55}, {"b", 0.0}, {"a", 0.8}}},
                           {"colors", json::array()},
                           {"indices", json::array()}};
      const json m{{"deletions", json::array()},
                   {"entities", json::array({{{"timestamp", stamp(to_ns(t))},
                                              {"frame_id", "world"},
                                              {"id", robot + "/rays"},
                                              {"lifetime", stamp(0)},
                                              {"frame_locked", false},
                                              {"metadata", json::array()},
                                              {"lines", json::array({line_list})}}})}};
      recorded[robot].rays.push_back({to_ns(t), std::make_shared<const std::string>(m.dump())});
    } else if (kind == "points") {
      auto& p = points[robot];
      const std::size_t from = r.at("from").get<std::size_t>();
      if (from > p.size()) throw Error(vj, line_no, "points from beyond those recorded");
      p.resize(from);
      for (const json& q : r.at("points"))
        p.push_back({q.at(0).get<double>(), q.at(1).get<double>()});
      auto& snaps = snapshots[robot];
      if (!snaps.empty() && std::floor(snaps.back().first) == std::floor(t))
        snaps.back() = {t, p};
      else
        snaps.push_back({t, p});
    }
  }
  auto add = [&](std::string topic, std::string schema, ChannelKind kind, int robot,
                 std::vector<TimedMessage> msgs = {}, bool every = false) {
    Channel c;
    c.id = static_cast<int>(rt.channels_.size()) + 1;
    c.topic = std::move(topic);
    c.schema_name = std::move(schema);
    c.kind = kind;
    c.robot = robot;
    c.every_message = every;
    rt.channels_.push_back(std::move(c));
    rt.timed_.resize(rt.channels_.size() + 1);
    rt.timed_[rt.channels_.back().id] = std::move(msgs);
  };

  // Ground truth from the run's world, on the run's map cell.
  double cell_m = 0.05;
  if (fs::exists(resolved, ec)) {
    const YAML::Node s = YAML::LoadFile(resolved.string());
    if (s["outputs"] && s["outputs"]["map_cell_m"])
      cell_m = s["outputs"]["map_cell_m"].as<double>();
  }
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
      const world::LoadedWorld lw = world::load_world(wp);
      const world::SourceGrid g = world::rasterize(lw.world, cell_m);
      std::string cells(static_cast<std::size_t>(g.occupied.width()) * g.occupied.height(), '\0');
      for (int y = 0; y < g.occupied.height(); ++y)
        for (int x = 0; x < g.occupied.width(); ++x)
          cells[static_cast<std::size_t>(y) * g.occupied.width() + x] =
              static_cast<char>(g.occupied(x, y) ? 100 : 0);
      const json m{{"timestamp", stamp(0)},
                   {"frame_id", "world"},
                   {"pose", pose_json(g.origin.x, g.origin.y, 0.0)},
                   {"column_count", g.occupied.width()},
                   {"cell_size", {{"x", g.resolution_m}, {"y", g.resolution_m}}},
                   {"row_stride", g.occupied.width()},
                   {"cell_stride", 1},
                   {"fields", json::array({{{"name", "occupancy"}, {"offset", 0}, {"type", 2}}})},
                   {"data", base64(cells)}};
      add("/world/map", "foxglove.Grid", ChannelKind::Timed, -1,
          {{0, std::make_shared<const std::string>(m.dump())}});
    } catch (const Error& e) {
      rt.warnings_.push_back(std::string("no ground-truth map: ") + e.what());
    }
  }
  if (fs::exists(dir / "map_team.yaml", ec))
    add("/team/map", "foxglove.Grid", ChannelKind::Timed, -1,
        {{to_ns(fusion_t.value_or(last_t)),
          std::make_shared<const std::string>(
              ros_map_grid(dir / "map_team.yaml", to_ns(fusion_t.value_or(last_t))))}});
  add("/events", "foxglove.Log", ChannelKind::Timed, -1, std::move(log), true);

  for (int r = 0; r < static_cast<int>(rt.robots_.size()); ++r) {
    const std::string& n = rt.robots_[r];
    add("/" + n + "/tf", "foxglove.FrameTransform", ChannelKind::TrueTransform, r);
    add("/" + n + "/true_pose", "foxglove.PoseInFrame", ChannelKind::TruePose, r);
    add("/" + n + "/estimated_pose", "foxglove.PoseInFrame", ChannelKind::EstimatedPose, r);
    const fs::path map = dir / ("map_" + n + ".yaml");
    const auto snaps = snapshots.find(n);
    if (snaps != snapshots.end() && fs::exists(map, ec)) {
      // The map as it grew: the grid geometry of map_<robot>.yaml, the points of viewer.jsonl.
      const GridGeometry g = ros_map_geometry(map);
      std::vector<TimedMessage> msgs;
      for (const auto& [t, pts] : snaps->second)
        msgs.push_back(
            {to_ns(t), std::make_shared<const std::string>(points_grid(pts, g, to_ns(t)))});
      add("/" + n + "/map", "foxglove.Grid", ChannelKind::Timed, r, std::move(msgs));
    } else if (fs::exists(map, ec)) {
      const auto share = first_share.find(n);
      const std::int64_t t = to_ns(share != first_share.end() ? share->second : last_t);
      add("/" + n + "/map", "foxglove.Grid", ChannelKind::Timed, r,
          {{t, std::make_shared<const std::string>(ros_map_grid(map, t))}});
    }
    const fs::path route = dir / ("route_" + n + ".csv");
    if (fs::exists(route, ec)) {
      std::ifstream rin(route);
      json first = json::array(), last = json::array();
      int ln = 0;
      while (std::getline(rin, line)) {
        if (++ln == 1 || line.empty()) continue;
        const std::vector<std::string> f = split_csv(line);
        if (f.size() != 3) throw Error(route.string(), ln, "expected route,x_m,y_m");
        const json p{{"x", parse_double(f[1], route.string(), ln)},
                     {"y", parse_double(f[2], route.string(), ln)},
                     {"z", 0.0}};
        (f[0] == "first" ? first : last).push_back(p);
      }
      const auto at = first_route.find(n);
      const std::int64_t t = to_ns(at != first_route.end() ? at->second : 0.0);
      auto strip = [&](const json& pts, double r_, double g_, double b_) {
        return json{{"type", 0},
                    {"pose", pose_json(0, 0, 0)},
                    {"thickness", 0.02},
                    {"scale_invariant", false},
                    {"points", pts},
                    {"color", {{"r", r_}, {"g", g_}, {"b", b_}, {"a", 1.0}}},
                    {"colors", json::array()},
                    {"indices", json::array()}};
      };
      const json m{
          {"deletions", json::array()},
          {"entities", json::array({{{"timestamp", stamp(t)},
                                     {"frame_id", "world"},
                                     {"id", n + "/route"},
                                     {"lifetime", stamp(0)},
                                     {"frame_locked", false},
                                     {"metadata", json::array()},
                                     {"lines", json::array({strip(first, 0.6, 0.6, 0.6),
                                                            strip(last, 0.9, 0.4, 0.1)})}}})}};
      add("/" + n + "/route", "foxglove.SceneUpdate", ChannelKind::Timed, r,
          {{t, std::make_shared<const std::string>(m.dump())}});
    }
  }
  for (int r = 0; r < static_cast<int>(rt.robots_.size()); ++r) {
    auto it = recorded.find(rt.robots_[r]);
    if (it != recorded.end() && !it->second.rays.empty())
      add("/" + rt.robots_[r] + "/rays", "foxglove.SceneUpdate", ChannelKind::Timed, r,
          std::move(it->second.rays));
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
