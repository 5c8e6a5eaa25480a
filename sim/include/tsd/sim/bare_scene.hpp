#pragma once
// The floor under BM_SimStep (CONTRACTS.md): a bare Box2D world with the same bodies, shapes,
// floor friction (SimConfig::pallet_friction_grid) and sub-steps as a PushWorld in the SLE,
// stepped with no environment logic.

#include <memory>

#include "tsd/sim/sim_config.hpp"

namespace tsd::sim {

/// A 6 m square, the robot behind the pallet at (−0.75 0), the pallet at the origin.
class BareBox2dScene {
 public:
  explicit BareBox2dScene(const SimConfig& config);
  ~BareBox2dScene();
  /// One control period: config.substeps Box2D steps, each after one clamped proportional
  /// force on the robot towards forward speed `v_mps` (the least a drive can be), nothing else.
  void control_step(double v_mps);
  /// Puts both bodies back where they started, at rest.
  void restart();
  /// The pallet's x, m (so the work cannot be optimised away).
  double pallet_x() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tsd::sim
