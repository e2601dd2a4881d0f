// Every number of the thesis explorer (FACTS.md section 3, thesis chapter 9), with the thesis's
// values as defaults. Distances are in cm measured from the robot centre, as the controllers
// compare them (sensor value + 8 cm ring radius); speeds in rad/s of the wheels.
#pragma once

namespace swarmmap::explore {

/// Which explorer of the thesis: prototype 1 (chapter 9.1, no emergency brake, turns on ds_2 vs
/// ds_4) or prototype 2 (chapter 9.2, emergency brake, turns on ds_1 vs ds_5).
enum class ThesisPrototype { One = 1, Two = 2 };

/// Prototype 2's tie ds_1 == ds_5 (both see nothing, say). The code as described tests
/// "ds1 >= ds5 -> -45" first, so a tie turns right (Literal); Random draws +-45 from the run's
/// stream instead.
enum class TieBreak { Literal, Random };

struct ThesisExplorerConfig {
  ThesisPrototype prototype = ThesisPrototype::Two;

  // Straight segments: both wheels at base * c, c = ramp_start, +ramp_step per step, up to 1.
  double base_wheel_speed_rad_s = 8.0;
  double ramp_start = 0.01;
  double ramp_step = 0.05;

  // Keep driving while (ds0 >= ds2 and ds0 >= ds4) or ds0 > ds0_min, with ds0_min = 30 cm when
  // ds2 < 100 cm and ds4 < 100 cm (a corridor) and 100 cm when both are >= 100 cm (thesis l.886,
  // 9.1.2 / 9.2.1). The text leaves one side < 100 and the other >= 100 undefined:
  // ds0_min_mixed_cm is that case. 100 (the default) reads it as open, the code's reading
  // before it was a setting; 30 reads it as a corridor (then the robot drives on toward a wall
  // with one open side, which decides whether corridor 3 of map 1 can be entered).
  double corridor_side_cm = 100.0;
  double ds0_min_corridor_cm = 30.0;
  double ds0_min_open_cm = 100.0;
  double ds0_min_mixed_cm = 100.0;

  // Prototype 2 emergency brake: ds0, ds1 or ds5 <= brake_cm. The text says 10 cm; the code
  // used 15.5 cm (FACTS.md section 3).
  double brake_cm = 15.5;
  // Prototype 2 turns 180 deg when ds3 exceeds every other sensor and ds0 < this (cm).
  double rear_turn_front_cm = 70.0;
  // Prototype 1, read literally (l.897, l.899): "El unico caso en el que se hace un ajuste de
  // 180 grados es cuando el valor del sensor de distancia trasero, ds_3, es mayor al valor del
  // resto", decided at the ordinary stop. Two additions taken from prototype 2's code, off by
  // default: p1_rear_turn_front_limit also asks ds0 < rear_turn_front_cm for the 180;
  // p1_dead_end_stop also stops a segment when the rear is the most open and ds0 <
  // rear_turn_front_cm, even with the front more open than the sides.
  bool p1_rear_turn_front_limit = false;
  bool p1_dead_end_stop = false;
  TieBreak tie_break = TieBreak::Literal;

  // Start: turn in place start_scan_turns x 45 deg (a full scan).
  int start_scan_turns = 8;

  // Turn in place: PID on the heading error e (rad), per control step (no dt, as the thesis's
  // loop), u = kp e + ki sum(e) + kd (e - e_prev); wheels -+u * axle / r, each clamped to
  // +-turn_clamp_rad_s; done when |e| < turn_tolerance_rad.
  double turn_kp = 15.0;
  double turn_ki = 0.001;
  double turn_kd = 1.0;
  double turn_clamp_rad_s = 0.2;
  double turn_tolerance_rad = 0.003;

  // Reading conversion: distance from the centre (cm) = table distance (cm) + ring radius.
  double ring_radius_cm = 8.0;

  // A stop is complete when both wheels turn less than this per step (rad), or after
  // stop_max_steps steps; then the node is taken and the turn decided.
  double stopped_wheel_delta_rad = 1e-4;
  int stop_max_steps = 200;
};

/// Checks ranges; an Error naming the setting otherwise.
void validate(const ThesisExplorerConfig& config);

}  // namespace swarmmap::explore
