#pragma once
// Poses of the pallet's rectangle from one pose to another through passages too narrow for the
// disc the clearance maps assume: OMPL's RRT-Connect in SE(2), every motion checked exactly
// (geometry::FootprintSpace), with samples drawn near a guide path (issue 15).

#include <optional>
#include <vector>

#include "tsd/core/pose.hpp"
#include "tsd/geometry/footprint_space.hpp"
#include "tsd/geometry/map.hpp"

namespace tsd::planning {

/// How footprint_path searches. Deterministic for a seed: it stops after `iterations`, never on
/// wall time.
struct FootprintSearch {
  unsigned seed = 1;
  unsigned iterations = 20'000;    ///< RRT-Connect's iterations
  double range_m = 1.0;            ///< m, longest motion RRT-Connect adds at once
  double step_m = 0.01;            ///< m, motions tested at this resolution (FootprintSpace)
  double guide_fraction = 0.7;     ///< of the samples drawn near the guide, the rest uniform
  double guide_spread_m = 0.3;     ///< m, σ of a guided sample's offset from the guide
  double guide_spread_rad = 0.15;  ///< rad, σ of its heading from the guide's (either way)
};

/// Poses from `start` to `goal` (the first and last) inside `bounds`, every motion between two
/// free in `space` with each tested rectangle grown by a whole step_m (so the route's check,
/// grown by half a step, passes on any piece of it), after OMPL's simplification where that
/// keeps it so; nullopt when none is found within the iterations, or when start or goal is not
/// free grown by a step. Not reentrant (OMPL's seed is process-wide). `guide` (≥ 2 points: e.g. the
/// route of a disc as wide as the rectangle) is where most samples are drawn, headed along it.
std::optional<std::vector<Pose>> footprint_path(const geometry::FootprintSpace& space,
                                                const geometry::Box& bounds, const Pose& start,
                                                const Pose& goal, const std::vector<Vec2>& guide,
                                                const FootprintSearch& search);

}  // namespace tsd::planning
