#include "tsd/sim/bare_scene.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <utility>

#include "floor_friction.hpp"

namespace tsd::sim {

struct BareBox2dScene::Impl {
  SimConfig config;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* robot = nullptr;
  b2Body* pallet = nullptr;
};

BareBox2dScene::BareBox2dScene(const SimConfig& config) : impl_(std::make_unique<Impl>()) {
  impl_->config = config;
  b2World& w = impl_->world;
  b2BodyDef gd;
  b2Body* ground = w.CreateBody(&gd);
  const b2Vec2 ring[4] = {{-3, -3}, {-3, 3}, {3, 3}, {3, -3}};  // clockwise: collides inside
  b2ChainShape chain;
  chain.CreateLoop(ring, 4);
  ground->CreateFixture(&chain, 0.0f);
  auto box = [&](float x, float hx, float hy, double mass) {
    b2BodyDef d;
    d.type = b2_dynamicBody;
    d.position.Set(x, 0.0f);
    b2Body* b = w.CreateBody(&d);
    b2PolygonShape s;
    s.SetAsBox(hx, hy);
    b->CreateFixture(&s, static_cast<float>(mass / (4.0 * hx * hy)));
    return b;
  };
  impl_->robot = box(-0.75f, static_cast<float>(config.robot_length_m / 2),
                     static_cast<float>(config.robot_width_m / 2), config.robot_mass_kg);
  impl_->pallet = box(0.0f, static_cast<float>(config.pallet_length_m / 2),
                      static_cast<float>(config.pallet_width_m / 2), config.pallet_mass_kg);
  detail::add_floor_friction(w, ground, impl_->pallet, config);
}

BareBox2dScene::~BareBox2dScene() = default;

void BareBox2dScene::control_step(double v_mps) {
  const SimConfig& c = impl_->config;
  const auto dt = static_cast<float>(c.substep_s());
  b2Body* r = impl_->robot;
  for (int k = 0; k < c.substeps; ++k) {
    const b2Vec2 fwd = r->GetWorldVector(b2Vec2(1.0f, 0.0f));
    const double e = v_mps - b2Dot(r->GetLinearVelocity(), fwd);
    const double f = std::clamp(1000.0 * e, -c.drive_force_n, c.drive_force_n);
    r->ApplyForceToCenter(static_cast<float>(f) * fwd, true);
    impl_->world.Step(dt, c.velocity_iterations, c.position_iterations);
  }
}

void BareBox2dScene::restart() {
  for (auto [body, x] : {std::pair{impl_->robot, -0.75f}, std::pair{impl_->pallet, 0.0f}}) {
    body->SetTransform(b2Vec2(x, 0.0f), 0.0f);
    body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    body->SetAngularVelocity(0.0f);
  }
}

double BareBox2dScene::pallet_x() const {
  return impl_->pallet->GetPosition().x;
}

}  // namespace tsd::sim
