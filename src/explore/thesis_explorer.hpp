// The thesis explorer (chapter 9; FACTS.md section 3), one robot, from its SensorFrame alone:
//   start scan (start_scan_turns x 45 deg in place) -> straight segment (wheel ramp) -> stop ->
//   node -> turn decision -> PID turn to the new multiple of 45 deg -> straight segment ...
// Prototype 2 adds the emergency brake. The heading comes from the caller (the compass, through
// estimation), so this module stays independent of how the heading is estimated.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "core/sensor_frame.hpp"
#include "explore/explorer.hpp"
#include "explore/thesis_explorer_config.hpp"
#include "explore/thesis_turn_controller.hpp"
#include "explore/turn_rules.hpp"
#include "mapping/distance_sensor_model.hpp"

namespace swarmmap::explore {

enum class ExplorerPhase { StartScan, Driving, Stopping, Turning };

/// What happened during the last step (for the agent, the recorder and the tests).
struct ExplorerStep {
  ExplorerPhase phase = ExplorerPhase::StartScan;
  bool driving = false;                  ///< straight-line motion commanded this step
  bool node = false;                     ///< a stop between segments was completed this step
  bool emergency_brake = false;          ///< the segment ended by the emergency brake this step
  std::optional<TurnDecision> decision;  ///< the turn chosen at this node
};

class ThesisExplorer final : public Explorer {
 public:
  /// Needs at least six distance sensors (ds_0..ds_5) and positive wheel radius and axle; an Error
  /// otherwise. `rng` is this robot's stream for the random choices.
  ThesisExplorer(const RobotDescription& description, ThesisExplorerConfig config, Rng rng);

  /// One control step. heading_rad: the robot's heading (rad) from its compass.
  WheelCommand step(const SensorFrame& frame, double heading_rad);
  /// The same step behind the Explorer interface (it uses the frame and the heading only; it
  /// never sets a goal or an end).
  ExplorerOutput explore(const ExplorerInput& input) override;
  const char* kind() const override { return "thesis"; }

  /// The readings of the last step as the thesis compares them (cm from the robot centre).
  RingReadingsCm readings_cm(const SensorFrame& frame) const;
  const ExplorerStep& last() const { return last_; }
  ExplorerPhase phase() const { return phase_; }
  std::int64_t nodes() const { return nodes_; }
  /// Target heading as a multiple of 45 deg (counter-clockwise from world +x).
  int target_heading_45() const { return target_k_; }
  const ThesisExplorerConfig& config() const { return config_; }

 private:
  void begin_turn(int steps_45);
  WheelCommand drive(const RingReadingsCm& d, const SensorFrame& frame);

  ThesisExplorerConfig config_;
  Rng rng_;
  std::vector<mapping::DistanceSensorModel> models_;
  ThesisTurnController turn_;
  ExplorerPhase phase_ = ExplorerPhase::StartScan;
  ExplorerStep last_;
  bool started_ = false;
  int scan_turns_left_ = 0;
  int target_k_ = 0;
  double ramp_c_ = 0.0;
  bool braked_ = false;
  int stop_steps_ = 0;
  std::array<double, 2> prev_wheels_{0.0, 0.0};
  std::int64_t nodes_ = 0;
};

const char* to_string(ExplorerPhase p);

}  // namespace swarmmap::explore
