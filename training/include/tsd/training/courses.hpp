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
  int count = 0;             ///< courses (0: none)
  int min_legs = 2;          ///< legs of each corridor's centre line (3–7 m, turns ≤ ±110°)
  int max_legs = 5;          ///<
  double min_width_m = 2.5;  ///< m, corridor width, drawn uniformly
  double max_width_m = 4.0;  ///< m
  double lmax_m = 2.0;       ///< m, longest leg of the route (transport's before pursuit)
  double turn_room_m = 0.5;  ///< m, transport's turn room
  std::uint64_t seed = 1;    ///< every random choice

  /// Throws Error(kUsage) naming the field, its value and the rule.
  void validate() const;
};

/// `spec.count` courses: each a geometry::make_random_corridor and the route Algorithms 2–4
/// plan through it as tsdtransport did before pursuit (the paper's method, 2 m legs, turn room;
/// the shortest path with clearance where the
/// midpoint graph does not connect); a corridor with no route is drawn
/// again. Deterministic for a spec.
std::vector<sim::Course> make_courses(const CourseSpec& spec);

/// `count` courses of the default spec drawn from `seed`, shared (for PushEnv::set_courses);
/// null for 0.
std::shared_ptr<const std::vector<sim::Course>> default_courses(int count, std::uint64_t seed);

}  // namespace tsd::training
