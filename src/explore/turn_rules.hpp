// The thesis explorer's decisions as pure functions of one set of readings, so each rule can be
// tested on its own. Readings are distances from the robot centre in cm, indexed as the thesis
// names the sensors: ds_0 front, ds_1 front-right, ds_2 right, ds_3 rear, ds_4 left, ds_5
// front-left (prototype 2, 45 deg apart; prototype 1 keeps the names on its 60 deg ring).
// A turn is a change of the target heading in steps of 45 deg (+ = counter-clockwise = left).
#pragma once

#include <array>

#include "core/rng.hpp"
#include "explore/thesis_explorer_config.hpp"

namespace swarmmap::explore {

using RingReadingsCm = std::array<double, 6>;

enum class TurnReason {
  BrakeFrontRight,  ///< P2: braked with ds1 <= brake: +45
  BrakeFrontLeft,   ///< P2: braked with ds5 <= brake: -45
  RearOpen,         ///< ds3 larger than every other sensor: 180
  RightMoreOpen,    ///< P2: ds1 >= ds5 / P1: ds2 > ds4: -45
  LeftMoreOpen,     ///< P2: ds5 > ds1 / P1: ds4 > ds2: +45
  RandomTie         ///< equal sides: +-45 at random
};

struct TurnDecision {
  int steps_45 = 0;  ///< -1, +1 or 4 (180 deg)
  TurnReason reason = TurnReason::RightMoreOpen;
};

/// ds0_min: ds0_min_corridor_cm when ds2 and ds4 are both < corridor_side_cm, ds0_min_open_cm
/// when both are >= it, ds0_min_mixed_cm when one is below and the other not (l.886 leaves it).
double ds0_min_cm(const RingReadingsCm& d, const ThesisExplorerConfig& c);
/// The straight-segment condition: (ds0 >= ds2 and ds0 >= ds4) or ds0 > ds0_min.
bool keep_driving(const RingReadingsCm& d, const ThesisExplorerConfig& c);
/// Prototype 2 only: ds0, ds1 or ds5 <= brake_cm. Always false for prototype 1.
bool emergency_brake(const RingReadingsCm& d, const ThesisExplorerConfig& c);
/// ds3 strictly larger than each of the other five.
bool rear_most_open(const RingReadingsCm& d);
/// Prototype 1's dead-end stop, a named addition (p1_dead_end_stop, off by default; not in 9.1):
/// when the rear is the most open direction, the robot also stops once ds0 <
/// rear_turn_front_cm, even with the front larger than the sides. Always false for prototype 2,
/// whose brake covers that case, and for prototype 1 unless p1_dead_end_stop.
bool dead_end_stop(const RingReadingsCm& d, const ThesisExplorerConfig& c);

/// Prototype 2 (chapter 9.2.1, as coded): after a brake, away from the near front-diagonal
/// (+45 if ds1 <= brake, else -45 if ds5 <= brake); else 180 if the rear is the most open and
/// ds0 < rear_turn_front_cm; else -45 if ds1 >= ds5, +45 if ds5 > ds1 (tie per tie_break).
TurnDecision decide_turn_prototype2(const RingReadingsCm& d, bool braked,
                                    const ThesisExplorerConfig& c, Rng& rng);
/// Prototype 1 (chapter 9.1.2, l.897/l.899): 180 when ds3 is larger than every other sensor
/// ("the only case of a 180 deg turn"), and, only with p1_rear_turn_front_limit, ds0 <
/// rear_turn_front_cm (prototype 2's front condition); else 45 deg toward the more open side
/// (-45 if ds2 > ds4, +45 if ds4 > ds2); equal sides: random +-45.
TurnDecision decide_turn_prototype1(const RingReadingsCm& d, const ThesisExplorerConfig& c,
                                    Rng& rng);

const char* to_string(TurnReason r);

}  // namespace swarmmap::explore
