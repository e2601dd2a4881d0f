#include "slam/relations.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/open_failure.hpp"

namespace swarmmap::slam {

std::vector<Relation> read_relations(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, 0, open_failure_reason(path));
  static const char* kNames[] = {"t1", "t2", "x", "y", "z", "roll", "pitch", "yaw"};
  std::vector<Relation> out;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream ss(text);
    std::vector<std::string> f;
    for (std::string w; ss >> w;) f.push_back(w);
    if (f.empty() || f[0][0] == '#') continue;
    if (f.size() != 8)
      throw Error(path, line,
                  fmt::format("{} fields, expected 8 (t1 t2 x y z roll pitch yaw)", f.size()));
    double v[8];
    for (int i = 0; i < 8; ++i) {
      const std::string& s = f[static_cast<std::size_t>(i)];
      const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v[i]);
      if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v[i]))
        throw Error(path, line,
                    fmt::format("field {} ({}): '{}' is not a number", i + 1, kNames[i], s));
    }
    out.push_back({v[0], v[1], Pose2(v[2], v[3], v[7]), line});
  }
  return out;
}

namespace {

ErrorStats stats_of(const std::vector<double>& x) {
  ErrorStats s;
  if (x.empty()) return s;
  double sum = 0;
  for (double v : x) sum += v, s.max = std::max(s.max, v);
  s.mean = sum / x.size();
  double var = 0;
  for (double v : x) var += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(var / x.size());
  return s;
}

}  // namespace

RelationMetrics evaluate_relations(const std::vector<StampedPose>& trajectory,
                                   const std::vector<Relation>& relations,
                                   const std::string& source, double max_gap_s) {
  RelationMetrics m;
  m.relations = static_cast<long>(relations.size());
  std::vector<StampedPose> t = trajectory;
  std::stable_sort(t.begin(), t.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.t_s < b.t_s; });
  if (t.empty()) {
    if (!relations.empty()) throw Error(source, relations.front().line, "the trajectory is empty");
    return m;
  }
  // A pose at stamp s, and whether it was exact.
  auto lookup = [&](double s, bool& exact) -> std::optional<Pose2> {
    auto it = std::lower_bound(t.begin(), t.end(), s,
                               [](const StampedPose& p, double v) { return p.t_s < v; });
    if (it != t.end() && it->t_s == s) {
      exact = true;
      return it->pose;
    }
    exact = false;
    if (it == t.begin() || it == t.end()) return std::nullopt;
    const StampedPose& b = *it;
    const StampedPose& a = *(it - 1);
    if (s - a.t_s > max_gap_s || b.t_s - s > max_gap_s) return std::nullopt;
    const double f = (s - a.t_s) / (b.t_s - a.t_s);
    const Vec2 p = a.pose.position + (b.pose.position - a.pose.position) * f;
    return Pose2(p, wrap_angle(a.pose.yaw + f * angle_diff(b.pose.yaw, a.pose.yaw)));
  };
  const double first = t.front().t_s, last = t.back().t_s;
  std::vector<double> tr, tr2, ro, ro2;
  for (const Relation& r : relations) {
    for (double s : {r.t1_s, r.t2_s})
      if (s < first - max_gap_s || s > last + max_gap_s)
        throw Error(source, r.line,
                    fmt::format("stamp {:.6f} is outside the log's time span {:.6f} .. {:.6f} "
                                "(relations of another log?)",
                                s, first, last));
    bool e1 = false, e2 = false;
    const auto p1 = lookup(r.t1_s, e1), p2 = lookup(r.t2_s, e2);
    if (!p1 || !p2) {
      ++m.unmatched;
      continue;
    }
    ++m.used;
    m.stamps_exact += int(e1) + int(e2);
    m.stamps_interpolated += int(!e1) + int(!e2);
    const Pose2 est = p1->inverse().compose(*p2);
    const Pose2 err = r.relative.inverse().compose(est);
    const double et = err.position.norm(), er = std::abs(rad2deg(wrap_angle(err.yaw)));
    tr.push_back(et);
    tr2.push_back(et * et);
    ro.push_back(er);
    ro2.push_back(er * er);
  }
  m.translation_m = stats_of(tr);
  m.translation_sq_m2 = stats_of(tr2);
  m.rotation_deg = stats_of(ro);
  m.rotation_sq_deg2 = stats_of(ro2);
  return m;
}

}  // namespace swarmmap::slam
