#include "tsd/sim/push_world.hpp"

#include <box2d/b2_distance.h>
#include <box2d/b2_dynamic_tree.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "floor_friction.hpp"

namespace tsd::sim {
namespace {

b2Vec2 to_b2(Vec2 v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y)};
}

/// Vertices closer than this are merged before they become a Box2D chain.
constexpr double kWeld = 0.01;

/// Friction per pair of bodies, exactly as configured (Box2D would mix fixture frictions).
class FrictionSetter : public b2ContactListener {
 public:
  FrictionSetter(const b2Body* robot, const b2Body* pallet, float robot_pallet, float wall)
      : robot_(robot), pallet_(pallet), robot_pallet_(robot_pallet), wall_(wall) {}
  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* b = contact->GetFixtureB()->GetBody();
    const bool rp = (a == robot_ && b == pallet_) || (a == pallet_ && b == robot_);
    contact->SetFriction(rp ? robot_pallet_ : wall_);
  }

 private:
  const b2Body* robot_;
  const b2Body* pallet_;
  float robot_pallet_;
  float wall_;
};

}  // namespace

struct PushWorld::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;
  b2Body* robot = nullptr;
  b2Body* pallet = nullptr;
  std::unique_ptr<FrictionSetter> friction;
  std::vector<std::pair<b2Vec2, b2Vec2>> segments;  ///< every wall edge, for gap queries
  b2DynamicTree tree;                               ///< their bounding boxes
  std::vector<std::size_t> segment_of_proxy;        ///< tree proxy id → index into segments
  double v_integral = 0.0;
  double w_integral = 0.0;
  double last_v = NAN;
  double last_w = NAN;

  double gap(const b2Body* body, double search_m) const;
};

double PushWorld::Impl::gap(const b2Body* body, double search_m) const {
  const auto* shape = static_cast<const b2PolygonShape*>(body->GetFixtureList()->GetShape());
  b2Vec2 corners[4];
  b2AABB box;
  box.lowerBound = box.upperBound = body->GetWorldPoint(shape->m_vertices[0]);
  for (int i = 0; i < 4; ++i) {
    corners[i] = body->GetWorldPoint(shape->m_vertices[i]);
    box.lowerBound = b2Min(box.lowerBound, corners[i]);
    box.upperBound = b2Max(box.upperBound, corners[i]);
  }
  const auto r = static_cast<float>(search_m);
  box.lowerBound -= b2Vec2(r, r);
  box.upperBound += b2Vec2(r, r);
  b2DistanceProxy body_proxy;
  body_proxy.Set(corners, 4, 0.0f);
  double best = search_m;
  struct Query {
    const Impl* self;
    const b2DistanceProxy* body;
    double* best;
    bool QueryCallback(int32 id) {
      const std::size_t index = self->segment_of_proxy[static_cast<std::size_t>(id)];
      const b2Vec2 seg[2] = {self->segments[index].first, self->segments[index].second};
      b2DistanceProxy wall;
      wall.Set(seg, 2, 0.0f);
      b2DistanceInput in;
      in.proxyA = *body;
      in.proxyB = wall;
      in.transformA.SetIdentity();
      in.transformB.SetIdentity();
      in.useRadii = false;
      b2SimplexCache cache;
      cache.count = 0;
      b2DistanceOutput out;
      b2Distance(&out, &cache, &in);
      *best = std::min(*best, static_cast<double>(out.distance));
      return true;
    }
  } query{this, &body_proxy, &best};
  tree.Query(&query, box);
  return best;
}

PushWorld::PushWorld(const SimConfig& config, const std::vector<Ring>& walls, Pose robot,
                     Pose pallet)
    : config_(config), impl_(std::make_unique<Impl>()) {
  b2World& world = impl_->world;
  b2BodyDef ground_def;
  impl_->ground = world.CreateBody(&ground_def);
  for (const Ring& ring : walls) {
    std::vector<b2Vec2> v;
    for (Vec2 p : ring) {
      if (v.empty() || distance(p, {v.back().x, v.back().y}) >= kWeld) v.push_back(to_b2(p));
    }
    while (v.size() > 2 && distance({v.front().x, v.front().y}, {v.back().x, v.back().y}) < kWeld) {
      v.pop_back();
    }
    if (v.size() < 3) continue;
    // Box2D 2.4 chains are one-sided: they collide on the right of each edge. Free space lies on
    // the side of the ring's interior for the outer ring and its exterior for holes, so orient
    // every ring to have it on the right: the outer ring clockwise, holes counter-clockwise.
    double area2 = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) area2 += b2Cross(v[i], v[(i + 1) % v.size()]);
    const bool outer = &ring == &walls.front();
    if ((outer && area2 > 0) || (!outer && area2 < 0)) std::reverse(v.begin(), v.end());
    b2ChainShape chain;
    chain.CreateLoop(v.data(), static_cast<int32>(v.size()));
    b2FixtureDef fd;
    fd.shape = &chain;
    impl_->ground->CreateFixture(&fd);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const b2Vec2 a = v[i];
      const b2Vec2 b = v[(i + 1) % v.size()];
      b2AABB box;
      box.lowerBound = b2Min(a, b);
      box.upperBound = b2Max(a, b);
      const auto id = static_cast<std::size_t>(impl_->tree.CreateProxy(box, nullptr));
      if (impl_->segment_of_proxy.size() <= id) impl_->segment_of_proxy.resize(id + 1);
      impl_->segment_of_proxy[id] = impl_->segments.size();
      impl_->segments.emplace_back(a, b);
    }
  }

  auto make_box = [&](Pose pose, double length, double width, double mass) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_b2(pose.p);
    def.angle = static_cast<float>(pose.theta);
    b2Body* body = world.CreateBody(&def);
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(length / 2), static_cast<float>(width / 2));
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = static_cast<float>(mass / (length * width));
    fd.restitution = static_cast<float>(config.restitution);
    body->CreateFixture(&fd);
    return body;
  };
  impl_->robot = make_box(robot, config.robot_length_m, config.robot_width_m, config.robot_mass_kg);
  impl_->pallet =
      make_box(pallet, config.pallet_length_m, config.pallet_width_m, config.pallet_mass_kg);

  // Floor friction of the pallet (the walls are on the ground body: jointed bodies collide).
  detail::add_floor_friction(world, impl_->ground, impl_->pallet, config);

  impl_->friction = std::make_unique<FrictionSetter>(
      impl_->robot, impl_->pallet, static_cast<float>(config.robot_pallet_friction),
      static_cast<float>(config.wall_friction));
  world.SetContactListener(impl_->friction.get());
}

PushWorld::~PushWorld() = default;

void PushWorld::step(double v_mps, double omega_radps) {
  Impl& s = *impl_;
  const SimConfig& c = config_;
  if (v_mps != s.last_v || omega_radps != s.last_w) {
    // A new command starts its integrators afresh, so a stall on one does not push the next.
    s.v_integral = 0.0;
    s.w_integral = 0.0;
    s.last_v = v_mps;
    s.last_w = omega_radps;
  }
  const double dt = c.substep_s();
  for (int k = 0; k < c.substeps; ++k) {
    b2Body* r = s.robot;
    const b2Vec2 fwd = r->GetWorldVector(b2Vec2(1.0f, 0.0f));
    const b2Vec2 lat = r->GetWorldVector(b2Vec2(0.0f, 1.0f));
    const b2Vec2 vel = r->GetLinearVelocity();
    const double v_fwd = b2Dot(vel, fwd);
    const double v_lat = b2Dot(vel, lat);

    const double e = v_mps - v_fwd;
    s.v_integral = std::clamp(s.v_integral + e * dt, -c.drive_force_n / c.velocity_integral_gain,
                              c.drive_force_n / c.velocity_integral_gain);
    const double f = std::clamp(c.velocity_gain * e + c.velocity_integral_gain * s.v_integral,
                                -c.drive_force_n, c.drive_force_n);
    const double f_lat =
        std::clamp(-c.velocity_gain * v_lat, -c.lateral_force_n, c.lateral_force_n);
    r->ApplyForceToCenter(static_cast<float>(f) * fwd + static_cast<float>(f_lat) * lat, true);

    const double ew = omega_radps - r->GetAngularVelocity();
    s.w_integral = std::clamp(s.w_integral + ew * dt, -c.drive_torque_nm / c.turn_integral_gain,
                              c.drive_torque_nm / c.turn_integral_gain);
    const double t = std::clamp(c.turn_gain * ew + c.turn_integral_gain * s.w_integral,
                                -c.drive_torque_nm, c.drive_torque_nm);
    r->ApplyTorque(static_cast<float>(t), true);

    s.world.Step(static_cast<float>(dt), c.velocity_iterations, c.position_iterations);
  }
}

namespace {
Pose pose_of(const b2Body* b) {
  return {{b->GetPosition().x, b->GetPosition().y}, b->GetAngle()};
}
}  // namespace

Pose PushWorld::robot() const {
  return pose_of(impl_->robot);
}
Pose PushWorld::pallet() const {
  return pose_of(impl_->pallet);
}

double PushWorld::robot_forward_speed() const {
  return b2Dot(impl_->robot->GetLinearVelocity(), impl_->robot->GetWorldVector(b2Vec2(1.0f, 0.0f)));
}
double PushWorld::pallet_speed() const {
  return impl_->pallet->GetLinearVelocity().Length();
}
double PushWorld::pallet_turn_rate() const {
  return impl_->pallet->GetAngularVelocity();
}

double PushWorld::robot_wall_gap(double search_m) const {
  return impl_->gap(impl_->robot, search_m);
}
double PushWorld::pallet_wall_gap(double search_m) const {
  return impl_->gap(impl_->pallet, search_m);
}

bool PushWorld::robot_touches_pallet() const {
  for (const b2ContactEdge* e = impl_->robot->GetContactList(); e != nullptr; e = e->next) {
    if (e->other == impl_->pallet && e->contact->IsTouching()) return true;
  }
  return false;
}

void PushWorld::place(Pose robot, Pose pallet) {
  for (auto [body, pose] : {std::pair{impl_->robot, robot}, std::pair{impl_->pallet, pallet}}) {
    body->SetTransform(to_b2(pose.p), static_cast<float>(pose.theta));
    body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    body->SetAngularVelocity(0.0f);
    body->SetAwake(true);
  }
  impl_->v_integral = impl_->w_integral = 0.0;
  impl_->last_v = impl_->last_w = NAN;
}

}  // namespace tsd::sim
