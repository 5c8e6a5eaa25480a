#pragma once
// How the floor holds the pallet back (SimConfig::pallet_friction_grid), for PushWorld and the
// bare Box2D scene its benchmark compares with. Box2D types stay inside this module.

#include <box2d/box2d.h>

#include "tsd/sim/sim_config.hpp"

namespace tsd::sim::detail {

/// Joins `pallet` to `ground` by friction: one friction joint at its centre (grid 1: force μ·N,
/// moment μ·N·r̄, each limited on its own) or n × n friction points at the footprint's cell
/// centres (μ·N/n² each, no moment of their own). Jointed bodies collide (collideConnected):
/// the walls are on the ground body.
void add_floor_friction(b2World& world, b2Body* ground, b2Body* pallet, const SimConfig& config);

}  // namespace tsd::sim::detail
