#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace tsd::planning {

/// Which route builder runs.
enum class Method {
  kPaper,  ///< Algorithms 2–4: midpoints ordered by a shortest path, legs split by Algorithm 3
  kAuto,   ///< shortest path that keeps the clearance, legs split evenly (our default)
  /// Ours, beyond the paper: auto's route where the disc fits; else the pallet's rectangle
  /// planned in SE(2) (x, y, θ) with OMPL through passages the disc refuses, sub-goals with
  /// headings (issue 15).
  kFootprint,
};

/// A warning when `clearance_m` is less than the half-diagonal of an object `length_m` ×
/// `width_m`: the object cannot turn on the spot where the route passes; none otherwise.
std::optional<std::string> clearance_warning(double clearance_m, double length_m, double width_m);

/// "paper" / "auto" / "footprint".
const char* method_name(Method m);
/// The method of that name; throws Error(kUsage, "--method") for any other.
Method method_named(const std::string& name);

/// The default object, the paper's pallet: length and width, m (the world file's defaults).
inline constexpr double kPalletLength = 1.2;
inline constexpr double kPalletWidth = 0.8;
/// The pallet's half-diagonal, m: sqrt(0.6² + 0.4²), the radius it sweeps turning in place.
inline constexpr double kPalletHalfDiagonal = 0.7211102550927979;
/// Added to the half-diagonal for the default clearance, m. Equal to the paper's ε_margin.
inline constexpr double kClearanceMargin = 0.1;

/// Shortest L_max^w accepted, m: legs shorter than this are far inside the 0.3 m success
/// radius of a sub-goal, so the robot could not tell them apart.
inline constexpr double kMinLmax = 0.1;

/// Everything the planner needs besides the map.
struct PlannerConfig {
  double lmax_m = 4.0;  ///< m, L_max^w: longest leg between sub-goals (≥ kMinLmax)
  double clearance_m = kPalletHalfDiagonal + kClearanceMargin;  ///< m, object centre to walls (> 0)
  Method method = Method::kAuto;
  int arc_segments = 16;  ///< chords per quarter circle when eroding the free space (≥ 2)
  /// auto: the route through the mitred erosion (one turn per wall corner, a little farther
  /// from corners) is taken unless it is more than this factor longer than the exact shortest
  /// path, whose turns are many short chords around each corner (≥ 1).
  double mitre_detour = 1.10;
  /// Ours, for the pusher: move every turn of the route (an interior waypoint, before legs are
  /// split) by at most turn_shift_m so that the pallet there is turn_room_m farther from every
  /// wall than the clearance, if the corridor allows, moving it as little as possible. The robot
  /// has to get round the pallet at a turn. 0: off (the paper's and auto's own waypoints).
  double turn_room_m = 0.0;
  double turn_shift_m = 1.5;  ///< m (≥ 0)
  /// m, auto: turns nearer than this to the turn before them (or to the goal) are merged where
  /// the clearance allows; 2 ε_success, the paper's 0.3 m sub-goal radius (≥ 0; 0: off).
  double min_turn_gap_m = 0.6;
  /// footprint: the object's rectangle (length along its heading, width across) and the margin
  /// kept round it from every wall, m; RRT-Connect's seed and iterations (deterministic).
  double object_length_m = kPalletLength;
  double object_width_m = kPalletWidth;
  double footprint_margin_m = 0.05;
  std::uint64_t seed = 1;
  unsigned footprint_iterations = 20'000;

  /// Throws Error(kUsage) naming the field, its value and the rule.
  void validate() const;
};

}  // namespace tsd::planning
