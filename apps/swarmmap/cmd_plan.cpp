// `swarmmap plan MAP --from X,Y --to X,Y [...]`: one query on a grid (planning/planner.hpp).
// MAP: a Moving AI .map (cells: x = column, y = file row, row 0 = first line, as in .scen), a
// thesis workspace .csv (cells: x = column, y = row counted from the SOUTH, the file's last line
// being y = 0), random:WxH:DENSITY:SEED (cells, y = 0 south), or any world file load_world
// reads (swarmmap YAML, ROS map YAML, Webots .wbt, .png/.pgm bitmap with --size): then --from and
// --to are metres, and the world is rasterised at --cell-size (default 0.1 m, or the ROS map's
// own resolution). No path is a result (exit 0). An impossible start or goal (outside the grid,
// or on a blocked cell) is bad input as the README says: the status and its reason go to the
// output as usual, one line to stderr, exit 2. time_us is the query alone; setup_us is what
// came before it (reading and rasterising the map, inflating it, the planner's buffers).
#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "mapping/workspace_csv.hpp"
#include "planner_options.hpp"
#include "planning/costmap.hpp"
#include "planning/path_smoothing.hpp"
#include "planning/planner.hpp"
#include "planning/random_map.hpp"
#include "report/route_view.hpp"
#include "world/load_world.hpp"
#include "world/movingai_map.hpp"
#include "world/rasterize.hpp"

namespace swarmmap::cli {
namespace {

// The largest grid plan searches (cells): a planner keeps about 16-40 bytes per cell (search
// records, JPS tables, the costmap), so 2^28 cells (16384 x 16384) stays within a few GiB to
// ~10 GiB; beyond it a query would die in bad_alloc (docs/limits.md).
constexpr long long kMaxPlanCells = 1LL << 28;

struct PlanOptions {
  std::string map;
  std::string from, to;
  std::string algo = "astar";
  int connectivity = 8;
  bool corner_cutting = false;
  bool thesis_start_shift = false;
  double inflate_m = 0;
  double cell_size_m = 0;  // 0: the map kind's default
  double cost_weight = 1.0;
  bool smooth = false;
  std::string json;
  std::string png, png3d;
  std::string size;  // bitmap worlds: "WxH" metres
  std::uint64_t seed = 1;
  double timeout_s = 0;
  planning::AntColonyParams aco;
  planning::ParticleSwarmParams pso;
};

struct LoadedGrid {
  Grid<std::uint8_t> grid;
  double cell_size_m = 1;
  std::string kind;
  planning::GridFrame frame;
  bool metres = false;  // --from/--to are world coordinates (m)
  bool bitmap = false;  // a .png/.pgm world (the only kind --size applies to)
};

// A requested start or goal: the cell, and the point as given (cells or metres).
struct Endpoint {
  planning::Cell cell;
  double x = 0, y = 0;
};

double parse_number(const std::string& s, const std::string& what) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
    throw Error(what + ": " + quote_text(s) + " is not a number");
  return v;
}

Endpoint parse_cell(const std::string& s, const char* flag, const LoadedGrid& g) {
  const auto comma = s.find(',');
  if (comma == std::string::npos)
    throw Error(std::string(flag) + ": expected X,Y, got " + quote_text(s));
  const double x = parse_number(s.substr(0, comma), flag);
  const double y = parse_number(s.substr(comma + 1), flag);
  if (g.metres) {
    if (std::abs(x) > 1e9 || std::abs(y) > 1e9)
      throw Error(std::string(flag) + ": coordinates beyond 1e9 m, got " + quote_text(s));
    return {planning::world_to_cell({x, y}, g.frame), x, y};
  }
  if (x != std::floor(x) || y != std::floor(y) || std::abs(x) > 1e9 || std::abs(y) > 1e9)
    throw Error(std::string(flag) + ": grid coordinates are integer cells, got " + quote_text(s));
  return {{static_cast<int>(x), static_cast<int>(y)}, x, y};
}

// How far v lies outside [lo, hi] (0 inside).
double beyond(double v, double lo, double hi) {
  return v < lo ? lo - v : v > hi ? v - hi : 0.0;
}

// Why a start or goal cannot be used, or "" when it can: outside the grid (by how much, in the
// units it was given in) or on a blocked cell. `shifted`: the thesis shift moved a blocked start
// diagonally until it left the grid.
std::string endpoint_problem(const planning::GridMap& map, const Endpoint& e, const LoadedGrid& g,
                             double inflate_m, bool shifted) {
  const int w = map.width(), h = map.height();
  if (!map.in_bounds(e.cell)) {
    if (g.metres) {
      // The grid covers [origin, origin + size) in metres.
      const double x0 = g.frame.origin.x, y0 = g.frame.origin.y;
      const double x1 = x0 + w * g.cell_size_m, y1 = y0 + h * g.cell_size_m;
      return fmt::format(
          "outside the grid by {:.3f} m in x and {:.3f} m in y (the grid spans x {:.3f} .. {:.3f} "
          "m, y {:.3f} .. {:.3f} m)",
          beyond(e.x, x0, x1), beyond(e.y, y0, y1), x0, x1, y0, y1);
    }
    return fmt::format(
        "outside the grid by {} cells in x and {} cells in y (the grid is {}x{} cells: x 0 .. {}, "
        "y 0 .. {})",
        beyond(e.x, 0, w - 1), beyond(e.y, 0, h - 1), w, h, w - 1, h - 1);
  }
  if (shifted) return "blocked, and the thesis shift (+1, +1) left the grid before a free cell";
  if (!map.passable(e.cell))
    return inflate_m > 0
               ? fmt::format("blocked (an obstacle, or within --inflate {} m of one)", inflate_m)
               : std::string("blocked (an obstacle cell)");
  return {};
}

LoadedGrid load_grid(const PlanOptions& o) {
  LoadedGrid g;
  if (o.map.rfind("random:", 0) == 0) {
    // random:WxH:DENSITY:SEED
    const std::string spec = o.map.substr(7);
    const auto c1 = spec.find(':'), c2 = spec.find(':', c1 == std::string::npos ? 0 : c1 + 1);
    const auto xpos = spec.find('x');
    if (c1 == std::string::npos || c2 == std::string::npos || xpos == std::string::npos ||
        xpos > c1)
      throw Error("MAP: expected random:WxH:DENSITY:SEED, got '" + o.map + "'");
    const double w = parse_number(spec.substr(0, xpos), "random map width");
    const double h = parse_number(spec.substr(xpos + 1, c1 - xpos - 1), "random map height");
    const double density = parse_number(spec.substr(c1 + 1, c2 - c1 - 1), "random map density");
    const double seed = parse_number(spec.substr(c2 + 1), "random map seed");
    if (!o.size.empty()) throw Error("--size: applies to bitmap worlds (.png, .pgm) only");
    if (w != std::floor(w) || h != std::floor(h) || w < 1 || h < 1 || w > 65536 || h > 65536)
      throw Error("MAP: random map width and height must be integers in 1..65536");
    if (w * h > static_cast<double>(kMaxPlanCells))
      throw Error(
          fmt::format("MAP: random map {:.0f} x {:.0f} has {:.3g} cells, more than the "
                      "limit of {} (docs/limits.md)",
                      w, h, w * h, kMaxPlanCells));
    if (seed < 0 || seed != std::floor(seed))
      throw Error("MAP: random map seed must be an integer >= 0");
    g.grid = planning::random_map(int(w), int(h), density, static_cast<std::uint64_t>(seed));
    g.cell_size_m = o.cell_size_m > 0 ? o.cell_size_m : 1.0;
    g.kind = "random";
    g.frame = {{0, 0}, g.cell_size_m, g.grid.height(), false};
    return g;
  }
  const std::string ext = std::filesystem::path(o.map).extension().string();
  if ((ext == ".map" || ext == ".csv") && !o.size.empty())
    throw Error("--size: applies to bitmap worlds (.png, .pgm) only");
  if (ext == ".map") {
    g.grid = world::read_movingai_grid(o.map);
    g.cell_size_m = o.cell_size_m > 0 ? o.cell_size_m : 1.0;
    g.kind = "movingai";
    g.frame = {{0, 0}, g.cell_size_m, g.grid.height(), true};
  } else if (ext == ".csv") {
    g.grid = mapping::read_workspace_csv(o.map);
    g.cell_size_m = o.cell_size_m > 0 ? o.cell_size_m : mapping::kWorkspaceCellSize_m;
    g.kind = "workspace_csv";
    g.frame = {{0, 0}, g.cell_size_m, g.grid.height(), false};
  } else {
    world::LoadOptions lo;
    std::string lower = ext;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    g.bitmap = lower == ".png" || lower == ".pgm";
    if (!o.size.empty() && !g.bitmap)
      throw Error(fmt::format("--size {}: applies to bitmap worlds (.png, .pgm) only, not {}",
                              quote_text(o.size), quote_text(o.map, 200)));
    if (!o.size.empty()) world::parse_size(o.size, lo.bitmap_width_m, lo.bitmap_height_m);
    const world::LoadedWorld lw = world::load_world(o.map, lo);
    double res = o.cell_size_m > 0 ? o.cell_size_m : 0.1;
    if (o.cell_size_m <= 0 && lw.world.source_grid) res = lw.world.source_grid->resolution_m;
    world::SourceGrid sg = world::rasterize(lw.world, res);
    if (sg.file_rows_top_down) {  // keep row 0 south for the planner
      Grid<std::uint8_t> flipped(sg.occupied.width(), sg.occupied.height(), 0);
      for (int y = 0; y < flipped.height(); ++y)
        for (int x = 0; x < flipped.width(); ++x)
          flipped(x, y) = sg.occupied(x, flipped.height() - 1 - y);
      sg.occupied = std::move(flipped);
    }
    g.grid = std::move(sg.occupied);
    g.cell_size_m = sg.resolution_m;
    g.kind = "world";
    g.frame = {sg.origin, sg.resolution_m, g.grid.height(), false};
    g.metres = true;
  }
  return g;
}

int run_plan(const PlanOptions& o) {
  const auto algorithm = planning::parse_algorithm(o.algo);
  if (!algorithm) throw Error("--algo: " + planning::unknown_algorithm_message(o.algo));
  if (o.connectivity != 4 && o.connectivity != 8) throw Error("--connectivity: must be 4 or 8");
  // Options the algorithm would ignore are refused, not dropped in silence.
  const bool graph = *algorithm == planning::Algorithm::Dijkstra ||
                     *algorithm == planning::Algorithm::AStar ||
                     *algorithm == planning::Algorithm::Aco;
  if (o.connectivity == 4 && !graph)
    throw Error(
        fmt::format("--connectivity 4: {} moves 8-connected only (dijkstra, astar and aco "
                    "take 4)",
                    o.algo));
  if (o.corner_cutting && !graph)
    throw Error(fmt::format("--corner-cutting: {} never cuts corners (dijkstra, astar and aco do)",
                            o.algo));
  if (!(o.inflate_m >= 0)) throw Error("--inflate: must be >= 0 (m)");
  if (!(o.cost_weight >= 0)) throw Error("--cost-weight: must be >= 0");
  if (!(o.timeout_s >= 0)) throw Error("--timeout: must be >= 0 (s)");
  const auto t_setup = std::chrono::steady_clock::now();
  const LoadedGrid lg = load_grid(o);
  if (static_cast<long long>(lg.grid.width()) * lg.grid.height() > kMaxPlanCells)
    throw Error(o.map, 0,
                fmt::format("grid {} x {} has more than the {} cells plan searches "
                            "(docs/limits.md)",
                            lg.grid.width(), lg.grid.height(), kMaxPlanCells));

  std::optional<planning::GridMap> map;
  if (o.inflate_m > 0) {
    planning::InflationParams ip;
    ip.cell_size_m = lg.cell_size_m;
    ip.inscribed_radius_m = o.inflate_m;
    ip.inflation_radius_m = o.inflate_m + 3 * lg.cell_size_m;
    ip.cost_scaling_factor = 3.0 / lg.cell_size_m;  // cost falls to 252/e^3 = 13 three cells out
    const auto costmap = planning::inflate(lg.grid, ip);
    map.emplace(lg.grid, costmap, o.cost_weight, lg.cell_size_m);
  } else {
    map.emplace(lg.grid, lg.cell_size_m);
  }

  const Endpoint from = parse_cell(o.from, "--from", lg);
  const Endpoint to = parse_cell(o.to, "--to", lg);
  planning::PlanProblem pr;
  pr.query.start = from.cell;
  pr.query.goal = to.cell;
  pr.query.connectivity =
      o.connectivity == 4 ? planning::Connectivity::Four : planning::Connectivity::Eight;
  pr.query.corner_cutting = o.corner_cutting;
  pr.query.thesis_start_shift = o.thesis_start_shift;
  pr.algorithm = *algorithm;
  pr.aco = o.aco;
  pr.pso = o.pso;
  pr.aco.seed = o.seed;
  pr.pso.seed = o.seed;
  planning::Termination term;
  if (o.timeout_s > 0)
    term = planning::Termination::after(std::chrono::microseconds(std::llround(o.timeout_s * 1e6)));
  planning::Planner planner(*map);
  planner.prepare(pr.algorithm);
  const double setup_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t_setup).count();
  // A goal on a blocked cell is as impossible as one outside the grid (the searches would return
  // the path to the closest reachable cell instead).
  std::string problem, reason;  // an impossible start or goal: the error line and its reason
  planning::PlanResult r;
  if (map->in_bounds(pr.query.goal) && !map->passable(pr.query.goal)) {
    r.status = planning::PlanStatus::InvalidGoal;
    r.start_used = pr.query.start;
  } else {
    r = planner.solve(pr, term);
  }
  if (r.status == planning::PlanStatus::InvalidStart) {
    const bool shifted = o.thesis_start_shift && map->in_bounds(from.cell);
    reason = endpoint_problem(*map, from, lg, o.inflate_m, shifted);
    problem = fmt::format("--from {}: the start is {}", quote_text(o.from), reason);
  } else if (r.status == planning::PlanStatus::InvalidGoal) {
    reason = endpoint_problem(*map, to, lg, o.inflate_m, false);
    problem = fmt::format("--to {}: the goal is {}", quote_text(o.to), reason);
  }
  std::vector<planning::Cell> path = r.path;
  if (o.smooth) {
    path = planning::shortcut_path(*map, path);
    r.stats.length_cells = planning::polyline_length(path);
    r.stats.length_m = r.stats.length_cells * lg.cell_size_m;
  }

  // A summary, never hundreds of cells on one line: the path itself is in --json.
  std::string path_text = fmt::format("{} vertices", path.size());
  if (!path.empty())
    path_text += fmt::format(", {},{} .. {},{}", path.front().x, path.front().y, path.back().x,
                             path.back().y);
  path_text += o.json.empty() ? " (--json FILE for every vertex)" : " (every vertex in --json)";
  // World maps are rasterised from the bounds' corner, so a requested point in metres is in
  // general not a cell centre: the offset of each to its cell's centre is reported.
  std::string offsets;
  double from_offset_m = 0, to_offset_m = 0;
  if (lg.metres) {
    auto offset = [&](const Endpoint& e) {
      const auto c = planning::to_waypoints({e.cell}, lg.frame).front();
      return std::hypot(e.x - c.x, e.y - c.y);
    };
    from_offset_m = offset(from);
    to_offset_m = offset(to);
    offsets = fmt::format("from_offset_m {:.4f}\nto_offset_m {:.4f}\n", from_offset_m, to_offset_m);
  }
  fmt::print(
      "status {}\n{}length_cells {:.6f}\nlength_m {:.6f}\nexpansions {}\ntime_us {:.1f}\n"
      "setup_us {:.1f}\nstart_used {},{}\n{}path {}\n",
      planning::to_string(r.status), problem.empty() ? "" : "reason " + reason + "\n",
      r.stats.length_cells, r.stats.length_m, r.stats.expansions, r.stats.time_us, setup_us,
      r.start_used.x, r.start_used.y, offsets, path_text);
  // --json, --png and --png3d all or none: each is written to its temporary file first and
  // renamed into place only when every one was written (a failed command writes nothing).
  AtomicWriteGroup outputs;
  if (!o.json.empty()) {
    nlohmann::json j;
    j["map"] = o.map;
    j["map_kind"] = lg.kind;
    j["algo"] = o.algo;
    j["status"] = planning::to_string(r.status);
    if (!problem.empty()) j["reason"] = reason;
    j["length_cells"] = r.stats.length_cells;
    j["length_m"] = r.stats.length_m;
    j["expansions"] = r.stats.expansions;
    j["time_us"] = r.stats.time_us;
    j["setup_us"] = setup_us;
    j["start_used"] = {r.start_used.x, r.start_used.y};
    if (lg.metres) {  // distance (m) from each requested point to its cell's centre
      j["from_offset_m"] = from_offset_m;
      j["to_offset_m"] = to_offset_m;
    }
    j["path"] = nlohmann::json::array();
    for (const auto& c : path) j["path"].push_back({c.x, c.y});
    j["waypoints_m"] = nlohmann::json::array();
    for (const auto& w : planning::to_waypoints(path, lg.frame))
      j["waypoints_m"].push_back({w.x, w.y});
    write_file_atomic(o.json, j.dump(2) + "\n");
  }
  if (!o.png.empty() || !o.png3d.empty()) {
    report::RouteView v;
    v.occupancy = &lg.grid;
    // The inflated zone: free in the map, blocked for the planner within --inflate of an
    // obstacle (the zone the route keeps out of).
    Grid<std::uint8_t> inflated;
    if (o.inflate_m > 0) {
      inflated = Grid<std::uint8_t>(lg.grid.width(), lg.grid.height(), 0);
      for (int y = 0; y < lg.grid.height(); ++y)
        for (int x = 0; x < lg.grid.width(); ++x)
          inflated(x, y) = lg.grid(x, y) == 0 && !map->passable({x, y}) ? 1 : 0;
      v.inflated = &inflated;
      v.inflate_m = o.inflate_m;
    }
    v.frame = lg.frame;
    v.path = path;
    v.start = r.start_used;
    v.goal = pr.query.goal;
    v.reached = r.status == planning::PlanStatus::Exact;
    v.title = fmt::format("{}: {}", o.algo, std::filesystem::path(o.map).filename().string());
    v.subtitle = fmt::format("{}  length {:.2f} m  {} expansions", planning::to_string(r.status),
                             r.stats.length_m, r.stats.expansions);
    if (!o.png.empty()) report::render_route_png(v, o.png);
    if (!o.png3d.empty()) report::render_route_3d_png(v, o.png3d);
  }
  outputs.commit();
  if (!problem.empty()) throw Error(problem);  // after the outputs: they hold the status
  return 0;
}

const CommandRegistration reg{
    {"plan", "Plan a path on a grid map (Dijkstra, A*, JPS, Theta*, ACO, PSO)", 300,
     [](CLI::App& app) -> CommandRunner {
       auto o = std::make_shared<PlanOptions>();
       app.add_option("MAP", o->map,
                      "Moving AI .map, workspace .csv, random:WxH:DENSITY:SEED, or a world file")
           ->required();
       app.add_option("--from", o->from,
                      "start X,Y: integer cells (.map, .csv, random) or metres (world files)")
           ->required();
       app.add_option("--to", o->to,
                      "goal X,Y: integer cells (.map, .csv, random) or metres (world files)")
           ->required();
       app.add_option("--algo", o->algo, "dijkstra|astar|jps|thetastar|aco|pso")
           ->capture_default_str();
       app.add_option("--connectivity", o->connectivity, "4 or 8 (dijkstra, astar, aco)")
           ->capture_default_str();
       app.add_flag("--corner-cutting", o->corner_cutting,
                    "allow diagonal moves past a blocked side cell (dijkstra, astar, aco)");
       app.add_flag("--thesis-start-shift", o->thesis_start_shift,
                    "move a blocked start by (+1,+1) until free, as the thesis does");
       app.add_option("--inflate", o->inflate_m, "robot radius (m): inflate obstacles by it")
           ->capture_default_str()
           ->check(number_in(0, 1e6));
       app.add_option("--cost-weight", o->cost_weight,
                      "weight of the inflation cost (with --inflate)")
           ->capture_default_str()
           ->check(number_in(0, 1e6));
       app.add_option("--cell-size,--cell", o->cell_size_m,
                      "cell edge (m); default 1 for .map and random, 0.1 for .csv and worlds")
           ->check(positive_number());
       app.add_flag("--smooth", o->smooth, "line-of-sight shortcutting of the path");
       app.add_option("--timeout", o->timeout_s, "give up after this many seconds (0: never)")
           ->check(number_in(0, 1e6));
       app.add_option("--json", o->json, "write the result as JSON to this file");
       app.add_option("--png", o->png, "write the 2D view (route green, red when partial)");
       app.add_option("--png3d", o->png3d, "write the isometric 3D view (obstacles as boxes)");
       app.add_option("--size", o->size, "bitmap worlds (.png/.pgm): their size WxH in metres");
       app.add_option("--seed", o->seed, "seed for aco and pso")->capture_default_str();
       add_stochastic_planner_options(app, o->aco, o->pso);
       return [o] { return run_plan(*o); };
     }}};

}  // namespace
}  // namespace swarmmap::cli
