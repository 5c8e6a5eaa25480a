#pragma once
// A sampling-based alternative to the funnel path, kept to measure against (docs/performance.md):
// OMPL's PRM* or RRT* with a path-length objective and the clearance map as validity checker,
// then OMPL's path simplification.

#include <optional>
#include <vector>

#include "tsd/geometry/clearance.hpp"

namespace tsd::planning {

/// Which OMPL planner.
enum class OmplPlanner { kPrmStar, kRrtStar };

/// Options of ompl_path.
struct OmplOptions {
  OmplPlanner planner = OmplPlanner::kPrmStar;
  double time_s = 0.5;  ///< s, planning time (OMPL plans until it runs out)
  unsigned seed = 1;    ///< OMPL's global RNG seed, set before planning
};

/// A path from start to goal inside `space`'s component holding the start, every segment
/// checked with ClearanceMap::segment_clear; nullopt when OMPL finds none in the time.
/// Not deterministic: OMPL stops on wall time.
std::optional<std::vector<Vec2>> ompl_path(const geometry::ClearanceMap& space, Vec2 start,
                                           Vec2 goal, const OmplOptions& options);

}  // namespace tsd::planning
