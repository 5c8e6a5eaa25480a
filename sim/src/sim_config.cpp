#include "tsd/sim/sim_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tsd/core/error.hpp"

namespace tsd::sim {

void SimConfig::validate() const {
  auto positive = [](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0) {
      throw Error(ErrorKind::kUsage, name, fmt::format("must be a positive number, got {}", v));
    }
  };
  positive("control_period_s", control_period_s);
  positive("robot_length_m", robot_length_m);
  positive("robot_width_m", robot_width_m);
  positive("robot_mass_kg", robot_mass_kg);
  positive("drive_force_n", drive_force_n);
  positive("lateral_force_n", lateral_force_n);
  positive("drive_torque_nm", drive_torque_nm);
  positive("velocity_gain", velocity_gain);
  positive("velocity_integral_gain", velocity_integral_gain);
  positive("turn_gain", turn_gain);
  positive("turn_integral_gain", turn_integral_gain);
  positive("pallet_length_m", pallet_length_m);
  positive("pallet_width_m", pallet_width_m);
  positive("pallet_mass_kg", pallet_mass_kg);
  positive("gravity_mps2", gravity_mps2);
  if (substeps < 1 || substeps > 1000) {
    throw Error(ErrorKind::kUsage, "substeps",
                fmt::format("must be in [1, 1000], got {}", substeps));
  }
  if (!(pallet_ground_friction >= 0) || !(robot_pallet_friction >= 0) || !(wall_friction >= 0)) {
    throw Error(ErrorKind::kUsage, "friction", "friction coefficients must be ≥ 0");
  }
}

}  // namespace tsd::sim
