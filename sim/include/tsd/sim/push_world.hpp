#pragma once
// The Box2D world of one episode: static walls, the robot and the pallet, seen from outside only
// through plain types (no Box2D header leaves sim/src).

#include <memory>
#include <vector>

#include "tsd/core/pose.hpp"
#include "tsd/sim/sim_config.hpp"

namespace tsd::sim {

/// A robot that drives by bounded forces and pushes a pallet that slides on the floor.
class PushWorld {
 public:
  /// `walls`: closed rings (the outer ring and every hole), m, first vertex not repeated.
  /// Vertices closer than 1 cm are merged (Box2D needs distinct chain vertices).
  /// Preconditions: config.validate() passed; robot and pallet do not overlap the walls.
  PushWorld(const SimConfig& config, const std::vector<Ring>& walls, Pose robot, Pose pallet);
  ~PushWorld();
  PushWorld(const PushWorld&) = delete;
  PushWorld& operator=(const PushWorld&) = delete;

  /// Holds the command (forward speed v m/s, turn rate ω rad/s counter-clockwise) for one
  /// control period: config.substeps Box2D steps, each applying the drive's bounded force and
  /// torque (PI control towards the command) and the wheels' bounded sideways grip.
  void step(double v_mps, double omega_radps);

  Pose robot() const;
  Pose pallet() const;
  /// Robot speed along its heading, m/s.
  double robot_forward_speed() const;
  /// Pallet speed, m/s, and turn rate, rad/s.
  double pallet_speed() const;
  double pallet_turn_rate() const;

  /// Gap between each body's footprint and the nearest wall, m (0 when touching or
  /// overlapping); `search_m` bounds the search: farther walls report search_m.
  double robot_wall_gap(double search_m) const;
  double pallet_wall_gap(double search_m) const;
  /// True while the robot and the pallet are in contact.
  bool robot_touches_pallet() const;

  /// Moves the bodies (no physics): for tests and for placing an episode's start.
  void place(Pose robot, Pose pallet);

  const SimConfig& config() const { return config_; }

 private:
  struct Impl;
  SimConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tsd::sim
