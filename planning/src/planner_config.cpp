#include "tsd/planning/planner_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tsd/core/error.hpp"

namespace tsd::planning {

std::optional<std::string> clearance_warning(double clearance_m, double length_m, double width_m) {
  const double half_diagonal = 0.5 * std::hypot(length_m, width_m);
  if (clearance_m >= half_diagonal) return std::nullopt;
  return fmt::format(
      "--clearance {:g} m is less than the {:g} × {:g} m object's half-diagonal "
      "({:.2f} m): it cannot turn on the spot where the route passes walls",
      clearance_m, length_m, width_m, half_diagonal);
}

const char* method_name(Method m) {
  switch (m) {
    case Method::kPaper:
      return "paper";
    case Method::kAuto:
      return "auto";
    case Method::kFootprint:
      return "footprint";
  }
  return "auto";
}

Method method_named(const std::string& name) {
  for (const Method m : {Method::kPaper, Method::kAuto, Method::kFootprint}) {
    if (name == method_name(m)) return m;
  }
  throw Error(ErrorKind::kUsage, "--method",
              fmt::format("'{}' is not paper, auto or footprint", name));
}

void PlannerConfig::validate() const {
  if (!std::isfinite(lmax_m) || lmax_m < kMinLmax) {
    throw Error(ErrorKind::kUsage, "--lmax",
                fmt::format("must be a number of metres ≥ {:g} (the sub-goal spacing), got {:g}",
                            kMinLmax, lmax_m));
  }
  if (!std::isfinite(clearance_m) || clearance_m <= 0) {
    throw Error(ErrorKind::kUsage, "--clearance",
                fmt::format("must be a positive number of metres (object centre to walls), got {}",
                            clearance_m));
  }
  if (!std::isfinite(mitre_detour) || mitre_detour < 1.0) {
    throw Error(ErrorKind::kUsage, "mitre_detour",
                fmt::format("must be ≥ 1, got {}", mitre_detour));
  }
  if (!std::isfinite(turn_room_m) || turn_room_m < 0 || !std::isfinite(turn_shift_m) ||
      turn_shift_m < 0) {
    throw Error(ErrorKind::kUsage, "turn_room_m",
                fmt::format("turn room and shift must be non-negative metres, got {} and {}",
                            turn_room_m, turn_shift_m));
  }
  if (!std::isfinite(min_turn_gap_m) || min_turn_gap_m < 0) {
    throw Error(ErrorKind::kUsage, "min_turn_gap_m",
                fmt::format("must be non-negative metres, got {}", min_turn_gap_m));
  }
  if (!(object_length_m > 0) || !(object_width_m > 0) || !std::isfinite(object_length_m) ||
      !std::isfinite(object_width_m) || !(footprint_margin_m >= 0) ||
      !std::isfinite(footprint_margin_m)) {
    throw Error(ErrorKind::kUsage, "footprint",
                fmt::format("the object's {} × {} m must be positive and the margin {} m ≥ 0",
                            object_length_m, object_width_m, footprint_margin_m));
  }
  if (footprint_iterations < 1) {
    throw Error(ErrorKind::kUsage, "footprint_iterations", "must be ≥ 1");
  }
  if (arc_segments < 2 || arc_segments > 256) {
    throw Error(ErrorKind::kUsage, "arc_segments",
                fmt::format("must be in [2, 256], got {}", arc_segments));
  }
}

}  // namespace tsd::planning
