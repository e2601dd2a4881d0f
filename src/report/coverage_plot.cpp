#include "report/coverage_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace swarmmap::report {

CoverageCurve coverage_curve(const eval::CoverageTracker& tracker) {
  CoverageCurve c;
  c.name = tracker.map_name();
  for (const eval::CoverageRow& r : tracker.rows()) {
    c.t_s.push_back(r.t_s);
    c.explored_fraction.push_back(r.explored_fraction);
  }
  c.t50_s = tracker.t50_s();
  c.t90_s = tracker.t90_s();
  return c;
}

CoverageCurve coverage_curve(const std::string& name,
                             const std::vector<std::pair<double, double>>& t_fraction) {
  // Through a tracker, so that t50/t90 follow the one rule eval defines.
  eval::CoverageTracker tracker(name);
  for (const auto& [t, f] : t_fraction) {
    if (!(f >= 0.0 && f <= 1.0))
      throw Error(fmt::format("coverage '{}': explored fraction {} at t = {} s outside [0, 1]",
                              name, f, t));
    eval::MapScore s;
    s.explored_fraction = f;
    tracker.record(t, s);
  }
  return coverage_curve(tracker);
}

PixelMapping plot_coverage(const std::vector<CoverageCurve>& curves, const std::string& title,
                           const std::string& path) {
  double t_max = 0.0;
  std::size_t records = 0;
  for (const CoverageCurve& c : curves) {
    if (c.t_s.size() != c.explored_fraction.size())
      throw Error(path, 0,
                  fmt::format("coverage curve '{}': {} times but {} fractions", c.name,
                              c.t_s.size(), c.explored_fraction.size()));
    records += c.t_s.size();
    for (double t : c.t_s) t_max = std::max(t_max, t);
  }
  if (records == 0) throw Error(path, 0, "coverage plot: no coverage record to draw");
  if (!(t_max > 0)) t_max = 1.0;

  Figure fig(1100, 600);
  fig.set_title(title);
  fig.subtitle("explored: reachable free truth cells the map holds Free; dots mark t50 and t90");
  fig.legend_outside(320);
  AxesSpec axes;
  axes.x_min = 0;
  axes.x_max = t_max * 1.02;  // room for a dot at the last record
  axes.y_min = 0;
  axes.y_max = 100;
  axes.x_label = "time (s)";
  axes.y_label = "explored (% of reachable free cells)";
  axes.equal_aspect = false;
  fig.set_axes(axes);
  for (double level : {50.0, 90.0}) {
    fig.polyline({{0, level}, {t_max, level}}, colors::gray, 1.0, true);
    fig.text({t_max * 0.005, level + 2.5}, fmt::format("{:g} %", level), colors::gray, 11.0, false);
  }
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const CoverageCurve& c = curves[i];
    const Color col = colors::categorical(static_cast<int>(i));
    std::vector<Vec2> pts;
    for (std::size_t k = 0; k < c.t_s.size(); ++k)
      pts.push_back({c.t_s[k], 100.0 * c.explored_fraction[k]});
    fig.polyline(pts, col, 2.0);
    if (pts.size() == 1) fig.markers(pts, col, 2.5);
    // The mark: a drop line from the level to the time axis, and a ringed dot on the level.
    for (const auto& [t, level] : {std::pair{c.t50_s, 50.0}, std::pair{c.t90_s, 90.0}}) {
      if (!t) continue;
      fig.polyline({{*t, 0}, {*t, level}}, col.with_alpha(0.7), 1.5);
      fig.markers({{*t, level}}, colors::black, 5.0);
      fig.markers({{*t, level}}, col, 3.5);
    }
    auto when = [](const std::optional<double>& t) {
      return t ? fmt::format("{:.0f} s", *t) : std::string("not reached");
    };
    const double last = c.explored_fraction.empty() ? 0.0 : c.explored_fraction.back();
    fig.legend(fmt::format("{}: {:.0f} %, t50 {}, t90 {}", c.name, 100.0 * last, when(c.t50_s),
                           when(c.t90_s)),
               col, LegendKind::Line);
  }
  const PixelMapping m = fig.mapping();
  fig.write_png(path);
  return m;
}

}  // namespace swarmmap::report
