#pragma once
// Training courses (ours): random corridors with the route transport would push through each,
// so that the pushing skill meets turns and walls in training as it does in a map.

#include <cstdint>
#include <memory>
#include <vector>

#include "tsd/sim/push_env.hpp"

namespace tsd::training {

/// How the courses are made.
struct CourseSpec {
  int count = 0;              ///< courses (0: none)
  int min_legs = 2;           ///< legs of each corridor's centre line (3–7 m)
  int max_legs = 5;           ///<
  double min_width_m = 2.5;   ///< m, corridor width, drawn uniformly
  double max_width_m = 4.0;   ///< m
  double max_turn_deg = 110;  ///< °, the most a leg turns from the one before, either way
  /// Ours: every turn a right angle (geometry::make_random_right_angled_corridor), as in a
  /// building; max_turn_deg is then unused.
  bool right_angles = false;
  /// Ours: the share of courses that are rows of 2–3 rooms joined by doors of 1.0–1.3 m
  /// (geometry::make_random_rooms) instead of corridors.
  double rooms_fraction = 0.0;
  double lmax_m = 2.0;       ///< m, longest leg of the route (transport's before pursuit)
  double turn_room_m = 0.5;  ///< m, transport's turn room
  /// Ours: routes planned for the pallet's rectangle (planning::Method::kFootprint, headings
  /// at the sub-goals, as `tsdtransport --method footprint` plans them) rather than by the
  /// paper's method; corridors too narrow for the disc have routes only so.
  bool footprint = false;
  std::uint64_t seed = 1;  ///< every random choice

  /// Throws Error(kUsage) naming the field, its value and the rule.
  void validate() const;
};

/// `spec.count` courses: each a geometry::make_random_corridor and the route Algorithms 2–4
/// plan through it as tsdtransport did before pursuit (the paper's method, 2 m legs, turn room;
/// the shortest path with clearance where the midpoint graph does not connect), or with
/// `footprint` the route planned for the pallet's rectangle with its headings; a corridor with
/// no route is drawn again. Deterministic for a spec.
std::vector<sim::Course> make_courses(const CourseSpec& spec);

/// `count` courses of the default spec drawn from `seed`, shared (for PushEnv::set_courses);
/// null for 0.
std::shared_ptr<const std::vector<sim::Course>> default_courses(int count, std::uint64_t seed);

}  // namespace tsd::training
