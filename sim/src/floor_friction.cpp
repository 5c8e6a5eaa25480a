#include "floor_friction.hpp"

#include <cmath>

namespace tsd::sim::detail {

void add_floor_friction(b2World& world, b2Body* ground, b2Body* pallet, const SimConfig& config) {
  const double normal = config.pallet_mass_kg * config.gravity_mps2;
  const int n = config.pallet_friction_grid;
  if (n == 1) {
    b2FrictionJointDef fj;
    fj.Initialize(ground, pallet, pallet->GetWorldCenter());
    fj.collideConnected = true;
    fj.maxForce = static_cast<float>(config.pallet_ground_friction * normal);
    // Torque of uniform Coulomb friction over the footprint: μ·N·(mean distance from the centre).
    const double a = config.pallet_length_m / 2;
    const double b = config.pallet_width_m / 2;
    const double d = std::hypot(a, b);
    const double mean_r =
        (2 * a * b * d + a * a * a * std::log((b + d) / a) + b * b * b * std::log((a + d) / b)) /
        (6 * a * b);
    fj.maxTorque = static_cast<float>(config.pallet_ground_friction * normal * mean_r);
    world.CreateJoint(&fj);
    return;
  }
  // A point of friction at each cell's centre: the joint's force acts at its anchor.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const b2Vec2 local(static_cast<float>(((i + 0.5) / n - 0.5) * config.pallet_length_m),
                         static_cast<float>(((j + 0.5) / n - 0.5) * config.pallet_width_m));
      b2FrictionJointDef fj;
      fj.Initialize(ground, pallet, pallet->GetWorldPoint(local));
      fj.collideConnected = true;
      fj.maxForce = static_cast<float>(config.pallet_ground_friction * normal / (n * n));
      fj.maxTorque = 0.0f;
      world.CreateJoint(&fj);
    }
  }
}

}  // namespace tsd::sim::detail
