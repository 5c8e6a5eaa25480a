#pragma once
// Every physical parameter of the pushing simulation, with units (docs/paper-mapping.md says
// where each value comes from).

namespace tsd::sim {

/// The physics of the pushing world.
struct SimConfig {
  // Time.
  double control_period_s = 0.2;  ///< s, one action is held this long (5 Hz, a ROS-typical rate)
  int substeps = 10;              ///< Box2D steps per control period (0.02 s each)
  int velocity_iterations = 8;    ///< Box2D solver iterations
  int position_iterations = 3;    ///< Box2D solver iterations

  // Robot: TurtleBot3 waffle footprint.
  double robot_length_m = 0.281;   ///< m, along its heading
  double robot_width_m = 0.306;    ///< m, across
  double robot_mass_kg = 1.8;      ///< kg
  double drive_force_n = 120.0;    ///< N, largest forward/backward drive force
  double lateral_force_n = 120.0;  ///< N, largest sideways grip force of the wheels
  double drive_torque_nm = 12.0;   ///< N·m, largest turning torque
  double velocity_gain = 45.0;     ///< N/(m/s), proportional gain of the speed controller
  double velocity_integral_gain =
      450.0;                        ///< N/(m/s·s), its integral gain (so a stall builds force)
  double turn_gain = 0.65;          ///< N·m/(rad/s), proportional gain of the turn-rate controller
  double turn_integral_gain = 6.5;  ///< N·m/(rad/s·s), its integral gain

  /// pallet_friction_grid of a world recorded before the field existed (model.json, checkpoint).
  static constexpr int kFrictionGridBefore = 1;

  // Pallet.
  double pallet_length_m = 1.2;         ///< m, along its local x
  double pallet_width_m = 0.8;          ///< m, along its local y
  double pallet_mass_kg = 15.0;         ///< kg (a plastic pallet)
  double pallet_ground_friction = 0.3;  ///< μ between pallet and floor (quasi-static sliding)
  /// How the floor holds the pallet back. n ≥ 2: Coulomb friction at n × n points over its
  /// footprint (the cells' centres, μ·N/n² each, no moment of their own), so that force and
  /// moment share the limit as friction over a patch does (3: a block pallet's nine feet; ODE's
  /// box contacts in the paper's Gazebo are at its corners). 1: one Box2D friction joint at its
  /// centre, the force and the moment limited each on its own (μ·N, μ·N·r̄), so a sliding pallet
  /// turns only under a moment above μ·N·r̄ (the default until 2026-12-25, kFrictionGridBefore).
  int pallet_friction_grid = 3;

  // Contacts.
  double robot_pallet_friction = 0.5;  ///< μ, robot bumper on pallet
  double wall_friction = 0.3;          ///< μ, either body on a wall
  double restitution = 0.0;            ///< no bounce

  double gravity_mps2 = 9.81;  ///< m/s², for friction forces

  /// Throws Error(kUsage) naming the field, its value and the rule.
  void validate() const;
  /// Box2D sub-step, s.
  double substep_s() const { return control_period_s / substeps; }
};

}  // namespace tsd::sim
