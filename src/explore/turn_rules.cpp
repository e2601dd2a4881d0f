#include "explore/turn_rules.hpp"

#include "core/error.hpp"

namespace swarmmap::explore {

void validate(const ThesisExplorerConfig& c) {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw Error(std::string("thesis explorer: ") + what);
  };
  need(c.base_wheel_speed_rad_s > 0, "base_wheel_speed_rad_s must be > 0");
  need(c.ramp_start > 0 && c.ramp_start <= 1, "ramp_start must be in (0, 1]");
  need(c.ramp_step > 0 && c.ramp_step <= 1, "ramp_step must be in (0, 1]");
  need(c.corridor_side_cm > 0 && c.ds0_min_corridor_cm > 0 && c.ds0_min_open_cm > 0 &&
           c.ds0_min_mixed_cm > 0,
       "corridor and ds0_min distances must be > 0 cm");
  need(c.brake_cm >= 0 && c.rear_turn_front_cm >= 0, "brake and rear-turn distances must be >= 0");
  need(c.start_scan_turns >= 0 && c.start_scan_turns <= 64, "start_scan_turns must be in [0, 64]");
  need(c.turn_kp > 0 && c.turn_ki >= 0 && c.turn_kd >= 0, "turn PID gains: kp > 0, ki, kd >= 0");
  need(c.turn_clamp_rad_s > 0, "turn_clamp_rad_s must be > 0");
  need(c.turn_tolerance_rad > 0 && c.turn_tolerance_rad < 0.4, "turn_tolerance_rad in (0, 0.4)");
  need(c.ring_radius_cm >= 0, "ring_radius_cm must be >= 0");
  need(c.stopped_wheel_delta_rad > 0 && c.stop_max_steps >= 1, "stop detection settings");
}

double ds0_min_cm(const RingReadingsCm& d, const ThesisExplorerConfig& c) {
  const bool right_narrow = d[2] < c.corridor_side_cm, left_narrow = d[4] < c.corridor_side_cm;
  if (right_narrow && left_narrow) return c.ds0_min_corridor_cm;
  if (!right_narrow && !left_narrow) return c.ds0_min_open_cm;
  return c.ds0_min_mixed_cm;
}

bool keep_driving(const RingReadingsCm& d, const ThesisExplorerConfig& c) {
  return (d[0] >= d[2] && d[0] >= d[4]) || d[0] > ds0_min_cm(d, c);
}

bool emergency_brake(const RingReadingsCm& d, const ThesisExplorerConfig& c) {
  if (c.prototype != ThesisPrototype::Two) return false;
  return d[0] <= c.brake_cm || d[1] <= c.brake_cm || d[5] <= c.brake_cm;
}

bool rear_most_open(const RingReadingsCm& d) {
  for (int k : {0, 1, 2, 4, 5})
    if (!(d[3] > d[k])) return false;
  return true;
}

bool dead_end_stop(const RingReadingsCm& d, const ThesisExplorerConfig& c) {
  return c.prototype == ThesisPrototype::One && c.p1_dead_end_stop && rear_most_open(d) &&
         d[0] < c.rear_turn_front_cm;
}

namespace {
TurnDecision random_turn(Rng& rng) {
  return {rng.below(2) == 0 ? -1 : +1, TurnReason::RandomTie};
}
}  // namespace

TurnDecision decide_turn_prototype2(const RingReadingsCm& d, bool braked,
                                    const ThesisExplorerConfig& c, Rng& rng) {
  if (braked) {
    if (d[1] <= c.brake_cm) return {+1, TurnReason::BrakeFrontRight};
    if (d[5] <= c.brake_cm) return {-1, TurnReason::BrakeFrontLeft};
  }
  if (rear_most_open(d) && d[0] < c.rear_turn_front_cm) return {4, TurnReason::RearOpen};
  if (d[1] == d[5] && c.tie_break == TieBreak::Random) return random_turn(rng);
  if (d[1] >= d[5]) return {-1, TurnReason::RightMoreOpen};
  if (d[5] >= d[1]) return {+1, TurnReason::LeftMoreOpen};
  return random_turn(rng);  // unordered readings (NaN): the thesis's last resort
}

TurnDecision decide_turn_prototype1(const RingReadingsCm& d, const ThesisExplorerConfig& c,
                                    Rng& rng) {
  if (rear_most_open(d) && (!c.p1_rear_turn_front_limit || d[0] < c.rear_turn_front_cm))
    return {4, TurnReason::RearOpen};
  if (d[2] > d[4]) return {-1, TurnReason::RightMoreOpen};
  if (d[4] > d[2]) return {+1, TurnReason::LeftMoreOpen};
  return random_turn(rng);
}

const char* to_string(TurnReason r) {
  switch (r) {
    case TurnReason::BrakeFrontRight:
      return "brake_front_right";
    case TurnReason::BrakeFrontLeft:
      return "brake_front_left";
    case TurnReason::RearOpen:
      return "rear_open";
    case TurnReason::RightMoreOpen:
      return "right_more_open";
    case TurnReason::LeftMoreOpen:
      return "left_more_open";
    case TurnReason::RandomTie:
      return "random_tie";
  }
  return "?";
}

}  // namespace swarmmap::explore
