#include "runner/run_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/fixed_decimal.hpp"
#include "core/io_error.hpp"
#include "mapping/occupancy_grid_map.hpp"
#include "mapping/workspace_csv.hpp"
#include "report/ros_map_export.hpp"
#include "runner/fused_map_check.hpp"
#include "runner/run_report.hpp"
#include "world/ros_map_writer.hpp"

namespace swarmmap::runner {

namespace fs = std::filesystem;

namespace {

// Fixed, 6 decimals (micrometres, microseconds): the CSV number format, std::to_chars's text
// (core/fixed_decimal.hpp writes it without Ryu's printf path); trajectory.csv is written all
// through a run.
void append_num(std::string& out, double v) {
  char buf[400];  // room for to_chars_fixed6's fallback (1e308 has 309 digits and 6 decimals)
  out.append(buf, to_chars_fixed6(buf, buf + sizeof buf, v));
}

std::string num(double v) {
  std::string s;
  append_num(s, v);
  return s;
}

// "x_m,y_m" then one line per point.
std::string points_csv(const std::vector<Vec2>& points) {
  std::string csv = "x_m,y_m\n";
  for (const Vec2& p : points) {
    append_num(csv, p.x);
    csv += ',';
    append_num(csv, p.y);
    csv += '\n';
  }
  return csv;
}

// Obstacle points (world frame) as a ROS map over the world's bounds: a cell holding a point is
// occupied, every other cell unknown (these maps record obstacles only; free space is not
// estimated yet).
void write_point_map(const std::string& yaml_path, const std::vector<Vec2>& points,
                     const world::World& w, double cell_m) {
  const world::Bounds b = w.bounds();
  const int gw = std::max(1, static_cast<int>(std::ceil((b.max.x - b.min.x) / cell_m)));
  const int gh = std::max(1, static_cast<int>(std::ceil((b.max.y - b.min.y) / cell_m)));
  Grid<world::MapCell> g(gw, gh, world::MapCell::Unknown);
  for (const Vec2& p : points) {
    const int x = static_cast<int>(std::floor((p.x - b.min.x) / cell_m));
    const int y = static_cast<int>(std::floor((p.y - b.min.y) / cell_m));
    if (x >= 0 && y >= 0 && x < gw && y < gh) g(x, y) = world::MapCell::Occupied;
  }
  world::write_ros_map(yaml_path, g, cell_m, b.min);
}

std::string node_series_csv(const eval::RobotMetrics& m) {
  std::string csv =
      "node,t_s,est_arena_x_m,est_arena_y_m,ref_arena_x_m,ref_arena_y_m,thesis_error_pct,"
      "position_error_m,travelled_m,drift_pct\n";
  for (const eval::NodeMetrics& nd : m.node_series)
    csv +=
        fmt::format("{},{},{},{},{},{},{},{},{},{}\n", nd.node, num(nd.time_s),
                    num(nd.estimate_arena.x), num(nd.estimate_arena.y), num(nd.reference_arena.x),
                    num(nd.reference_arena.y), nd.thesis_error_pct ? num(*nd.thesis_error_pct) : "",
                    num(nd.position_error_m), num(nd.travelled_m), num(nd.drift_pct));
  return csv;
}

// The file that marks a directory as a run directory (written first).
constexpr const char* kRunMarker = "scenario.resolved.yaml";

bool is_empty_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::directory_iterator(dir, ec) == fs::directory_iterator();
}

// Removes every entry of dir (not dir itself); IoError naming what could not be removed.
void clear_dir(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    entries.push_back(it->path());
  if (ec) throw IoError(dir.string(), "cannot list the earlier run", ec.value());
  for (const fs::path& e : entries) {
    fs::remove_all(e, ec);
    if (ec) throw IoError(e.string(), "cannot remove the earlier run's file", ec.value());
  }
}

}  // namespace

void RunWriter::check_out_dir(const std::string& out_dir, bool replace_run) {
  if (out_dir.empty()) return;
  const fs::path dir(out_dir);
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st))
    throw Error(out_dir, 0, "the run directory exists and is not a directory");
  if (is_empty_dir(dir)) return;
  if (!fs::exists(dir / kRunMarker, ec))
    throw Error(out_dir, 0,
                "the run directory is not empty and holds no run (no scenario.resolved.yaml): "
                "choose another --out");
  if (!replace_run)
    throw Error(out_dir, 0,
                "the run directory holds an earlier run: --force replaces it, or choose another "
                "--out");
}

RunWriter::RunWriter(std::string out_dir, const Scenario& s) : dir_(std::move(out_dir)) {
  if (dir_.empty()) return;
  // Again, in case the directory changed while the run was validated; replacing an earlier run
  // was allowed (or refused) by the caller's own check_out_dir.
  check_out_dir(dir_, true);
  std::error_code ec;
  if (fs::exists(dir_, ec)) {
    // Empty, or an earlier run to replace.
    if (fs::exists(fs::path(dir_) / kRunMarker, ec)) clear_dir(dir_);
  } else {
    // The top-most directory this run makes (--out a/b/c with no a: a), removed by discard().
    fs::path top = fs::absolute(dir_).lexically_normal();
    while (top.has_relative_path() && !fs::exists(top.parent_path(), ec)) top = top.parent_path();
    fs::create_directories(dir_, ec);
    if (ec) throw IoError(dir_, "cannot create the run directory", ec.value());
    created_ = top.string();
  }
  try {
    write_file_atomic(path(kRunMarker), to_yaml_text(resolved_yaml(s)));
  } catch (...) {
    discard();
    throw;
  }
}

void RunWriter::open_lines() {
  if (dir_.empty()) return;
  trajectory_.emplace(path("trajectory.csv"));
  events_.emplace(path("events.jsonl"));
  trajectory_->line(
      "t_s,robot,true_x_m,true_y_m,true_yaw_rad,est_x_m,est_y_m,est_yaw_rad,gps_x_m,gps_y_m");
}

RunWriter::~RunWriter() = default;

void RunWriter::close_lines() {
  if (trajectory_) trajectory_->close();
  if (events_) events_->close();
  trajectory_.reset();
  events_.reset();
}

void RunWriter::discard() noexcept {
  trajectory_.reset();  // closed, the buffer dropped
  events_.reset();
  if (dir_.empty()) return;
  std::error_code ec;
  if (!created_.empty()) {
    fs::remove_all(created_, ec);
  } else {
    // The directory was empty, or held the earlier run this one has cleared: all it holds now
    // is this run's.
    std::vector<fs::path> entries;
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec))
      entries.push_back(it->path());
    for (const fs::path& e : entries) fs::remove_all(e, ec);
  }
}

std::string RunWriter::path(const std::string& file) const {
  return dir_.empty() ? std::string() : (fs::path(dir_) / file).string();
}

void RunWriter::flush() {
  if (trajectory_) trajectory_->flush();
  if (events_) events_->flush();
}

void RunWriter::drain(eval::Recorder& rec, const std::vector<std::string>& names) {
  const auto& t = rec.trajectory();
  for (; trajectory_written_ < t.size(); ++trajectory_written_) {
    const eval::TrajectorySample& x = t[trajectory_written_];
    line_.clear();
    append_num(line_, x.time_s);
    line_ += ',';
    line_ += names[x.robot];
    for (double v :
         {x.truth.x(), x.truth.y(), x.truth.yaw, x.estimate.x(), x.estimate.y(), x.estimate.yaw}) {
      line_ += ',';
      append_num(line_, v);
    }
    line_ += ',';
    if (x.gps) append_num(line_, x.gps->x);
    line_ += ',';
    if (x.gps) append_num(line_, x.gps->y);
    if (trajectory_) trajectory_->line(line_);
  }
  for (const eval::RecordedEvent& e : rec.take_new_events()) {
    nlohmann::json j{{"t_s", e.time_s},    {"robot", names[e.robot]}, {"kind", e.kind},
                     {"detail", e.detail}, {"x_m", e.where.x},        {"y_m", e.where.y}};
    // A generic payload, in its own object (keys sorted as the line's): absent when empty, so
    // the lines of events without one (every thesis event) stay as they were.
    if (!e.data.empty()) {
      nlohmann::json& d = j["data"];
      d = nlohmann::json::object();
      for (const EventValue& v : e.data.values) {
        if (v.type == EventValue::Type::Text)
          d[v.key] = v.text;
        else if (v.type == EventValue::Type::Integer)
          d[v.key] = v.integer;
        else
          d[v.key] = v.number;
      }
    }
    if (events_) events_->line(j.dump());
  }
}

void RunWriter::finish(const Scenario& s, const RunAssembly& run, const eval::Recorder& rec,
                       const eval::RunMetrics& metrics,
                       const std::vector<NavigationTracker>& trackers, const TeamNetwork& net,
                       const MapCoverage& coverage, const EstimateTrack& estimates) {
  if (dir_.empty()) return;
  const int n = run.robots();
  const world::World& w = run.world();
  const auto& names = run.names;
  const auto& fusion = net.fusion();
  const bool merged = fusion && fusion->answered();
  std::vector<std::vector<Vec2>> points_world;       // each robot's obstacle points, world frame
  std::vector<mapping::WorkspaceMatrix> workspaces;  // the thesis matrix of each robot's points
  for (int i = 0; i < n; ++i) {
    points_world.push_back(trackers[i].to_world(run.agents[i]->obstacle_points()));
    workspaces.push_back(run.agents[i]->workspace());
  }
  for (int i = 0; i < n; ++i) {
    if (s.outputs.node_series)
      write_file_atomic(path("nodes_" + names[i] + ".csv"), node_series_csv(metrics.robots[i]));
    if (s.outputs.workspace) {
      // Points in the world frame (brain frame + start offset), for plots against the map.
      write_file_atomic(path("points_" + names[i] + ".csv"), points_csv(points_world[i]));
      mapping::write_workspace_csv(path("workspace_" + names[i] + ".csv"), workspaces[i].cells);
    }
  }
  // Routes (world frame): the first planned, and the one followed at the end.
  for (int i = 0; i < n; ++i) {
    const agent::Agent& a = *run.agents[i];
    if (!a.navigation().planned) continue;
    std::string csv = "route,x_m,y_m\n";
    for (const Vec2& p : trackers[i].to_world(a.first_route().waypoints))
      csv += fmt::format("first,{},{}\n", num(p.x), num(p.y));
    for (const Vec2& p : trackers[i].to_world(a.route()))
      csv += fmt::format("last,{},{}\n", num(p.x), num(p.y));
    write_file_atomic(path("route_" + names[i] + ".csv"), csv);
  }
  if (s.outputs.maps) {
    // A big team's per-robot maps only on request (outputs.robot_files_up_to).
    for (int i = 0; i < (n <= s.outputs.robot_files_up_to ? n : 0); ++i) {
      const std::string yaml = path("map_" + names[i] + ".yaml");
      if (const auto* g = dynamic_cast<const mapping::OccupancyGridMap*>(&run.agents[i]->map()))
        report::write_cell_state_map(yaml, g->known_snapshot(0), run.offsets[i]);
      else
        write_point_map(yaml, points_world[i], w, s.outputs.map_cell_m);
    }
    if (merged)
      write_point_map(path("map_team.yaml"), fusion->merged().points, w, s.outputs.map_cell_m);
    if (coverage.team())
      report::write_cell_state_map(path("map_team_grid.yaml"), coverage.team()->map);
  }
  if (merged) write_file_atomic(path("merged_points.csv"), points_csv(fusion->merged().points));
  nlohmann::json mj = to_json(metrics);
  // Occupancy-grid robots: the map's score against the truth, and why exploring ended.
  for (const MapCoverage::Robot& r : coverage.robots()) {
    nlohmann::json& jr = mj["robots"][r.index];
    jr["map"] = eval::to_json(r.last, r.coverage);
    const agent::Agent& a = *run.agents[r.index];
    if (const auto& e = a.exploration_end())
      jr["exploration_end"] = {{"reason", e->reason}, {"detail", e->detail}};
    else
      jr["exploration_end"] = {{"reason", "time_up"}, {"detail", "the run ended while exploring"}};
  }
  if (const auto& team = coverage.team()) {
    mj["team"]["map"] = eval::to_json(team->last, team->coverage);
    // Cells explored by more than one robot's own grid, at the end (eval/map_overlap.hpp).
    mj["team"]["map"]["overlap_cells"] = team->overlap.overlap_cells;
    mj["team"]["map"]["overlap_explored_cells"] = team->overlap.explored_cells;
    mj["team"]["map"]["overlap_fraction"] = team->overlap.overlap_fraction;
  }
  // A DSCT team: the last master's fused grid cell by cell against the truth (phantoms of
  // teammates' bodies, docs/team.md), and each robot's area of the merged map.
  if (net.dsct() && coverage.team()) {
    int master = -1;
    for (int i = 0; i < n && master < 0; ++i)
      if (!net.dead(i) && net.team_of(i).node().role() == team::Role::Master &&
          net.team_of(i).fused())
        master = i;
    if (master >= 0) {
      std::vector<double> radius;
      for (const ScenarioRobot& r : s.robots) radius.push_back(r.loaded.description.body_radius_m);
      const FusedMapCheck c = check_fused_map(*net.team_of(master).fused(), run.offsets[master],
                                              coverage.team()->truth, rec.trajectory(), radius);
      mj["team"]["fused_map"] = {{"master", names[master]},
                                 {"known_cells", c.known_cells},
                                 {"occupied_cells", c.occupied_cells},
                                 {"false_occupied_cells", c.false_occupied_cells},
                                 {"phantom_cells", c.phantom_cells}};
    }
  }
  // A DSCT team: each robot's area of the merged map (the cells it explored first).
  std::optional<report::TeamAreaMap> areas;
  if (s.team.protocol == "dsct" && coverage.team()) {
    areas = report::TeamAreaMap{coverage.team()->map, coverage.owners_of_last_map(), names};
    const report::TeamAreaCounts c = report::count_areas(*areas);
    nlohmann::json& ja = mj["team"]["areas"];
    for (int i = 0; i < n; ++i) ja["cells"][names[i]] = c.cells[i];
    ja["explored_cells"] = c.explored;
    ja["unowned_cells"] = c.unowned;
  }
  if (auto f = net.failure_metrics(run)) mj["failures"] = std::move(*f);
  if (auto m = net.merge_metrics(run)) mj["team"]["merging"] = std::move(*m);
  if (!coverage.empty()) write_file_atomic(path("coverage.csv"), coverage.csv());
  write_file_atomic(path("metrics.json"), mj.dump(2) + "\n");
  if (!s.outputs.plots && !s.outputs.report) return;
  std::vector<RobotRunArtifacts> art;
  for (int i = 0; i < n; ++i) {
    const agent::Agent& ag = *run.agents[i];
    RobotRunArtifacts a;
    a.name = names[i];
    a.points_world = std::move(points_world[i]);
    a.workspace = std::move(workspaces[i]);
    if (ag.navigation().planned) {
      const auto& nav = metrics.robots[i].navigation;
      a.navigation = report::RobotNavigationView{names[i],
                                                 trackers[i].to_world(ag.first_route().waypoints),
                                                 trackers[i].to_world(ag.route()),
                                                 trackers[i].driven(),
                                                 nav && nav->goal_reached,
                                                 nav ? nav->end_reason : ""};
      a.navigation_map_world = trackers[i].to_world(ag.navigation_points());
      a.goal = {ag.goal() + run.offsets[i], ag.goal_radius_m()};
    }
    a.estimate = estimates.samples(i);
    art.push_back(std::move(a));
  }
  MapRunArtifacts map_art;
  for (const MapCoverage::Robot& r : coverage.robots()) {
    map_art.coverage.push_back(report::coverage_curve(r.coverage));
    const auto& g = dynamic_cast<const mapping::OccupancyGridMap&>(run.agents[r.index]->map());
    map_art.maps.push_back({names[r.index], &r.truth, g.known_snapshot(1),
                            Pose2(run.offsets[r.index].x, run.offsets[r.index].y, 0.0), r.last,
                            r.coverage.t50_s(), r.coverage.t90_s()});
  }
  if (const auto& team = coverage.team()) {
    map_art.coverage.push_back(report::coverage_curve(team->coverage));
    map_art.maps.push_back({"team", &team->truth, team->map, Pose2(), team->last,
                            team->coverage.t50_s(), team->coverage.t90_s()});
  }
  map_art.team_areas = std::move(areas);
  std::optional<TeamRunArtifacts> team_art;
  if (merged)
    team_art = TeamRunArtifacts{fusion->merged().points,
                                {fusion->merged().goal.center, fusion->merged().goal.radius_m}};
  write_run_report(dir_, s, w, rec, metrics, art, team_art, map_art);
}

}  // namespace swarmmap::runner
