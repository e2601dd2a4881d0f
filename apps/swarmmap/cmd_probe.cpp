// `swarmmap probe WORLD --robot PROFILE --pose X,Y,YAW [--samples N] [--seed S] [--size WxH |
// --resolution M] [--cell-size M]`: places one
// robot in a world and prints, as JSON, what its devices read there: each distance sensor's
// name, type, Webots value, distance and hit point (or null), the compass vector, the GPS
// position and, for a lidar, one full turn at standstill. With --samples N, the devices are
// sampled N times (fresh noise each time) and each distance sensor also gets the mean and
// standard deviation of its value. docs/sensors.md describes the keys.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "core/error.hpp"
#include "sim/robot_profile.hpp"
#include "sim/simulator.hpp"
#include "world/load_world.hpp"

namespace swarmmap::cli {
namespace {

using nlohmann::json;

Pose2 parse_pose(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(part, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(x))
      throw Error(fmt::format("--pose '{}': '{}' is not a number (expected X,Y,YAW in m, m, rad)",
                              text, part));
    v.push_back(x);
  }
  if (v.size() != 3 || (!text.empty() && text.back() == ','))
    throw Error(fmt::format("--pose '{}': expected three numbers X,Y,YAW (m, m, rad)", text));
  return {v[0], v[1], v[2]};
}

json point(const std::optional<Vec2>& p) {
  if (!p) return nullptr;
  return json::array({p->x, p->y});
}

json finite_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

struct ProbeArgs {
  std::string world;
  std::string robot = "thesis-webots";
  std::string pose;
  int samples = 0;
  std::uint64_t seed = 0;
  std::string size;         ///< bitmaps: WxH metres
  double resolution = 0.0;  ///< bitmaps: m/pixel
  double cell = 0.0;        ///< Moving AI maps: m per cell
};

int run_probe(const ProbeArgs& a) {
  const std::string& world_path = a.world;
  const std::string& pose_text = a.pose;
  const int samples = a.samples;
  const std::uint64_t seed = a.seed;
  const Pose2 pose = parse_pose(pose_text);
  const world::LoadOptions options =
      world::load_options_from_flags(a.world, a.size, a.resolution, a.cell);
  const sim::RobotProfile profile = sim::load_robot_profile_named(a.robot);
  const world::LoadedWorld loaded = world::load_world(world_path, options);
  for (const auto& w : loaded.warnings) std::fprintf(stderr, "swarmmap: warning: %s\n", w.c_str());
  sim::SimulatorConfig config;
  if (profile.control_step_s > 0) config.dt_s = profile.control_step_s;
  config.seed = seed;
  sim::Simulator sim(loaded.world, config);
  try {
    sim.add_robot(profile.description, pose);
  } catch (const Error& e) {
    throw Error(fmt::format("--pose {}: {}", pose_text, e.message()));
  }

  const RobotDescription& d = profile.description;
  const std::size_t n = d.distance_sensors.size();
  json sensors = json::array();
  const auto& first = sim.distance_readings(0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& s = d.distance_sensors[k];
    sensors.push_back(
        {{"name", s.name},
         {"type", swarmmap::to_string(s.type)},
         {"value", first[k].value},
         {"distance_m", first[k].distance_m ? json(*first[k].distance_m) : json(nullptr)},
         {"hit", point(first[k].hit_point)}});
  }
  if (samples > 0) {
    // Welford's running mean and sum of squared deviations (exact 0 for constant values).
    std::vector<double> mean(n, 0.0), m2(n, 0.0);
    for (int i = 0; i < samples; ++i) {
      if (i > 0) sim.resample_sensors();  // sample 0 is the placement reading
      const auto& r = sim.distance_readings(0);
      for (std::size_t k = 0; k < n; ++k) {
        const double delta = r[k].value - mean[k];
        mean[k] += delta / (i + 1);
        m2[k] += delta * (r[k].value - mean[k]);
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      sensors[k]["samples"] = samples;
      sensors[k]["mean"] = mean[k];
      sensors[k]["std"] = samples > 1 ? std::sqrt(m2[k] / (samples - 1)) : 0.0;  // sample sd
    }
  }
  json out;
  out["world"] = world_path;
  out["robot"] = d.name;
  out["profile"] = profile.path;
  out["pose"] = {{"x", pose.x()}, {"y", pose.y()}, {"yaw", pose.yaw}};
  out["seed"] = seed;
  out["sensors"] = sensors;
  const SensorFrame& f = sim.frame(0);
  if (d.compass.present) {
    out["compass"] = json::array({f.compass[0], f.compass[1], f.compass[2]});
    out["compass_heading_rad"] = std::atan2(f.compass[0], f.compass[1]);
  } else {
    out["compass"] = nullptr;
  }
  out["gps"] = point(sim.gps(0));
  out["encoders_rad"] = json::array({f.wheel_angle_rad[0], f.wheel_angle_rad[1]});
  // Lidars: one full turn with the robot standing still.
  json lidars = json::array();
  if (!d.lidars.empty()) {
    double turn_s = 0;
    for (const auto& l : d.lidars) turn_s = std::max(turn_s, 1.0 / l.rate_hz);
    const auto steps = static_cast<long>(std::ceil(turn_s / sim.dt_s())) + 1;
    std::vector<bool> done(d.lidars.size(), false);
    for (long i = 0; i < steps; ++i) {
      sim.step();
      for (std::size_t k = 0; k < d.lidars.size(); ++k)
        if (sim.frame(0).lidar_fresh[k]) done[k] = true;
    }
    for (std::size_t k = 0; k < d.lidars.size(); ++k) {
      const LidarScan& s = sim.frame(0).lidar_scans[k];
      json ranges = json::array();
      for (float r : s.ranges_m) ranges.push_back(finite_or_null(r));
      lidars.push_back({{"name", d.lidars[k].name},
                        {"complete", static_cast<bool>(done[k])},
                        {"angle_min_rad", s.angle_min_rad},
                        {"angle_increment_rad", s.angle_increment_rad},
                        {"max_range_m", s.max_range_m},
                        {"ranges_m", ranges}});
    }
  }
  out["lidars"] = lidars;
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

const CommandRegistration reg{
    {"probe", "Place a robot in a world and print what its sensors read (JSON)", 40,
     [](CLI::App& app) -> CommandRunner {
       auto a = std::make_shared<ProbeArgs>();
       app.add_option("world", a->world,
                      "world file (swarmmap YAML, .wbt, Stage .world, ROS map, bitmap, .map)")
           ->required();
       app.add_option("--robot", a->robot, "robot profile name (profiles/NAME.yaml) or path")
           ->capture_default_str();
       app.add_option("--pose", a->pose, "pose X,Y,YAW (m, m, rad)")->required();
       app.add_option("--samples", a->samples, "sample the sensors N times: mean and std")
           ->check(integer_in(1, 1000000));
       app.add_option("--seed", a->seed, "run seed for the sensor noise")->capture_default_str();
       app.add_option("--size", a->size,
                      "bitmap worlds: size in metres, WIDTHxHEIGHT (e.g. 16x16)");
       app.add_option("--resolution", a->resolution,
                      "bitmap worlds: metres per pixel instead of --size (as map_server)")
           ->check(positive_number());
       app.add_option("--cell-size,--cell", a->cell,
                      "Moving AI maps: cell edge in metres (default 1; alias --cell)")
           ->check(positive_number());
       return [a] { return run_probe(*a); };
     }}};

}  // namespace
}  // namespace swarmmap::cli
