#include "sim/box2d_world.hpp"

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include "sim/thesis_map1_fixture.hpp"

namespace swarmmap::sim {
namespace {

TEST(Box2dWorld, StepsReadNoClock) {
  // Box2D's phase timers are replaced (box2d_world.cpp): a step of 1500 piled-up discs, which
  // takes milliseconds, reports 0 ms for every phase, and a timer reads 0 after real work.
  const StaticGeometry geometry(thesis_map1_world());
  const Box2dWorld adapter(geometry);  // the arena's west face, x = -2.5
  EXPECT_NEAR(adapter.ray_cast_static({-2.3, -2.0}, {-1, 0}, 1.0), 0.2, 1e-4);
  b2World world(b2Vec2(0.0f, -10.0f));
  b2BodyDef def;
  def.type = b2_dynamicBody;
  b2CircleShape disc;
  disc.m_radius = 0.5f;
  for (int i = 0; i < 1500; ++i) {
    def.position.Set(static_cast<float>(i % 40) * 0.9f, static_cast<float>(i / 40) * 0.9f);
    world.CreateBody(&def)->CreateFixture(&disc, 1.0f);
  }
  b2Timer timer;
  for (int k = 0; k < 5; ++k) world.Step(1.0f / 60.0f, 8, 3);
  const b2Profile& p = world.GetProfile();
  EXPECT_EQ(p.step, 0.0f);
  EXPECT_EQ(p.collide, 0.0f);
  EXPECT_EQ(p.solve, 0.0f);
  EXPECT_EQ(p.solveVelocity, 0.0f);
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);
}

}  // namespace
}  // namespace swarmmap::sim
