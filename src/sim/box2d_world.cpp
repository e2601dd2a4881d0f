#include "sim/box2d_world.hpp"

#include <box2d/box2d.h>

#include <cmath>

// Box2D's clock, replaced. b2World::Step times its phases for b2World::GetProfile with b2Timer,
// which reads gettimeofday: 15 reads per step with one robot in contact, about 30 ns each here,
// 0.45 us of a 1.6 us thesis-robot step. swarmmap never reads the profile, so these definitions
// read no clock and every b2Profile field stays 0. They take the place of libbox2d's own (ELF
// interposition: the shared library calls its b2Timer members through its PLT, and an
// executable's definitions come first). Results do not change: Box2D's physics never reads
// the timer. A static libbox2d would fail to link here (duplicate symbols), never run silently.
#if defined(__linux__)
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const {
  return 0.0f;
}
#endif

namespace swarmmap::sim {
namespace {
constexpr double S = kBox2dUnitsPerMetre;
// Fixture tags in b2FixtureUserData::pointer: kind in the high bits, index in the low 32.
constexpr std::uintptr_t kObstacleTag = 1, kRobotTag = 2;
std::uintptr_t tag(std::uintptr_t kind, int index) {
  return (kind << 32) | static_cast<std::uint32_t>(index);
}
std::uintptr_t tag_kind(std::uintptr_t t) {
  return t >> 32;
}
int tag_index(std::uintptr_t t) {
  return static_cast<int>(static_cast<std::uint32_t>(t));
}
b2Vec2 to_b2(Vec2 p) {
  return {static_cast<float>(p.x * S), static_cast<float>(p.y * S)};
}
Vec2 from_b2(b2Vec2 p) {
  return {p.x / S, p.y / S};
}

bool convex_ccw(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3 || n > b2_maxPolygonVertices) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
    if ((b - a).cross(c - b) <= 0) return false;
  }
  return true;
}
}  // namespace

struct Box2dWorld::Impl : public b2ContactListener {
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<b2Body*> robots;
  std::vector<BeganContact> began;

  void BeginContact(b2Contact* contact) override {
    const std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
    const std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    const int n = contact->GetManifold()->pointCount;
    const Vec2 p = n > 0 ? from_b2(wm.points[0]) : Vec2{};
    auto record = [&](std::uintptr_t self, std::uintptr_t other) {
      if (tag_kind(self) != kRobotTag) return;
      BeganContact c;
      c.robot = tag_index(self);
      if (tag_kind(other) == kRobotTag)
        c.other_robot = tag_index(other);
      else
        c.obstacle = tag_index(other);
      c.point = p;
      began.push_back(c);
    };
    record(a, b);
    record(b, a);
  }
};

Box2dWorld::Box2dWorld(const StaticGeometry& g) : impl_(std::make_unique<Impl>()) {
  impl_->world.SetContactListener(impl_.get());
  impl_->world.SetAllowSleeping(false);
  // Robots move millimetres per step against walls centimetres thick: no tunnelling, so the
  // continuous (time-of-impact) pass, the costliest part of a step here, is not needed.
  impl_->world.SetContinuousPhysics(false);
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* ground = impl_->world.CreateBody(&def);
  const auto& obstacles = g.obstacles();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleInfo& o = obstacles[i];
    b2FixtureDef fd;
    fd.friction = 0.2f;
    fd.userData.pointer = tag(kObstacleTag, static_cast<int>(i));
    if (o.outline.empty()) {
      b2CircleShape c;
      c.m_p = to_b2(o.center);
      c.m_radius = static_cast<float>(o.radius * S);
      fd.shape = &c;
      ground->CreateFixture(&fd);
    } else if (convex_ccw(o.outline)) {
      b2Vec2 v[b2_maxPolygonVertices];
      for (std::size_t k = 0; k < o.outline.size(); ++k) v[k] = to_b2(o.outline[k]);
      b2PolygonShape poly;
      poly.Set(v, static_cast<int>(o.outline.size()));
      fd.shape = &poly;
      ground->CreateFixture(&fd);
    } else {
      // Concave or large outlines: a closed chain (one-sided edges, solid from outside for a
      // counter-clockwise loop).
      std::vector<b2Vec2> v;
      for (const Vec2& p : o.outline) v.push_back(to_b2(p));
      b2ChainShape chain;
      chain.CreateLoop(v.data(), static_cast<int>(v.size()));
      fd.shape = &chain;
      ground->CreateFixture(&fd);
    }
  }
}

Box2dWorld::~Box2dWorld() = default;

int Box2dWorld::add_robot(const Pose2& pose, double radius_m, double mass_kg) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(pose.position);
  def.angle = static_cast<float>(pose.yaw);
  def.allowSleep = false;
  b2Body* body = impl_->world.CreateBody(&def);
  b2CircleShape c;
  c.m_radius = static_cast<float>(radius_m * S);
  b2FixtureDef fd;
  fd.shape = &c;
  const double area = kPi * (radius_m * S) * (radius_m * S);
  fd.density = static_cast<float>(mass_kg / area);
  fd.friction = 0.2f;
  fd.restitution = 0.0f;
  const int index = static_cast<int>(impl_->robots.size());
  fd.userData.pointer = tag(kRobotTag, index);
  body->CreateFixture(&fd);
  impl_->robots.push_back(body);
  return index;
}

void Box2dWorld::drive(int robot, double linear_m_s, double angular_rad_s) {
  b2Body* b = impl_->robots[robot];
  // The body's rotation holds cosf and sinf of its angle already (b2Rot::Set, from every Step
  // and SetTransform): the same numbers as std::cos / std::sin of GetAngle(), without a sincos.
  const b2Rot& q = b->GetTransform().q;
  const float v = static_cast<float>(linear_m_s * S);
  b->SetLinearVelocity(b2Vec2(v * q.c, v * q.s));
  b->SetAngularVelocity(static_cast<float>(angular_rad_s));
}

void Box2dWorld::step(double dt_s) {
  impl_->began.clear();
  impl_->world.Step(static_cast<float>(dt_s), 8, 3);
}

void Box2dWorld::advance_free(double dt_s) {
  impl_->began.clear();
  const float h = static_cast<float>(dt_s);
  for (b2Body* b : impl_->robots) {
    b2Vec2 c = b->GetWorldCenter();
    c += h * b->GetLinearVelocity();
    b->SetTransform(c, b->GetAngle() + h * b->GetAngularVelocity());
  }
}

const std::vector<BeganContact>& Box2dWorld::began() const {
  return impl_->began;
}

Pose2 Box2dWorld::pose(int robot) const {
  const b2Body* b = impl_->robots[robot];
  // Box2D's angle is never wrapped; inside (-pi, pi] wrap_angle returns it unchanged, so the
  // std::remainder is paid only once the robot has turned past half a turn.
  const double a = b->GetAngle();
  return {from_b2(b->GetPosition()), a > -kPi && a <= kPi ? a : wrap_angle(a)};
}

Vec2 Box2dWorld::linear_velocity(int robot) const {
  return from_b2(impl_->robots[robot]->GetLinearVelocity());
}

double Box2dWorld::angular_velocity(int robot) const {
  return impl_->robots[robot]->GetAngularVelocity();
}

namespace {
// Keeps the nearest static hit: returning the fraction clips the ray to it (Box2D manual, ray
// casts).
struct NearestStatic : public b2RayCastCallback {
  float fraction = -1.0f;
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float frac) override {
    if (tag_kind(f->GetUserData().pointer) != kObstacleTag) return -1.0f;  // skip robots
    fraction = frac;
    return frac;
  }
};
}  // namespace

double Box2dWorld::ray_cast_static(Vec2 origin, Vec2 dir, double max_range_m) const {
  NearestStatic cb;
  impl_->world.RayCast(&cb, to_b2(origin), to_b2(origin + dir * max_range_m));
  return cb.fraction < 0 ? -1.0 : cb.fraction * max_range_m;
}

void Box2dWorld::touching_points(int robot, std::vector<Vec2>& out) const {
  out.clear();
  for (b2ContactEdge* e = impl_->robots[robot]->GetContactList(); e; e = e->next) {
    b2Contact* c = e->contact;
    if (!c->IsTouching()) continue;
    b2WorldManifold wm;
    c->GetWorldManifold(&wm);
    for (int i = 0; i < c->GetManifold()->pointCount; ++i) out.push_back(from_b2(wm.points[i]));
  }
}

}  // namespace swarmmap::sim
