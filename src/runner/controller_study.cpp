#include "runner/controller_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <thread>

#include "agent/route_planning.hpp"
#include "control/follower_factory.hpp"
#include "control/route_geometry.hpp"
#include "control/thesis_pid_follower.hpp"
#include "core/atomic_file.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "estimation/wheel_odometry.hpp"
#include "eval/parallel_jobs.hpp"
#include "runner/step_loop.hpp"
#include "sim/robot_profile.hpp"
#include "sim/simulator.hpp"
#include "world/footprint.hpp"
#include "world/load_world.hpp"
#include "world/rasterize.hpp"

namespace swarmmap::runner {

namespace {

struct RouteCase {
  std::string map;
  std::string name;
  Pose2 start;
  std::vector<Vec2> waypoints;
  double length_m = 0.0;
};

world::World load_named_world(const std::string& stem) {
  const auto p = find_data_path("worlds/" + stem + ".yaml");
  if (!p) throw Error(fmt::format("worlds/{}.yaml not found", stem));
  return world::load_world(*p, {}).world;
}

// Occupied cell centres of the ground truth at 2.5 cm: the planner's points.
std::vector<Vec2> truth_points(const world::World& w) {
  const world::SourceGrid g = world::rasterize(w, 0.025);
  std::vector<Vec2> pts;
  for (int y = 0; y < g.occupied.height(); ++y)
    for (int x = 0; x < g.occupied.width(); ++x)
      if (g.occupied(x, y))
        pts.push_back(g.origin + Vec2{(x + 0.5) * g.resolution_m, (y + 0.5) * g.resolution_m});
  return pts;
}

// The free point (clearance >= 0.2 m, on a 0.25 m lattice) whose route from `from` is longest:
// a deterministic, demanding goal for a map without a named one.
Vec2 farthest_free(const world::World& w, const std::vector<Vec2>& pts, Vec2 from,
                   const agent::RoutePlanningConfig& cfg) {
  const world::Bounds b = w.bounds();
  Vec2 best = from;
  double best_len = -1;
  for (double x = b.min.x + 0.25; x < b.max.x; x += 0.5)
    for (double y = b.min.y + 0.25; y < b.max.y; y += 0.5) {
      if (world::clearance(w, {x, y}) < 0.2) continue;
      const auto r = agent::plan_route(pts, from, {x, y}, cfg);
      if (r.status == planning::PlanStatus::Exact && r.length_m > best_len) {
        best_len = r.length_m;
        best = {x, y};
      }
    }
  return best;
}

std::vector<RouteCase> route_cases() {
  std::vector<RouteCase> cases;
  agent::RoutePlanningConfig cfg;
  cfg.cell_m = 0.05;
  for (const std::string stem : {"thesis-map1", "thesis-map3"}) {
    const world::World w = load_named_world(stem);
    const auto pts = truth_points(w);
    std::vector<std::pair<std::string, std::pair<Pose2, Vec2>>> wanted;
    const auto* s1 = w.find_start("section1");
    if (!s1) throw Error(fmt::format("{}: no start 'section1'", stem));
    if (const auto* cp = w.find_goal("checkpoint"))
      wanted.push_back({"section1 -> checkpoint", {s1->poses[0], cp->center}});
    const Vec2 far = farthest_free(w, pts, s1->poses[0].position, cfg);
    wanted.push_back(
        {fmt::format("section1 -> farthest ({:.2f}, {:.2f})", far.x, far.y), {s1->poses[0], far}});
    if (const auto* s6 = w.find_start("section6")) {
      const Vec2 f6 = farthest_free(w, pts, s6->poses[0].position, cfg);
      wanted.push_back(
          {fmt::format("section6 -> farthest ({:.2f}, {:.2f})", f6.x, f6.y), {s6->poses[0], f6}});
    }
    for (const auto& [name, se] : wanted) {
      const auto r = agent::plan_route(pts, se.first.position, se.second, cfg);
      if (r.status != planning::PlanStatus::Exact)
        throw Error(fmt::format("{}: no exact route for {}", stem, name));
      cases.push_back({stem, name, se.first, r.waypoints, r.length_m});
    }
  }
  return cases;
}

// What the brain believes of its drive, as a mission's followers get it (agent_state.cpp), with
// wheels up to 8 rad/s (the thesis explorer's cruise speed) for every controller alike.
control::DriveLimits study_drive(const RobotDescription& robot) {
  return {robot.wheel_radius_m, estimation::believed_axle_m(robot),
          std::min(robot.max_wheel_speed_rad_s, 8.0)};
}

ControllerTrial run_trial(const RouteCase& rc, const std::string& controller,
                          const RobotDescription& robot, double timeout_s) {
  ControllerTrial t;
  t.map = rc.map;
  t.route = rc.name;
  t.controller = controller;
  t.route_length_m = rc.length_m;
  const world::World w = load_named_world(rc.map);
  sim::SimulatorConfig sc;
  sc.dt_s = 0.003;
  sc.seed = 1;
  sim::Simulator sim(w, sc);
  const int id = sim.add_robot(robot, rc.start);
  const control::DriveLimits drive = study_drive(robot);
  auto f = control::make_follower(controller, drive);
  f->set_route(rc.waypoints);
  const control::RouteGeometry geo(rc.waypoints);
  t.end_reason = "timeout";
  // The follower on the true pose; the loop ends when it reaches the route's end or is blocked.
  class FollowDriver final : public StepDriver {
   public:
    FollowDriver(sim::Simulator& sim, int id, control::PathFollower& f,
                 const control::RouteGeometry& geo, const RouteCase& rc, double dt,
                 ControllerTrial& t)
        : sim_(sim), id_(id), f_(f), geo_(geo), rc_(rc), dt_(dt), t_(t) {}
    bool drive(std::int64_t, double) override {
      const Pose2 truth = sim_.true_pose(id_);
      const auto& fr = sim_.frame(id_);
      const auto out = f_.update({truth, dt_, fr.bumper[0] || fr.bumper[1], {}});
      if (out.status == control::FollowStatus::Reached) {
        t_.reached = distance(truth.position, rc_.waypoints.back()) < 0.05;
        t_.end_reason = t_.reached ? "reached" : "reached (estimate only)";
        t_.time_to_goal_s = sim_.time_s();
        return false;
      }
      if (out.status == control::FollowStatus::Blocked) {
        t_.end_reason = "blocked";
        return false;
      }
      sim_.set_command(id_, out.command);
      return true;
    }
    void stepped(std::int64_t k) override {
      t_.collisions += static_cast<int>(sim_.collisions_this_step().size());
      if (k % 10 == 0) {
        const double e = geo_.distance_to(sim_.true_pose(id_).position);
        sq += e * e;
        ++n;
        t_.tracking_max_m = std::max(t_.tracking_max_m, e);
      }
    }
    double sq = 0;
    long n = 0;

   private:
    sim::Simulator& sim_;
    int id_;
    control::PathFollower& f_;
    const control::RouteGeometry& geo_;
    const RouteCase& rc_;
    double dt_;
    ControllerTrial& t_;
  };
  FollowDriver driver(sim, id, *f, geo, rc, sc.dt_s, t);
  run_steps(sim, static_cast<long>(timeout_s / sc.dt_s), driver);
  const double sq = driver.sq;
  const long n = driver.n;
  t.tracking_rmse_m = n ? std::sqrt(sq / n) : 0.0;
  t.final_error_m = distance(sim.true_pose(id).position, rc.waypoints.back());
  return t;
}

}  // namespace

ControllerStudyResult run_controller_study(const ControllerStudyOptions& opt) {
  const RobotDescription robot = sim::load_robot_profile_named(opt.profile).description;
  const auto cases = route_cases();
  std::vector<std::string> controllers{"thesis_pid", "lqr", "pure_pursuit"};
  ControllerStudyResult res;
  res.profile = opt.profile;
  res.robot = robot;
  res.trials.resize(cases.size() * controllers.size());
  const auto t0 = std::chrono::steady_clock::now();
  const int jobs = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  eval::run_parallel(
      static_cast<int>(res.trials.size()), jobs,
      [&](int i) {
        res.trials[i] = run_trial(cases[i / controllers.size()],
                                  controllers[i % controllers.size()], robot, opt.timeout_s);
      },
      [&](int i) {
        return cases[i / controllers.size()].map + ": " + controllers[i % controllers.size()];
      },
      opt.progress ? std::function<void(const eval::JobProgress&)>(eval::print_progress_bar)
                   : nullptr);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::filesystem::create_directories(opt.out_dir);
  res.markdown_path = (std::filesystem::path(opt.out_dir) / "study.md").string();
  res.csv_path = (std::filesystem::path(opt.out_dir) / "study.csv").string();
  write_file_atomic(res.csv_path, controller_study_csv(res));
  write_file_atomic(res.markdown_path, controller_study_markdown(res));
  return res;
}

std::string controller_study_markdown(const ControllerStudyResult& r) {
  std::string m = "# Controller study: the same routes, every follower\n\n";
  const RobotDescription& d = r.robot;
  m += fmt::format(
      "Routes planned on the true map (A*, 8-connected, 5 cm cells, inflated by the robot radius, "
      "smoothed); the robot of profile {} (body radius {:.4g} m, wheel radius {:.4g} m, axle "
      "{:.4g} m, wheels up to {:.4g} rad/s = {:.3g} m/s) follows each in the simulator, fed its "
      "true pose so that only the controller is measured. Tracking error: distance of the true "
      "axle centre to the planned route, sampled every 30 ms.\n\n",
      r.profile, d.body_radius_m, d.wheel_radius_m, d.axle_length_m, d.max_wheel_speed_rad_s,
      d.max_wheel_speed_rad_s * d.wheel_radius_m);
  // thesis_pid's figures are the thesis robot's; on another drive they are rescaled
  // (control::scaled_to_drive, docs/control.md), and the report gives the factors.
  const control::DriveLimits drive = study_drive(d);
  const control::ThesisPidParams thesis;
  const control::ThesisPidParams scaled = control::scaled_to_drive(thesis, drive);
  if (scaled.kp != thesis.kp || scaled.speed_per_cell_rad_s != thesis.speed_per_cell_rad_s)
    m += fmt::format(
        "thesis_pid's gains and speeds are the thesis's, rescaled from the thesis robot (wheel "
        "radius {:.3g} m, axle {:.4g} m) to this profile's wheel radius {:.3g} m and axle {:.3g} "
        "m so that the body moves and turns as the thesis robot's did: forward wheel speeds "
        "x{:.3f} (same m/s; drive cap {:.3g} rad/s = {:.3g} m/s), PID gains and turning cap "
        "x{:.3f} (same yaw rate per radian of heading error: kp {:.4g}, ki {:.4g}, kd {:.4g}). "
        "The top wheel speed ({:.4g} rad/s, {:.2f}x the thesis robot's {:.3g}; {:.3g} rad/s in "
        "this study) only bounds every command.\n\n",
        thesis.reference_wheel_radius_m, thesis.reference_axle_m, drive.wheel_radius_m,
        drive.axle_m, scaled.speed_per_cell_rad_s,
        std::min(scaled.max_drive_speed_rad_s, drive.max_wheel_speed_rad_s),
        std::min(scaled.max_drive_speed_rad_s, drive.max_wheel_speed_rad_s) * d.wheel_radius_m,
        scaled.kp / thesis.kp, scaled.kp, scaled.ki, scaled.kd, d.max_wheel_speed_rad_s,
        d.max_wheel_speed_rad_s / RobotDescription{}.max_wheel_speed_rad_s,
        RobotDescription{}.max_wheel_speed_rad_s, drive.max_wheel_speed_rad_s);
  m += "| map | route | route m | controller | reached | time to goal s | tracking RMSE m | "
       "tracking max m | final error m | collisions |\n";
  m += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : r.trials)
    m += fmt::format("| {} | {} | {:.2f} | {} | {} | {} | {:.4f} | {:.4f} | {:.4f} | {} |\n", t.map,
                     t.route, t.route_length_m, t.controller, t.reached ? "yes" : t.end_reason,
                     t.reached ? fmt::format("{:.1f}", t.time_to_goal_s) : "-", t.tracking_rmse_m,
                     t.tracking_max_m, t.final_error_m, t.collisions);
  // Per controller means over the trials.
  std::map<std::string, std::vector<const ControllerTrial*>> by;
  for (const auto& t : r.trials) by[t.controller].push_back(&t);
  m += "\n## Per controller\n\n| controller | reached | mean tracking RMSE m | mean time to goal s "
       "| collisions |\n|---|---|---|---|---|\n";
  for (const auto& [c, v] : by) {
    int reached = 0, col = 0;
    double rmse = 0, time = 0;
    for (const auto* t : v) {
      reached += t->reached;
      col += t->collisions;
      rmse += t->tracking_rmse_m;
      time += t->reached ? t->time_to_goal_s : 0.0;
    }
    m += fmt::format("| {} | {} of {} | {:.4f} | {} | {} |\n", c, reached, v.size(),
                     rmse / v.size(), reached ? fmt::format("{:.1f}", time / reached) : "-", col);
  }
  return m;
}

std::string controller_study_csv(const ControllerStudyResult& r) {
  std::string c =
      "map,route,route_length_m,controller,reached,end_reason,time_to_goal_s,tracking_rmse_m,"
      "tracking_max_m,final_error_m,collisions\n";
  for (const auto& t : r.trials)
    // A trial that never arrived has no time to goal: an empty field, not 0.
    c += fmt::format("{},\"{}\",{:.4f},{},{},{},{},{:.5f},{:.5f},{:.5f},{}\n", t.map, t.route,
                     t.route_length_m, t.controller, t.reached ? "true" : "false", t.end_reason,
                     t.reached ? fmt::format("{:.3f}", t.time_to_goal_s) : "", t.tracking_rmse_m,
                     t.tracking_max_m, t.final_error_m, t.collisions);
  return c;
}

}  // namespace swarmmap::runner
