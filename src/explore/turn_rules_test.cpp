#include "explore/turn_rules.hpp"

#include <gtest/gtest.h>

namespace swarmmap::explore {
namespace {

// Readings in cm from the centre: {ds0, ds1, ds2, ds3, ds4, ds5}.
const ThesisExplorerConfig kP2{};
ThesisExplorerConfig p1() {
  ThesisExplorerConfig c;
  c.prototype = ThesisPrototype::One;
  return c;
}

TEST(TurnRules, Ds0MinIs30InACorridorElse100) {
  EXPECT_EQ(ds0_min_cm({150, 50, 40, 50, 60, 50}, kP2), 30.0);    // both sides < 100
  EXPECT_EQ(ds0_min_cm({150, 50, 40, 50, 100, 50}, kP2), 100.0);  // left exactly 100: open
  EXPECT_EQ(ds0_min_cm({150, 50, 120, 50, 60, 50}, kP2), 100.0);
}

TEST(TurnRules, Ds0MinMixedSidesIsItsOwnSetting) {
  // l.886 defines both sides < 100 (30) and both >= 100 (100); one of each is ds0_min_mixed_cm.
  ThesisExplorerConfig c = p1();
  const RingReadingsCm mixed{60, 50, 150, 50, 40, 50};  // right open, left narrow
  EXPECT_EQ(ds0_min_cm(mixed, c), 100.0);               // the default: read as open
  EXPECT_FALSE(keep_driving(mixed, c));                 // 60 <= 100 and the right beats the front
  c.ds0_min_mixed_cm = 30.0;                            // read as a corridor
  EXPECT_EQ(ds0_min_cm(mixed, c), 30.0);
  EXPECT_TRUE(keep_driving(mixed, c));                          // 60 > 30: drives on
  EXPECT_EQ(ds0_min_cm({60, 50, 40, 50, 150, 50}, c), 30.0);    // the mirror case
  EXPECT_EQ(ds0_min_cm({60, 50, 40, 50, 60, 50}, c), 30.0);     // both narrow: corridor
  EXPECT_EQ(ds0_min_cm({60, 50, 140, 50, 150, 50}, c), 100.0);  // both open
  c.ds0_min_mixed_cm = 0.0;
  EXPECT_ANY_THROW(validate(c));
}

TEST(TurnRules, KeepDrivingWhileTheFrontIsTheMostOpenOrFar) {
  // Figure 49: front larger than both sides -> keep going, however close.
  EXPECT_TRUE(keep_driving({25, 20, 20, 50, 24, 20}, kP2));
  // Figure 50: a side more open than the front, front within ds0_min (open: 100) -> stop.
  EXPECT_FALSE(keep_driving({90, 60, 150, 50, 40, 60}, kP2));
  EXPECT_FALSE(keep_driving({100, 60, 150, 50, 40, 60}, kP2));  // ds0 > ds0_min is strict
  EXPECT_TRUE(keep_driving({101, 60, 150, 50, 40, 60}, kP2));
  // In a corridor (both sides < 100) the front may come to 30 cm before stopping.
  EXPECT_TRUE(keep_driving({31, 20, 40, 50, 30, 20}, kP2));
  EXPECT_FALSE(keep_driving({30, 20, 40, 50, 30, 20}, kP2));
}

TEST(TurnRules, EmergencyBrakeAt15_5cmOnFrontSensorsPrototype2Only) {
  EXPECT_TRUE(emergency_brake({15.5, 50, 50, 50, 50, 50}, kP2));
  EXPECT_TRUE(emergency_brake({80, 15.0, 50, 50, 50, 50}, kP2));
  EXPECT_TRUE(emergency_brake({80, 50, 50, 50, 50, 12}, kP2));
  EXPECT_FALSE(emergency_brake({15.6, 15.6, 9, 9, 9, 15.6}, kP2));  // ds2/ds3/ds4 do not brake
  EXPECT_FALSE(emergency_brake({10, 10, 10, 10, 10, 10}, p1()));    // prototype 1 has none
}

TEST(TurnRules, Prototype2AfterBrakeTurnsAwayFromTheNearDiagonal) {
  Rng rng(1);
  auto t = decide_turn_prototype2({40, 14, 50, 30, 50, 90}, true, kP2, rng);
  EXPECT_EQ(t.steps_45, +1);
  EXPECT_EQ(t.reason, TurnReason::BrakeFrontRight);
  t = decide_turn_prototype2({40, 90, 50, 30, 50, 15.5}, true, kP2, rng);
  EXPECT_EQ(t.steps_45, -1);
  EXPECT_EQ(t.reason, TurnReason::BrakeFrontLeft);
  // Both diagonals near: the ds1 test comes first.
  EXPECT_EQ(decide_turn_prototype2({40, 10, 50, 30, 50, 10}, true, kP2, rng).steps_45, +1);
  // Braked on ds0 alone: the ordinary comparison decides (ds1 90 >= ds5 60 -> right).
  t = decide_turn_prototype2({15, 90, 50, 30, 50, 60}, true, kP2, rng);
  EXPECT_EQ(t.steps_45, -1);
  EXPECT_EQ(t.reason, TurnReason::RightMoreOpen);
  // Not braked: a near ds1 does not trigger the brake rule.
  EXPECT_EQ(decide_turn_prototype2({40, 14, 50, 30, 50, 90}, false, kP2, rng).steps_45, +1);
}

TEST(TurnRules, Prototype2RearTurnNeedsAClosedFront) {
  Rng rng(1);
  auto t = decide_turn_prototype2({60, 30, 40, 200, 40, 30}, false, kP2, rng);
  EXPECT_EQ(t.steps_45, 4);
  EXPECT_EQ(t.reason, TurnReason::RearOpen);
  // Front at 70 cm (not < 70): no 180, the diagonals decide.
  EXPECT_EQ(decide_turn_prototype2({70, 30, 40, 200, 40, 35}, false, kP2, rng).steps_45, +1);
  // The rear must beat every sensor, strictly.
  EXPECT_EQ(decide_turn_prototype2({60, 30, 200, 200, 40, 30}, false, kP2, rng).steps_45, -1);
}

TEST(TurnRules, Prototype2DiagonalsAndTies) {
  Rng rng(1);
  EXPECT_EQ(decide_turn_prototype2({60, 120, 40, 50, 40, 119}, false, kP2, rng).steps_45, -1);
  EXPECT_EQ(decide_turn_prototype2({60, 119, 40, 50, 40, 120}, false, kP2, rng).steps_45, +1);
  // A tie goes right under the literal rule ...
  auto t = decide_turn_prototype2({60, 208, 40, 50, 40, 208}, false, kP2, rng);
  EXPECT_EQ(t.steps_45, -1);
  EXPECT_EQ(t.reason, TurnReason::RightMoreOpen);
  // ... and to a seeded coin with tie_break: random; both sides occur, the same seed repeats.
  ThesisExplorerConfig c = kP2;
  c.tie_break = TieBreak::Random;
  Rng a(42), b(42);
  int left = 0;
  for (int i = 0; i < 200; ++i) {
    const auto ta = decide_turn_prototype2({60, 208, 40, 50, 40, 208}, false, c, a);
    const auto tb = decide_turn_prototype2({60, 208, 40, 50, 40, 208}, false, c, b);
    EXPECT_EQ(ta.steps_45, tb.steps_45);
    EXPECT_EQ(ta.reason, TurnReason::RandomTie);
    left += ta.steps_45 == +1;
  }
  EXPECT_GT(left, 70);
  EXPECT_LT(left, 130);
}

TEST(TurnRules, Prototype1TurnsTowardTheMoreOpenSideOr180) {
  Rng rng(3);
  const ThesisExplorerConfig c = p1();
  EXPECT_EQ(decide_turn_prototype1({50, 10, 120, 60, 80, 10}, c, rng).steps_45, -1);  // ds2 > ds4
  EXPECT_EQ(decide_turn_prototype1({50, 10, 80, 60, 120, 10}, c, rng).steps_45, +1);  // ds4 > ds2
  // l.897/l.899, the default: the rear more open than every other sensor -> 180, whatever the
  // front (the stop itself is the ordinary one: ds0 within ds0_min).
  auto t = decide_turn_prototype1({69, 10, 20, 160, 22, 10}, c, rng);
  EXPECT_EQ(t.steps_45, 4);
  EXPECT_EQ(t.reason, TurnReason::RearOpen);
  EXPECT_EQ(decide_turn_prototype1({95, 10, 150, 160, 120, 10}, c, rng).steps_45, 4);
  // ds3 not strictly the largest: the sides decide.
  EXPECT_EQ(decide_turn_prototype1({95, 10, 150, 150, 120, 10}, c, rng).steps_45, -1);
  // The named addition p1_rear_turn_front_limit: the 180 also needs ds0 < 70 cm.
  ThesisExplorerConfig limited = c;
  limited.p1_rear_turn_front_limit = true;
  EXPECT_EQ(decide_turn_prototype1({69, 10, 20, 160, 22, 10}, limited, rng).steps_45, 4);
  EXPECT_EQ(decide_turn_prototype1({70, 10, 150, 160, 120, 10}, limited, rng).steps_45, -1);
  EXPECT_EQ(decide_turn_prototype1({92, 10, 120, 160, 150, 10}, limited, rng).steps_45, +1);
  int left = 0;
  for (int i = 0; i < 100; ++i) {
    t = decide_turn_prototype1({50, 10, 80, 60, 80, 10}, c, rng);
    EXPECT_EQ(t.reason, TurnReason::RandomTie);
    left += t.steps_45 == +1;
  }
  EXPECT_GT(left, 25);
  EXPECT_LT(left, 75);
}

TEST(TurnRules, Prototype1DeadEndStopIsANamedSettingOffByDefault) {
  // Dead end of a corridor: the front (25) beats the sides (20, 22), so the driving rule alone
  // goes on. Literally (the default) nothing else stops it.
  const RingReadingsCm dead_end{25, 15, 20, 160, 22, 15};
  EXPECT_TRUE(keep_driving(dead_end, p1()));
  EXPECT_FALSE(dead_end_stop(dead_end, p1()));
  // With p1_dead_end_stop: the rear is the most open and ds0 < 70 -> stop (prototype 1 only).
  ThesisExplorerConfig c = p1();
  c.p1_dead_end_stop = true;
  EXPECT_TRUE(dead_end_stop(dead_end, c));
  ThesisExplorerConfig p2 = kP2;
  p2.p1_dead_end_stop = true;
  EXPECT_FALSE(dead_end_stop(dead_end, p2));
  EXPECT_FALSE(dead_end_stop({70, 15, 20, 160, 22, 15}, c));  // not yet below 70
  EXPECT_FALSE(dead_end_stop({25, 15, 20, 24, 22, 15}, c));   // the rear is not the most open
}

TEST(TurnRules, ConfigValidation) {
  ThesisExplorerConfig c;
  EXPECT_NO_THROW(validate(c));
  c.ramp_step = 0;
  EXPECT_ANY_THROW(validate(c));
  c = {};
  c.turn_clamp_rad_s = -1;
  EXPECT_ANY_THROW(validate(c));
}

}  // namespace
}  // namespace swarmmap::explore
