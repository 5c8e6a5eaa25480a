#pragma once
// Range readings to the walls (ours, beside the paper's observation): what a planar scanner at
// a point would measure, on the walls as plain rings.

#include <vector>

#include "tsd/core/pose.hpp"

namespace tsd::sim {

/// m: the distance from `origin` to the nearest wall along each of `count` rays, the first
/// along `first_rad` and the others turned counter-clockwise by 2π/count each, capped at
/// `range_m` (so also for a ray that meets no wall, and 0 for an origin on a wall). The walls
/// are closed rings (the last point joins the first).
std::vector<double> wall_ranges(const std::vector<Ring>& walls, Vec2 origin, double first_rad,
                                int count, double range_m);

}  // namespace tsd::sim
