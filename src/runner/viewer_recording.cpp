#include "runner/viewer_recording.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/error.hpp"

namespace swarmmap::runner {

namespace {

// Fixed, 6 decimals, as trajectory.csv writes numbers.
void num(std::string& out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  out.append(buf, r.ptr);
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

}  // namespace

ViewerRecording::ViewerRecording(const std::string& path, std::vector<std::string> names,
                                 std::vector<Vec2> offsets, double dt_s)
    : names_(std::move(names)),
      offsets_(std::move(offsets)),
      every_(std::max(1, static_cast<int>(std::lround(kPeriodS / dt_s)))),
      points_sent_(names_.size(), 0),
      last_point_(names_.size()) {
  if (path.empty()) return;
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw Error(path, 0, "cannot write");
}

ViewerRecording::~ViewerRecording() {
  if (f_) std::fclose(f_);
}

void ViewerRecording::step(std::int64_t k, double t_s, const sim::Simulator& sim,
                           const std::vector<std::unique_ptr<agent::Agent>>& agents) {
  if (!f_ || k % every_ != 0) return;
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
      line_ += "]}\n";
      std::fputs(line_.c_str(), f_);
    }
    write_points(i, t_s, *agents[i]);
  }
}

void ViewerRecording::write_points(std::size_t i, double t_s, const agent::Agent& agent) {
  const std::vector<Vec2>& pts = agent.obstacle_points();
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
    line_ += '[';
    num(line_, pts[p].x + offsets_[i].x);
    line_ += ',';
    num(line_, pts[p].y + offsets_[i].y);
    line_ += ']';
  }
  line_ += "]}\n";
  std::fputs(line_.c_str(), f_);
  points_sent_[i] = pts.size();
  last_point_[i] = pts.back();
}

void ViewerRecording::finish(double t_s, const std::vector<std::unique_ptr<agent::Agent>>& agents) {
  if (!f_) return;
  for (std::size_t i = 0; i < names_.size(); ++i) write_points(i, t_s, *agents[i]);
  std::fflush(f_);
}

}  // namespace swarmmap::runner
