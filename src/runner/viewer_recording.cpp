#include "runner/viewer_recording.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/fixed_decimal.hpp"
#include "explore/frontier_explorer_agent.hpp"
#include "mapping/occupancy_grid_map.hpp"
#include "mapping/point_map.hpp"

namespace swarmmap::runner {

namespace {

// Fixed, 6 decimals, as trajectory.csv writes numbers (std::to_chars's text).
void num(std::string& out, double v) {
  char buf[400];  // room for to_chars_fixed6's fallback (1e308 has 309 digits and 6 decimals)
  out.append(buf, to_chars_fixed6(buf, buf + sizeof buf, v));
}

void xy(std::string& out, double x, double y) {
  out += '[';
  num(out, x);
  out += ',';
  num(out, y);
  out += ']';
}

void head(std::string& out, double t_s, const std::string& robot, const char* kind) {
  out = "{\"t_s\":";
  num(out, t_s);
  out += ",\"robot\":\"";
  out += robot;  // robot names are scenario identifiers (no quotes or backslashes)
  out += "\",\"kind\":\"";
  out += kind;
  out += '"';
}

const char* status_name(explore::FrontierStatus s) {
  switch (s) {
    case explore::FrontierStatus::Candidate:
      return "candidate";
    case explore::FrontierStatus::Chosen:
      return "chosen";
    case explore::FrontierStatus::Unreachable:
      return "unreachable";
    case explore::FrontierStatus::Beyond:
      return "beyond";
    case explore::FrontierStatus::Blacklisted:
      return "blacklisted";
    case explore::FrontierStatus::GivenUp:
      return "given_up";
    case explore::FrontierStatus::TooSmall:
      return "too_small";
    case explore::FrontierStatus::Enclosed:
      return "enclosed";
  }
  return "?";
}

}  // namespace

ViewerRecording::ViewerRecording(const std::string& path, std::vector<std::string> names,
                                 std::vector<Vec2> offsets, double dt_s, TopologyNodes topology,
                                 LiveOut live)
    : names_(std::move(names)),
      offsets_(std::move(offsets)),
      every_(std::max(1, static_cast<int>(std::lround(kPeriodS / dt_s)))),
      every_grid_(every_ *
                  std::max(1, static_cast<int>(std::lround(kGridPeriodS / (every_ * dt_s))))),
      topo_(topology),
      live_(std::move(live)),
      points_sent_(names_.size(), 0),
      last_point_(names_.size()),
      frontier_choice_(names_.size(), -1),
      grid_version_(names_.size(), 0),
      grid_seen_(names_.size(), false),
      route_seen_(names_.size()),
      points_now_(names_.size(), nullptr),
      points_copy_(names_.size()),
      live_points_(names_.size(), 0),
      live_last_(names_.size()),
      live_last_now_(names_.size()),
      live_state_(3 * names_.size() + 2) {
  if (path.empty()) return;
  f_ = std::make_unique<LineFile>(path);
}

ViewerRecording::~ViewerRecording() = default;

void ViewerRecording::emit(std::string& line) {
  if (f_) {
    line += '\n';
    f_->lines(line);
    line.pop_back();
  }
  if (live_) frame_.lines.push_back(line);
}

void ViewerRecording::step(std::int64_t k, double t_s, const sim::Simulator& sim,
                           const std::vector<std::unique_ptr<agent::Agent>>& agents,
                           const eval::Recorder& rec) {
  if ((!f_ && !live_) || k % every_ != 0) return;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    const int r = static_cast<int>(i);
    const Pose2 body = sim.true_pose(r);
    const auto& specs = sim.description(r).distance_sensors;
    const auto& readings = sim.distance_readings(r);
    if (!readings.empty()) {
      // "rays": [[x0, y0, x1, y1, hit], ...] in the world frame (m).
      head(line_, t_s, names_[i], "rays");
      line_ += ",\"rays\":[";
      for (std::size_t s = 0; s < readings.size() && s < specs.size(); ++s) {
        const Pose2& m = specs[s].mount;
        const double c = std::cos(body.yaw), sn = std::sin(body.yaw);
        const double ox = body.x() + c * m.x() - sn * m.y();
        const double oy = body.y() + sn * m.x() + c * m.y();
        const double yaw = body.yaw + m.yaw;
        const bool hit = readings[s].distance_m.has_value();
        const double d = hit ? *readings[s].distance_m : specs[s].max_range_m();
        if (s) line_ += ',';
        line_ += '[';
        num(line_, ox);
        line_ += ',';
        num(line_, oy);
        line_ += ',';
        num(line_, ox + std::cos(yaw) * d);
        line_ += ',';
        num(line_, oy + std::sin(yaw) * d);
        line_ += hit ? ",1]" : ",0]";
      }
      line_ += "]}";
      emit(line_);
    }
    // A grid robot's map is its `grid` record (occupied cells included): its obstacle list,
    // rebuilt in scan order, would be recorded whole almost every period (tens of MB a minute).
    if (!has_grid(*agents[i])) {
      take_points(i, *agents[i]);
      if (f_) write_points(i, t_s, *points_now_[i]);
    }
    write_frontiers(i, t_s, *agents[i]);
    write_route(i, t_s, *agents[i]);
    if (k % every_grid_ == 0) write_grid(i, t_s, *agents[i]);
  }
  if (topo_.record) write_topology(t_s, sim);
  if (live_) send_live(t_s, rec);
}

void ViewerRecording::take_points(std::size_t i, const agent::Agent& agent) {
  // The thesis point map's own list, read in place: a copy every period made an hour's run
  // (half a million points) copy tens of gigabytes and spend seconds in page faults.
  if (const auto* pm = dynamic_cast<const mapping::PointMap*>(&agent.map())) {
    points_now_[i] = &pm->points();
    return;
  }
  points_copy_[i] = agent.obstacle_points();
  points_now_[i] = &points_copy_[i];
}

bool ViewerRecording::has_grid(const agent::Agent& agent) {
  return dynamic_cast<const mapping::OccupancyGridMap*>(&agent.map()) != nullptr;
}

void ViewerRecording::write_points(std::size_t i, double t_s, const std::vector<Vec2>& pts) {
  std::size_t from = points_sent_[i];
  // The list normally only grows; if it was rebuilt, record it whole again.
  if (pts.size() < from ||
      (from > 0 && (pts[from - 1].x != last_point_[i].x || pts[from - 1].y != last_point_[i].y)))
    from = 0;
  if (pts.size() == from) return;
  head(line_, t_s, names_[i], "points");
  line_ += ",\"from\":";
  line_ += std::to_string(from);
  line_ += ",\"points\":[";
  for (std::size_t p = from; p < pts.size(); ++p) {
    if (p > from) line_ += ',';
    xy(line_, pts[p].x + offsets_[i].x, pts[p].y + offsets_[i].y);
  }
  line_ += "]}\n";
  f_->lines(line_);
  points_sent_[i] = pts.size();
  last_point_[i] = pts.back();
}

// A frontier explorer's frontiers of its last choice and its goal, in the world frame, written
// when it made a new choice (or ended).
void ViewerRecording::write_frontiers(std::size_t i, double t_s, const agent::Agent& agent) {
  const auto* fa = dynamic_cast<const explore::FrontierExplorerAgent*>(agent.explorer());
  if (!fa) return;
  const explore::FrontierExplorer& fe = fa->frontier_explorer();
  const int choices = fe.stats().choices + (fe.done() ? 1 : 0);
  if (choices == frontier_choice_[i]) return;
  frontier_choice_[i] = choices;
  const Vec2 o = offsets_[i];
  const mapping::MapGeometry& g = fe.geometry();
  head(line_, t_s, names_[i], "frontiers");
  line_ += ",\"cell_m\":";
  num(line_, g.cell_m);
  line_ += ",\"goal\":";
  const std::vector<explore::Frontier> fs = fe.frontiers();
  const auto chosen = std::find_if(fs.begin(), fs.end(), [](const explore::Frontier& f) {
    return f.status == explore::FrontierStatus::Chosen;
  });
  if (chosen != fs.end() && chosen->has_goal && !fe.done())
    xy(line_, chosen->goal_m.x + o.x, chosen->goal_m.y + o.y);
  else
    line_ += "null";
  line_ += ",\"frontiers\":[";
  for (std::size_t f = 0; f < fs.size(); ++f) {
    if (f) line_ += ',';
    line_ += "{\"status\":\"";
    line_ += status_name(fs[f].status);
    line_ += "\",\"centroid\":";
    xy(line_, fs[f].centroid_m.x + o.x, fs[f].centroid_m.y + o.y);
    line_ += ",\"cells\":[";
    for (std::size_t c = 0; c < fs[f].cells.size(); ++c) {
      if (c) line_ += ',';
      const Vec2 p = g.center(fs[f].cells[c].x, fs[f].cells[c].y);
      xy(line_, p.x + o.x, p.y + o.y);
    }
    line_ += "]}";
  }
  line_ += "]}";
  emit(line_);
  if (live_) live_state_[i] = line_;
}

// The first route planned and the route followed now (world frame), written when either changes.
void ViewerRecording::write_route(std::size_t i, double t_s, const agent::Agent& agent) {
  const std::vector<Vec2>& first = agent.first_route().waypoints;
  const std::vector<Vec2>& now = agent.route();
  if (first.empty() && now.empty()) return;
  RouteSeen seen{first.size(), now.size(), now.empty() ? Vec2{} : now.front(),
                 now.empty() ? Vec2{} : now.back()};
  if (seen == route_seen_[i]) return;
  route_seen_[i] = seen;
  const Vec2 o = offsets_[i];
  auto list = [&](const std::vector<Vec2>& pts) {
    line_ += '[';
    for (std::size_t p = 0; p < pts.size(); ++p) {
      if (p) line_ += ',';
      xy(line_, pts[p].x + o.x, pts[p].y + o.y);
    }
    line_ += ']';
  };
  head(line_, t_s, names_[i], "route");
  line_ += ",\"first\":";
  list(first);
  line_ += ",\"route\":";
  list(now);
  line_ += '}';
  emit(line_);
  if (live_) live_state_[names_.size() + i] = line_;
}

// An occupancy-grid robot's belief over every cell it ever updated (the cells of
// map_<robot>.pgm), world frame, written when the grid changed since the last record. Cells row
// by row from the south-west, run-length encoded: "u" unknown, "f" free, "o" occupied, each
// followed by its run's length ("u12f3o1").
void ViewerRecording::write_grid(std::size_t i, double t_s, const agent::Agent& agent) {
  const auto* g = dynamic_cast<const mapping::OccupancyGridMap*>(&agent.map());
  if (!g || g->known_box().empty()) return;
  const std::uint64_t v = g->version();
  if (grid_seen_[i] && v == grid_version_[i]) return;
  grid_seen_[i] = true;
  grid_version_[i] = v;
  const mapping::CellStateGrid snap = g->known_snapshot(0);
  const mapping::MapGeometry& geo = snap.geometry;
  head(line_, t_s, names_[i], "grid");
  line_ += ",\"cell_m\":";
  num(line_, geo.cell_m);
  line_ += ",\"origin\":";
  xy(line_, geo.origin_m.x + offsets_[i].x, geo.origin_m.y + offsets_[i].y);
  line_ += ",\"width\":" + std::to_string(geo.width) + ",\"height\":" + std::to_string(geo.height) +
           ",\"rle\":\"";
  const std::size_t n = static_cast<std::size_t>(geo.width) * geo.height;
  const mapping::CellState* c = snap.cells.data();
  for (std::size_t p = 0; p < n;) {
    std::size_t q = p + 1;
    while (q < n && c[q] == c[p]) ++q;
    line_ += c[p] == mapping::CellState::Free       ? 'f'
             : c[p] == mapping::CellState::Occupied ? 'o'
                                                    : 'u';
    line_ += std::to_string(q - p);
    p = q;
  }
  line_ += "\"}";
  emit(line_);
  if (live_) live_state_[2 * names_.size() + 2 + i] = line_;
}

// Who can talk to whom: the pairs of nodes (robots at their true positions, then the fusion
// node) within the radio's range, written when the set changes.
void ViewerRecording::write_topology(double t_s, const sim::Simulator& sim) {
  const std::size_t n = names_.size() + (topo_.fusion ? 1 : 0);
  auto at = [&](std::size_t a) {
    return a < names_.size() ? sim.true_pose(static_cast<int>(a)).position
                             : topo_.fusion_position_m;
  };
  std::vector<std::uint8_t> links(n * n, 0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const Vec2 d = at(a) - at(b);
      links[a * n + b] = std::hypot(d.x, d.y) <= topo_.range_m ? 1 : 0;
    }
  if (have_links_ && links == links_) return;
  have_links_ = true;
  links_ = std::move(links);
  head(line_, t_s, "", "topology");
  line_ += ",\"nodes\":[";
  for (std::size_t a = 0; a < n; ++a) {
    if (a) line_ += ',';
    line_ += '"';
    line_ += a < names_.size() ? names_[a] : std::string("fusion");
    line_ += '"';
  }
  line_ += "],\"fusion\":";
  if (topo_.fusion)
    xy(line_, topo_.fusion_position_m.x, topo_.fusion_position_m.y);
  else
    line_ += "null";
  line_ += ",\"links\":[";
  bool first = true;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      if (links_[a * n + b]) {
        if (!first) line_ += ',';
        first = false;
        line_ += '[' + std::to_string(a) + ',' + std::to_string(b) + ']';
      }
  line_ += "]}";
  emit(line_);
  if (live_) live_state_[2 * names_.size()] = line_;
}

void ViewerRecording::merged(double t_s, const std::vector<Vec2>& points) {
  if (!f_ && !live_) return;
  head(line_, t_s, "", "merged");
  line_ += ",\"points\":[";
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (p) line_ += ',';
    xy(line_, points[p].x, points[p].y);
  }
  line_ += "]}";
  emit(line_);
  if (live_) live_state_[2 * names_.size() + 1] = line_;
}

// The frame of this period: the records above, the points the live viewer lacks (deltas against
// what it has, so a dropped frame loses none), the recorder's trajectory samples and events
// since the last frame taken. After a drop, the whole state again.
void ViewerRecording::send_live(double t_s, const eval::Recorder& rec) {
  frame_.t_s = t_s;
  if (live_resync_)
    for (const std::string& s : live_state_)
      if (!s.empty()) frame_.lines.push_back(s);
  std::vector<std::size_t> points_now(names_.size());
  for (std::size_t i = 0; i < names_.size(); ++i) {
    static const std::vector<Vec2> none;
    const std::vector<Vec2>& pts = points_now_[i] ? *points_now_[i] : none;
    points_now[i] = pts.size();
    std::size_t from = live_points_[i];
    if (live_resync_ || pts.size() < from ||
        (from > 0 && (pts[from - 1].x != live_last_[i].x || pts[from - 1].y != live_last_[i].y)))
      from = 0;
    if (!pts.empty()) live_last_now_[i] = pts.back();
    if (pts.size() == from) continue;
    head(line_, t_s, names_[i], "points");
    line_ += ",\"from\":" + std::to_string(from) + ",\"points\":[";
    for (std::size_t p = from; p < pts.size(); ++p) {
      if (p > from) line_ += ',';
      xy(line_, pts[p].x + offsets_[i].x, pts[p].y + offsets_[i].y);
    }
    line_ += "]}";
    frame_.lines.push_back(line_);
  }
  const auto& traj = rec.trajectory();
  for (std::size_t p = live_poses_; p < traj.size(); ++p) {
    const eval::TrajectorySample& x = traj[p];
    head(line_, x.time_s, names_[x.robot], "pose");
    line_ += ",\"pose\":[";
    num(line_, x.truth.x());
    line_ += ',';
    num(line_, x.truth.y());
    line_ += ',';
    num(line_, x.truth.yaw);
    line_ += ',';
    num(line_, x.estimate.x());
    line_ += ',';
    num(line_, x.estimate.y());
    line_ += ',';
    num(line_, x.estimate.yaw);
    line_ += "]}";
    frame_.lines.push_back(line_);
  }
  const auto& events = rec.events();
  for (std::size_t e = live_events_; e < events.size(); ++e) {
    const eval::RecordedEvent& ev = events[e];
    // As events.jsonl writes it (run_writer.cpp), plus its line there.
    const nlohmann::json j{{"t_s", ev.time_s},  {"robot", names_[ev.robot]}, {"kind", "event"},
                           {"event", ev.kind},  {"detail", ev.detail},       {"line", e + 1},
                           {"x_m", ev.where.x}, {"y_m", ev.where.y}};
    frame_.lines.push_back(j.dump());
  }
  if (live_(std::move(frame_))) {
    live_points_ = points_now;
    live_last_ = live_last_now_;
    live_poses_ = traj.size();
    live_events_ = events.size();
    live_resync_ = false;
  } else {
    ++live_dropped_;
    live_resync_ = true;
  }
  frame_ = ViewerFrame{};
}

void ViewerRecording::finish(double t_s, const std::vector<std::unique_ptr<agent::Agent>>& agents,
                             const eval::Recorder& rec) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (!has_grid(*agents[i])) {
      take_points(i, *agents[i]);
      if (f_) write_points(i, t_s, *points_now_[i]);
    }
    if (f_ || live_) write_grid(i, t_s, *agents[i]);
  }
  if (live_) send_live(t_s, rec);
  if (f_) f_->close();
}

}  // namespace swarmmap::runner
