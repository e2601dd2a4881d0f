#include "report/team_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "core/error.hpp"

namespace swarmmap::report {

namespace {

Color mix(Color a, Color b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, 1.0};
}

// The robot named "other N" in a protocol event's detail ("other 2 term 3"), or -1.
int other_of(const std::string& detail) {
  const std::size_t p = detail.find("other ");
  if (p == std::string::npos) return -1;
  return std::atoi(detail.c_str() + p + 6);
}

}  // namespace

TeamAreaCounts count_areas(const TeamAreaMap& a) {
  TeamAreaCounts n;
  n.cells.assign(a.robots.size(), 0);
  const mapping::MapGeometry& g = a.map.geometry;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (a.map.cells(x, y) == mapping::CellState::Unknown) continue;
      ++n.explored;
      const int o = a.owner(x, y);
      if (o >= 0 && o < static_cast<int>(n.cells.size()))
        ++n.cells[static_cast<std::size_t>(o)];
      else
        ++n.unowned;
    }
  return n;
}

PixelMapping plot_team_areas(const TeamAreaMap& a, const std::string& title,
                             const std::string& path) {
  const mapping::MapGeometry& g = a.map.geometry;
  if (g.width <= 0 || g.height <= 0) throw Error("team areas plot: the merged map has no cells");
  if (a.owner.width() != g.width || a.owner.height() != g.height)
    throw Error("team areas plot: the owner grid does not match the map");
  const TeamAreaCounts n = count_areas(a);
  Figure fig(1100, 860);
  fig.set_title(title);
  fig.subtitle(
      fmt::format("{:.3f} m cells, world frame; {} known cells, each in the colour of "
                  "the robot that explored it first (dark: occupied)",
                  g.cell_m, n.explored));
  fig.legend_outside(240);
  AxesSpec axes;
  axes.x_min = g.origin_m.x;
  axes.y_min = g.origin_m.y;
  axes.x_max = g.origin_m.x + g.width * g.cell_m;
  axes.y_max = g.origin_m.y + g.height * g.cell_m;
  axes.x_label = "x, world frame (m)";
  axes.y_label = "y, world frame (m)";
  axes.grid_lines = false;
  fig.set_axes(axes);
  for (std::size_t r = 0; r < a.robots.size(); ++r) {
    Grid<std::uint8_t> free(g.width, g.height, 0), occ(g.width, g.height, 0);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        if (a.owner(x, y) != static_cast<int>(r)) continue;
        const mapping::CellState s = a.map.cells(x, y);
        if (s == mapping::CellState::Free) free(x, y) = 1;
        if (s == mapping::CellState::Occupied) occ(x, y) = 1;
      }
    const Color c = colors::categorical(static_cast<int>(r));
    fig.cells(free, g.origin_m, g.cell_m, mix(c, colors::white, 0.55));
    fig.cells(occ, g.origin_m, g.cell_m, mix(c, colors::black, 0.35));
    fig.legend(fmt::format("{}: {} cells", a.robots[r], n.cells[r]), c, LegendKind::Patch);
  }
  const PixelMapping m = fig.mapping();
  fig.write_png(path);
  return m;
}

TeamTopology team_topology(const std::vector<std::string>& robots,
                           const std::vector<eval::RecordedEvent>& events, double end_s) {
  TeamTopology t;
  t.robots = robots;
  t.end_s = end_s;
  const int n = static_cast<int>(robots.size());
  struct State {
    std::string role = "searching";
    int master = -1;
    double since = 0.0;
  };
  std::vector<State> st(static_cast<std::size_t>(n));
  std::vector<std::vector<TopologySpan>> per(static_cast<std::size_t>(n));
  const auto set = [&](int r, double at, const std::string& role, int master) {
    State& s = st[static_cast<std::size_t>(r)];
    if (s.role == role && s.master == master) return;
    if (at > s.since)
      per[static_cast<std::size_t>(r)].push_back({r, s.role, s.master, s.since, at});
    s = {role, master, std::max(at, s.since)};
  };
  for (const eval::RecordedEvent& e : events) {
    if (e.robot < 0 || e.robot >= n) continue;
    const int r = e.robot;
    const bool dead = st[static_cast<std::size_t>(r)].role == "dead";
    if (e.kind == "failure_robot_dies" || e.kind == "failure_master_killed") {
      // Recorded for every robot when it concerns one: the detail names it first.
      if (e.detail.rfind(robots[static_cast<std::size_t>(r)] + " ", 0) == 0 ||
          e.detail.rfind("master " + robots[static_cast<std::size_t>(r)] + " ", 0) == 0)
        set(r, e.time_s, "dead", -1);
    } else if (e.kind == "failure_robot_back") {
      if (e.detail.rfind(robots[static_cast<std::size_t>(r)] + " ", 0) == 0)
        set(r, e.time_s, "searching", -1);
    } else if (dead) {
      continue;
    } else if (e.kind == "team_became_master") {
      set(r, e.time_s, "master", r);
    } else if (e.kind == "team_joined" || e.kind == "team_master_changed") {
      set(r, e.time_s, "member", other_of(e.detail));
    } else if (e.kind == "team_master_lost" || e.kind == "team_stepped_down") {
      set(r, e.time_s, "searching", -1);
    }
  }
  for (int r = 0; r < n; ++r) {
    const State& s = st[static_cast<std::size_t>(r)];
    if (end_s > s.since)
      per[static_cast<std::size_t>(r)].push_back({r, s.role, s.master, s.since, end_s});
    for (const TopologySpan& sp : per[static_cast<std::size_t>(r)]) t.spans.push_back(sp);
  }
  return t;
}

std::string topology_csv(const TeamTopology& t) {
  std::string s = "robot,role,master,from_s,to_s\n";
  for (const TopologySpan& sp : t.spans)
    s += fmt::format("{},{},{},{},{}\n", t.robots[static_cast<std::size_t>(sp.robot)], sp.role,
                     sp.master >= 0 ? t.robots[static_cast<std::size_t>(sp.master)] : "", sp.from_s,
                     sp.to_s);
  return s;
}

PixelMapping plot_team_topology(const TeamTopology& t, const std::string& title,
                                const std::string& path) {
  if (t.robots.empty()) throw Error("team topology plot: no robot");
  const int n = static_cast<int>(t.robots.size());
  Figure fig(1100, std::max(360, 140 + 60 * n));
  fig.set_title(title);
  fig.subtitle(
      "per robot over time: master (tall bar, own colour), member (bar in its master's colour, "
      "a link where it joins), searching (grey line), dead (black)");
  fig.legend_outside(200);
  AxesSpec axes;
  axes.x_min = 0;
  axes.x_max = std::max(t.end_s, 1e-3);
  axes.y_min = -0.7;
  axes.y_max = n - 0.3;
  axes.x_label = "time (s)";
  axes.y_label = "robot (index)";
  axes.equal_aspect = false;
  axes.grid_lines = true;
  fig.set_axes(axes);
  for (const TopologySpan& sp : t.spans) {
    const double y = sp.robot;
    if (sp.role == "master") {
      fig.rectangle({sp.from_s, y - 0.3}, {sp.to_s, y + 0.3}, colors::categorical(sp.robot),
                    colors::black, 0.8);
    } else if (sp.role == "member") {
      const Color c = sp.master >= 0 ? colors::categorical(sp.master) : colors::gray;
      fig.rectangle({sp.from_s, y - 0.12}, {sp.to_s, y + 0.12}, c.with_alpha(0.8), c, 0.5);
      if (sp.master >= 0)
        fig.polyline({{sp.from_s, y}, {sp.from_s, static_cast<double>(sp.master)}},
                     c.with_alpha(0.7), 1.0, true);
    } else if (sp.role == "dead") {
      fig.rectangle({sp.from_s, y - 0.2}, {sp.to_s, y + 0.2}, colors::black, colors::black, 0.5);
    } else {
      fig.polyline({{sp.from_s, y}, {sp.to_s, y}}, colors::gray, 1.5);
    }
  }
  for (int r = 0; r < n; ++r)
    fig.legend(fmt::format("{} (row {})", t.robots[static_cast<std::size_t>(r)], r),
               colors::categorical(r), LegendKind::Patch);
  fig.legend("dead", colors::black, LegendKind::Patch);
  fig.legend("searching", colors::gray, LegendKind::Line);
  const PixelMapping m = fig.mapping();
  fig.write_png(path);
  return m;
}

}  // namespace swarmmap::report
