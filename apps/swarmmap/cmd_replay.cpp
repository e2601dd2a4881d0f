// `swarmmap replay LOG [--relations FILE] [--out DIR]`: 2D graph SLAM on a CARMEN log (.clf or
// .clf.bz2; slam/replay.hpp), scored on a Kummerle et al. 2009 relations file when given.
// Writes into DIR: trajectory.csv, trajectory.tum, map.pgm + map.yaml (ROS map_server), map.png,
// report/figure.png (map and trajectory), metrics.json (keys in docs/slam.md). Everything is
// computed before anything is written, and each file is written atomically, so a failed
// command leaves no half-written outputs. Bad input (log or relations): exit 2.
#include <fmt/format.h>
#include <unistd.h>

#include <cairo.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "report/figure.hpp"
#include "slam/relations.hpp"
#include "slam/replay.hpp"
#include "world/ros_map_writer.hpp"

namespace swarmmap::cli {
namespace {

struct ReplayArgs {
  std::string log;
  std::string relations;
  std::string out;
  double max_gap_s = 0.5;
  double max_range_m = 0;  // 0: the reader's default
  bool quiet = false;
  bool no_loops = false;
};

nlohmann::json stats_json(const slam::ErrorStats& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"max", s.max}};
}

void write_map_png(const std::string& path, const slam::OccupancyMap& m) {
  const int w = m.cells.width(), h = m.cells.height();
  cairo_surface_t* s =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, std::max(w, 1), std::max(h, 1));
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  cairo_surface_flush(s);
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x) {
      const std::int8_t v = m.cells(x, h - 1 - row);
      const unsigned char g = v < 0 ? 205 : (v == 0 ? 254 : 0);
      auto* px = reinterpret_cast<std::uint32_t*>(data + row * stride) + x;
      *px = (std::uint32_t(g) << 16) | (std::uint32_t(g) << 8) | g;
    }
  cairo_surface_mark_dirty(s);
  // Encoded in memory, then written as every output is (checked, atomic: core/atomic_file.hpp).
  std::string bytes;
  const cairo_status_t st = cairo_surface_write_to_png_stream(
      s,
      [](void* out, const unsigned char* d, unsigned int n) {
        static_cast<std::string*>(out)->append(reinterpret_cast<const char*>(d), n);
        return CAIRO_STATUS_SUCCESS;
      },
      &bytes);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw Error(path, 0, "cannot encode the PNG");
  write_file_atomic(path, bytes);
}

void write_figure(const std::string& path, const slam::ReplayResult& r, const std::string& title,
                  const std::string& subtitle) {
  const auto& m = r.map;
  Grid<std::uint8_t> occ(m.cells.width(), m.cells.height(), 0), fre(occ);
  for (int y = 0; y < occ.height(); ++y)
    for (int x = 0; x < occ.width(); ++x) {
      if (m.cells(x, y) == 100) occ(x, y) = 1;
      if (m.cells(x, y) == 0) fre(x, y) = 40;
    }
  report::Figure f(1200, 1100);
  f.set_title(title);
  f.subtitle(subtitle);
  report::AxesSpec ax;
  ax.x_min = m.origin.x;
  ax.y_min = m.origin.y;
  ax.x_max = m.origin.x + m.cells.width() * m.resolution_m;
  ax.y_max = m.origin.y + m.cells.height() * m.resolution_m;
  f.set_axes(ax);
  f.cells(fre, m.origin, m.resolution_m, report::colors::gray);
  f.cells(occ, m.origin, m.resolution_m, report::colors::black);
  std::vector<Vec2> path_pts;
  for (const auto& p : r.trajectory) path_pts.push_back(p.pose.position);
  f.polyline(path_pts, report::colors::blue, 1.0);
  f.legend("occupied", report::colors::black, report::LegendKind::Patch);
  f.legend("trajectory (SLAM)", report::colors::blue);
  f.write_png(path);
}

int run_replay(const ReplayArgs& a) {
  if (!(a.max_gap_s > 0)) throw Error("--max-gap: must be > 0 (s)");
  if (a.max_range_m < 0) throw Error("--max-range: must be > 0 (m)");
  std::vector<slam::Relation> relations;
  if (!a.relations.empty()) relations = slam::read_relations(a.relations);
  const std::string out =
      !a.out.empty() ? a.out : "runs/replay-" + std::filesystem::path(a.log).filename().string();

  slam::ReplayOptions opt;
  if (a.max_range_m > 0) opt.reader.default_max_range_m = a.max_range_m;
  opt.slam.loop_closure = !a.no_loops;
  const bool bar = !a.quiet && ::isatty(STDERR_FILENO);
  if (bar)
    opt.progress = [](double log_s, double fraction) {
      const int n = static_cast<int>(std::lround(30 * fraction));
      std::fprintf(stderr, "\r[%s%s] %5.1f %%  log %7.1f s", std::string(n, '#').c_str(),
                   std::string(30 - n, ' ').c_str(), 100 * fraction, log_s);
    };
  const auto t0 = std::chrono::steady_clock::now();
  const slam::ReplayResult r = slam::replay_log(a.log, opt);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (bar) std::fprintf(stderr, "\n");
  if (r.trajectory.empty()) throw Error(a.log, 0, "the log holds no front-laser scans");

  std::vector<slam::StampedPose> stamped;
  for (const auto& p : r.trajectory) stamped.push_back({p.t_s, p.pose});
  std::optional<slam::RelationMetrics> rm;
  if (!a.relations.empty())
    rm = slam::evaluate_relations(stamped, relations, a.relations, a.max_gap_s);

  nlohmann::json j;
  j["log"] = a.log;
  j["scans"] = r.trajectory.size();
  j["log_duration_s"] = r.log_duration_s;
  j["wall_time_s"] = wall_s;
  j["real_time_factor"] = wall_s > 0 ? r.log_duration_s / wall_s : 0;
  j["reader"] = {{"lines", r.reader.lines},
                 {"odometry", r.reader.odometry},
                 {"front_laser", r.reader.front_laser},
                 {"rear_laser", r.reader.rear_laser},
                 {"robot_laser", r.reader.robot_laser},
                 {"rear_laser_unused", r.rear_scans_unused},
                 {"comments", r.reader.comments},
                 {"skipped", r.reader.skipped},
                 {"laser_stamps_backwards", r.reader.laser_stamps_backwards},
                 {"no_returns", r.reader.no_returns}};
  j["slam"] = {
      {"keyframes", r.slam.keyframes},         {"submaps", r.slam.submaps},
      {"loop_searches", r.slam.loop_searches}, {"loop_closures", r.slam.loop_closures},
      {"optimizations", r.slam.optimizations}, {"mean_local_score", r.slam.mean_local_score},
      {"grid_bytes", r.slam.grid_bytes}};
  if (rm) {
    j["relations"] = {{"file", a.relations},
                      {"relations", rm->relations},
                      {"used", rm->used},
                      {"unmatched", rm->unmatched},
                      {"stamps_exact", rm->stamps_exact},
                      {"stamps_interpolated", rm->stamps_interpolated},
                      {"max_gap_s", a.max_gap_s},
                      {"translation_m", stats_json(rm->translation_m)},
                      {"translation_sq_m2", stats_json(rm->translation_sq_m2)},
                      {"rotation_deg", stats_json(rm->rotation_deg)},
                      {"rotation_sq_deg2", stats_json(rm->rotation_sq_deg2)}};
  }

  std::string csv = "t,x,y,yaw,odom_x,odom_y,odom_yaw,line\n", tum;
  for (const auto& p : r.trajectory) {
    csv +=
        fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}\n", p.t_s, p.pose.x(),
                    p.pose.y(), p.pose.yaw, p.odometry.x(), p.odometry.y(), p.odometry.yaw, p.line);
    // TUM: t x y z qx qy qz qw (a yaw about z).
    tum += fmt::format("{:.6f} {:.6f} {:.6f} 0 0 0 {:.9f} {:.9f}\n", p.t_s, p.pose.x(), p.pose.y(),
                       std::sin(p.pose.yaw / 2), std::cos(p.pose.yaw / 2));
  }
  std::filesystem::create_directories(out + "/report");
  AtomicWriteGroup outputs;  // every file or none (core/atomic_file.hpp)
  write_file_atomic(out + "/trajectory.csv", csv);
  write_file_atomic(out + "/trajectory.tum", tum);
  Grid<world::MapCell> cells(r.map.cells.width(), r.map.cells.height(), world::MapCell::Unknown);
  for (std::size_t i = 0; i < cells.size(); ++i)
    cells[i] = static_cast<world::MapCell>(r.map.cells[i]);
  world::write_ros_map(out + "/map.yaml", cells, r.map.resolution_m, r.map.origin);
  write_map_png(out + "/map.png", r.map);
  const std::string sub =
      rm ? fmt::format(
               "{} scans, {:.0f} s of log in {:.1f} s; relations: translation {:.3f} +- "
               "{:.3f} m, rotation {:.2f} +- {:.2f} deg ({} used, {} unmatched)",
               r.trajectory.size(), r.log_duration_s, wall_s, rm->translation_m.mean,
               rm->translation_m.std, rm->rotation_deg.mean, rm->rotation_deg.std, rm->used,
               rm->unmatched)
         : fmt::format("{} scans, {:.0f} s of log in {:.1f} s", r.trajectory.size(),
                       r.log_duration_s, wall_s);
  write_figure(out + "/report/figure.png", r,
               "SLAM replay: " + std::filesystem::path(a.log).filename().string(), sub);
  write_file_atomic(out + "/metrics.json", j.dump(2) + "\n");
  outputs.commit();
  fmt::print("scans {}\nlog_duration_s {:.1f}\nwall_time_s {:.2f}\nloop_closures {}\n",
             r.trajectory.size(), r.log_duration_s, wall_s, r.slam.loop_closures);
  if (rm)
    fmt::print(
        "relations_used {}\nrelations_unmatched {}\ntranslation_m {:.4f} +- {:.4f} (max {:.4f})\n"
        "rotation_deg {:.3f} +- {:.3f} (max {:.3f})\n",
        rm->used, rm->unmatched, rm->translation_m.mean, rm->translation_m.std,
        rm->translation_m.max, rm->rotation_deg.mean, rm->rotation_deg.std, rm->rotation_deg.max);
  fmt::print("out {}\n", out);
  return 0;
}

const CommandRegistration reg{
    {"replay", "2D SLAM on a CARMEN laser log, scored on a relations file", 400,
     [](CLI::App& app) -> CommandRunner {
       auto a = std::make_shared<ReplayArgs>();
       app.footer(
           "Example:\n  swarmmap replay ../shared/datasets/radish/intel.clf.bz2 \\\n"
           "      --relations ../shared/datasets/radish/intel.relations --out runs/intel");
       app.add_option("LOG", a->log, "CARMEN log (.clf, or .clf.bz2 read compressed)")->required();
       app.add_option("--relations", a->relations,
                      "Kummerle et al. 2009 relations file (t1 t2 x y z roll pitch yaw)");
       app.add_option("--out", a->out, "output directory (default runs/replay-LOGNAME)");
       app.add_option("--max-gap", a->max_gap_s,
                      "relations: interpolate a pose between scans at most this far (s)")
           ->capture_default_str();
       app.add_option("--max-range", a->max_range_m,
                      "laser maximum range (m) when the log does not say (default 80, the "
                      "SICK LMS); readings at or beyond it are 'nothing seen'");
       app.add_flag("--no-loops", a->no_loops,
                    "no loop closure: local scan matching and odometry only (an ablation)");
       app.add_flag("--quiet", a->quiet, "no progress bar (it only shows on a terminal)");
       return [a] { return run_replay(*a); };
     }}};

}  // namespace
}  // namespace swarmmap::cli
