// UMBmark (Borenstein & Feng 1996, "Measurement and correction of systematic odometry errors
// in mobile robots", IEEE Trans. Robotics and Automation 12(6)): the simulated 3pi+ with its
// realistic wheels (profiles/pololu-3pi-plus.yaml) drives a 4 m square five times clockwise
// and five times anticlockwise, closed-loop on its own wheel odometry as the benchmark asks,
// in an empty 7 x 7 m arena. At each return the error eps = true - calculated is taken for
// the wheel odometry and for the EKF (odometry + compass + gyro) run on the same readings.
// Per direction the centre of gravity of the five errors, r_cg = |(x_cg, y_cg)|, and
// E_max,syst = max(r_cg,cw, r_cg,ccw) as Borenstein defines them; also the relative pose
// error per metre (eval/relative_pose_error.hpp, 1 m segments).
//
//   build/bench/umbmark_bench [--profile NAME] [--runs N] [--side M] [--speed M_S] [--seed S]
//                             [--plot DIR]   (estimate-vs-truth PNGs of the first run each way)
//
// Not a timing benchmark: it prints the figures (docs/estimation.md records them).
#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/angle.hpp"
#include "estimation/compass_heading.hpp"
#include "estimation/ekf.hpp"
#include "estimation/wheel_odometry.hpp"
#include "eval/relative_pose_error.hpp"
#include "report/estimate_plot.hpp"
#include "sim/robot_profile.hpp"
#include "sim/simulator.hpp"

namespace swarmmap::bench {
namespace {

struct Options {
  std::string profile = "pololu-3pi-plus";
  int runs = 5;
  double side_m = 4.0;
  double speed_m_s = 0.3;
  std::uint64_t seed = 1;
  std::string plot_dir;  ///< when set: estimate-vs-truth plots of the first run each way
};

struct RunResult {
  Vec2 odometry_error, ekf_error;  ///< true - calculated at the return (m)
  Vec2 gyro_ekf_error;             ///< the same EKF without the compass (odometry + gyro)
  double path_m = 0;
  double odometry_rpe = 0, ekf_rpe = 0, gyro_ekf_rpe = 0;
  double ekf_sigma_m = 0;  ///< sqrt of the trace of the EKF's position covariance at the end
  std::vector<report::EstimateSample> ekf_track, gyro_ekf_track;  ///< every 0.1 s
  world::World arena;  ///< the empty arena driven in (for the plots)
};

// One square, driven on wheel odometry: straight legs with a heading and cross-track hold,
// turns in place, speeds ramped at 0.5 m/s^2 and 3 rad/s^2.
RunResult drive_square(const RobotDescription& d, const Options& o, bool clockwise,
                       std::uint64_t seed) {
  world::World w;
  w.arena = world::Arena{{0, 0}, 7.0, 7.0, 0.1, 0.1};
  const double dt = 0.01;
  sim::Simulator sim(w, {dt, seed});
  const double h = o.side_m / 2;
  const Pose2 start{-h, clockwise ? h : -h, 0.0};
  sim.add_robot(d, start);

  const double r = d.wheel_radius_m, b = d.odometry_axle_m;
  estimation::WheelOdometry odo(r, b);
  odo.reset(start, sim.frame(0).wheel_angle_rad);
  // The EKF believes the profile's slip figure (a calibrated noise model); Ed and Eb are unknown.
  const estimation::EkfConfig ec =
      estimation::ekf_config_for(d, d.motion.enabled ? d.motion.slip_variance_m2_per_m : 1e-6);
  estimation::Ekf ekf(ec), gyro_ekf(ec);
  ekf.reset(start, Eigen::Matrix3d::Zero(), sim.frame(0).wheel_angle_rad);
  gyro_ekf.reset(start, Eigen::Matrix3d::Zero(), sim.frame(0).wheel_angle_rad);
  // Compass noise per component sigma on a unit vector: heading sigma of the same size (rad).
  const double compass_sigma = std::max(d.compass.noise, 1e-3);

  std::vector<eval::PoseSample> odo_samples, ekf_samples, gyro_ekf_samples;
  std::vector<report::EstimateSample> ekf_track, gyro_ekf_track;
  const double turn_sign = clockwise ? -1.0 : 1.0;
  double v = 0, wz = 0;  // commanded body speeds (m/s, rad/s), ramped
  auto command = [&](double v_want, double w_want) {
    const double dv = 0.5 * dt, dw = 3.0 * dt;
    v += std::clamp(v_want - v, -dv, dv);
    wz += std::clamp(w_want - wz, -dw, dw);
    sim.set_command(0, {(v - wz * b / 2) / r, (v + wz * b / 2) / r});
  };
  auto step = [&]() {
    sim.step();
    const SensorFrame& f = sim.frame(0);
    odo.update(f.wheel_angle_rad);
    const auto gyro = f.has_gyro ? std::optional<double>(f.gyro_z_rad_s) : std::nullopt;
    ekf.predict(f.wheel_angle_rad, dt, gyro);
    gyro_ekf.predict(f.wheel_angle_rad, dt, gyro);
    if (f.has_compass)
      ekf.update_compass(estimation::heading_from_compass(f.compass), compass_sigma);
    if (sim.step_index() % 10 == 0) {
      odo_samples.push_back({sim.true_pose(0), odo.pose()});
      ekf_samples.push_back({sim.true_pose(0), ekf.pose()});
      gyro_ekf_samples.push_back({sim.true_pose(0), gyro_ekf.pose()});
      for (auto* f : {&ekf, &gyro_ekf}) {
        const Eigen::Matrix3d P = f->covariance();
        (f == &ekf ? ekf_track : gyro_ekf_track)
            .push_back({sim.time_s(), sim.true_pose(0), f->pose(), {P(0, 0), P(0, 1), P(1, 1)}});
      }
    }
  };

  // Settling tolerances: one encoder count moves the odometry's yaw by r q / b (q = 2 pi /
  // counts per turn; 0.0029 rad on the 3pi+), so a turn can only settle that closely.
  const double q = d.encoders.counts_per_wheel_turn > 0 ? kTwoPi / d.encoders.counts_per_wheel_turn
                                                        : d.encoders.resolution_rad;
  const double yaw_tol = std::max(0.0005, 1.1 * r * q / b);
  const double along_tol = std::max(0.0005, 1.1 * r * q);
  auto give_up = [&](const char* what) {
    throw std::runtime_error(fmt::format("{} did not settle (seed {})", what, seed));
  };
  Vec2 corner = start.position;
  double heading = 0.0;
  for (int leg = 0; leg < 4; ++leg) {
    const Vec2 dir = Vec2::from_angle(heading);
    const Vec2 target = corner + dir * o.side_m;
    // Straight: speed from the remaining distance (stop at 0.5 m/s^2), steer onto the line.
    for (int guard = 0;; ++guard) {
      if (guard == 60000) give_up("a straight leg");
      const Pose2 p = odo.pose();
      const double along = dir.dot(target - p.position);
      const double cross = dir.cross(p.position - corner);  // left of the line > 0
      if (along <= along_tol && std::abs(v) < 1e-3) break;
      const double v_want =
          std::clamp(std::sqrt(2 * 0.45 * std::max(along, 0.0)), 0.0, o.speed_m_s);
      const double yaw_err = wrap_angle(heading - p.yaw) - 4.0 * cross;
      command(along > along_tol ? v_want : 0.0, std::clamp(3.0 * yaw_err, -1.0, 1.0));
      step();
    }
    // Turn in place by 90 deg toward the next leg.
    heading = wrap_angle(heading + turn_sign * kPi / 2);
    for (int guard = 0;; ++guard) {
      if (guard == 6000) give_up("a turn");
      const double err = wrap_angle(heading - odo.pose().yaw);
      if (std::abs(err) < yaw_tol && std::abs(wz) < 1e-3) break;
      const double w_want =
          std::clamp(std::copysign(std::sqrt(2 * 2.5 * std::abs(err)), err), -2.0, 2.0);
      command(0.0, std::abs(err) < yaw_tol ? 0.0 : w_want);
      step();
    }
    corner = target;
  }
  for (int i = 0; i < 50; ++i) {  // come to rest
    command(0, 0);
    step();
  }
  RunResult out;
  const Pose2 t = sim.true_pose(0);
  out.odometry_error = t.position - odo.pose().position;
  out.ekf_error = t.position - ekf.pose().position;
  out.gyro_ekf_error = t.position - gyro_ekf.pose().position;
  out.gyro_ekf_rpe = eval::relative_pose_error(gyro_ekf_samples, 1.0).rpe_m_per_m;
  out.path_m = odo.distance_m();
  out.odometry_rpe = eval::relative_pose_error(odo_samples, 1.0).rpe_m_per_m;
  out.ekf_rpe = eval::relative_pose_error(ekf_samples, 1.0).rpe_m_per_m;
  const Eigen::Matrix3d P = ekf.covariance();
  out.ekf_sigma_m = std::sqrt(P(0, 0) + P(1, 1));
  out.ekf_track = std::move(ekf_track);
  out.arena = w;
  out.gyro_ekf_track = std::move(gyro_ekf_track);
  return out;
}

int run(const Options& o) {
  const RobotDescription d = sim::load_robot_profile_named(o.profile).description;
  fmt::print("UMBmark: profile {} (motion model {}), {} m squares, {} runs each way, {} m/s\n",
             o.profile, d.motion.enabled ? "on" : "off", o.side_m, o.runs, o.speed_m_s);
  if (d.motion.enabled)
    fmt::print(
        "  Ed = {:.4f}, Eb = {:.4f} (axle {} m x {} / believed {} m), slip k0 = {:g} m^2/m\n",
        d.motion.wheel_diameter_ratio, d.axle_length_m * d.motion.axle_scale / d.odometry_axle_m,
        d.axle_length_m, d.motion.axle_scale, d.odometry_axle_m, d.motion.slip_variance_m2_per_m);
  double emax[3] = {0, 0, 0};  // odometry, EKF, EKF without compass
  double path = 0, worst_odo = 0, worst_ekf = 0, worst_gyro = 0;
  for (int dir = 0; dir < 2; ++dir) {
    const bool cw = dir == 0;
    Vec2 cg_odo, cg_ekf, cg_gyro;
    double rpe_odo = 0, rpe_ekf = 0, rpe_gyro = 0;
    fmt::print(
        "\n{}:\n  run  odometry eps_x eps_y (m)   EKF eps_x eps_y (m)   EKF 1-sigma (m)"
        "   odometry+gyro EKF eps_x eps_y (m)\n",
        cw ? "clockwise" : "anticlockwise");
    for (int k = 0; k < o.runs; ++k) {
      const RunResult r = drive_square(d, o, cw, o.seed * 1000 + dir * 100 + k);
      fmt::print(
          "  {:3d}  {:+8.4f} {:+8.4f}           {:+8.4f} {:+8.4f}        {:.4f}            "
          "{:+8.4f} {:+8.4f}\n",
          k + 1, r.odometry_error.x, r.odometry_error.y, r.ekf_error.x, r.ekf_error.y,
          r.ekf_sigma_m, r.gyro_ekf_error.x, r.gyro_ekf_error.y);
      if (k == 0 && !o.plot_dir.empty()) {
        const char* way = cw ? "cw" : "ccw";
        // Ellipses every 10 s of the 0.1 s samples.
        report::plot_estimate(r.arena, r.ekf_track, report::EllipseSpacing{100, 0.0},
                              fmt::format("UMBmark {} run 1, EKF (odometry + gyro + compass)", way),
                              fmt::format("{}/umbmark_{}_ekf.png", o.plot_dir, way));
        report::plot_estimate(r.arena, r.gyro_ekf_track, report::EllipseSpacing{100, 0.0},
                              fmt::format("UMBmark {} run 1, EKF (odometry + gyro)", way),
                              fmt::format("{}/umbmark_{}_gyro_ekf.png", o.plot_dir, way));
      }
      cg_gyro = cg_gyro + r.gyro_ekf_error / o.runs;
      rpe_gyro += r.gyro_ekf_rpe / o.runs;
      worst_gyro = std::max(worst_gyro, r.gyro_ekf_error.norm());
      cg_odo = cg_odo + r.odometry_error / o.runs;
      cg_ekf = cg_ekf + r.ekf_error / o.runs;
      rpe_odo += r.odometry_rpe / o.runs;
      rpe_ekf += r.ekf_rpe / o.runs;
      path = r.path_m;
      worst_odo = std::max(worst_odo, r.odometry_error.norm());
      worst_ekf = std::max(worst_ekf, r.ekf_error.norm());
    }
    fmt::print(
        "  centre of gravity: odometry ({:+.4f}, {:+.4f}) r_cg = {:.4f} m;"
        " EKF ({:+.4f}, {:+.4f}) r_cg = {:.4f} m\n",
        cg_odo.x, cg_odo.y, cg_odo.norm(), cg_ekf.x, cg_ekf.y, cg_ekf.norm());
    fmt::print("  centre of gravity, odometry + gyro EKF: ({:+.4f}, {:+.4f}) r_cg = {:.4f} m\n",
               cg_gyro.x, cg_gyro.y, cg_gyro.norm());
    fmt::print(
        "  rpe_m_per_m (1 m segments): odometry {:.4f}, EKF {:.4f}, odometry + gyro EKF {:.4f}\n",
        rpe_odo, rpe_ekf, rpe_gyro);
    emax[2] = std::max(emax[2], cg_gyro.norm());
    emax[0] = std::max(emax[0], cg_odo.norm());
    emax[1] = std::max(emax[1], cg_ekf.norm());
  }
  fmt::print(
      "\nE_max,syst: odometry {:.4f} m ({:.2f} % of the {:.2f} m path), EKF {:.4f} m ({:.2f} %)\n",
      emax[0], 100 * emax[0] / path, path, emax[1], 100 * emax[1] / path);
  fmt::print("E_max,syst without the compass (odometry + gyro EKF): {:.4f} m ({:.2f} %)\n", emax[2],
             100 * emax[2] / path);
  fmt::print(
      "largest single return error: odometry {:.4f} m ({:.2f} %), EKF {:.4f} m ({:.2f} %), "
      "odometry + gyro EKF {:.4f} m ({:.2f} %)\n",
      worst_odo, 100 * worst_odo / path, worst_ekf, 100 * worst_ekf / path, worst_gyro,
      100 * worst_gyro / path);
  return 0;
}

}  // namespace
}  // namespace swarmmap::bench

int main(int argc, char** argv) {
  swarmmap::bench::Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--profile")
      o.profile = v;
    else if (k == "--runs")
      o.runs = std::atoi(v.c_str());
    else if (k == "--side")
      o.side_m = std::atof(v.c_str());
    else if (k == "--speed")
      o.speed_m_s = std::atof(v.c_str());
    else if (k == "--seed")
      o.seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (k == "--plot")
      o.plot_dir = v;
    else {
      fmt::print(stderr, "umbmark_bench: unknown option {}\n", k);
      return 2;
    }
  }
  if (argc % 2 == 0 || o.runs < 1 || !(o.side_m > 0) || !(o.speed_m_s > 0)) {
    fmt::print(
        stderr,
        "usage: umbmark_bench [--profile NAME] [--runs N] [--side M] [--speed M_S] [--seed S] "
        "[--plot DIR]\n");
    return 2;
  }
  try {
    return swarmmap::bench::run(o);
  } catch (const std::exception& e) {
    fmt::print(stderr, "umbmark_bench: error: {}\n", e.what());
    return 2;
  }
}
