#include "tsd/sim/sim_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tsd/core/error.hpp"

namespace tsd::sim {

void SimConfig::validate() const {
  require_positive("control_period_s", control_period_s);
  require_positive("robot_length_m", robot_length_m);
  require_positive("robot_width_m", robot_width_m);
  require_positive("robot_mass_kg", robot_mass_kg);
  require_positive("drive_force_n", drive_force_n);
  require_positive("lateral_force_n", lateral_force_n);
  require_positive("drive_torque_nm", drive_torque_nm);
  require_positive("velocity_gain", velocity_gain);
  require_positive("velocity_integral_gain", velocity_integral_gain);
  require_positive("turn_gain", turn_gain);
  require_positive("turn_integral_gain", turn_integral_gain);
  require_positive("pallet_length_m", pallet_length_m);
  require_positive("pallet_width_m", pallet_width_m);
  require_positive("pallet_mass_kg", pallet_mass_kg);
  require_positive("gravity_mps2", gravity_mps2);
  if (substeps < 1 || substeps > 1000) {
    throw Error(ErrorKind::kUsage, "substeps",
                fmt::format("must be in [1, 1000], got {}", substeps));
  }
  if (velocity_iterations < 1 || position_iterations < 1) {
    throw Error(ErrorKind::kUsage, "iterations",
                fmt::format("velocity and position iterations must be ≥ 1, got {} and {}",
                            velocity_iterations, position_iterations));
  }
  if (pallet_friction_grid < 1 || pallet_friction_grid > 10) {
    throw Error(ErrorKind::kUsage, "friction_grid",
                fmt::format("must be in [1, 10], got {}", pallet_friction_grid));
  }
  if (!(restitution >= 0 && restitution <= 1)) {
    throw Error(ErrorKind::kUsage, "restitution",
                fmt::format("must be in [0, 1], got {}", restitution));
  }
  if (!(pallet_ground_friction >= 0) || !(robot_pallet_friction >= 0) || !(wall_friction >= 0)) {
    throw Error(ErrorKind::kUsage, "friction", "friction coefficients must be ≥ 0");
  }
}

}  // namespace tsd::sim
