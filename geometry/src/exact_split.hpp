#pragma once
// The exact form of split_segment, for tests that check the points in exact arithmetic.

#include <vector>

#include "cgal_types.hpp"
#include "tsd/geometry/split.hpp"

namespace tsd::geometry::detail {

/// As split_segment, but returns the exact EPECK points before rounding. Each point is
/// a + t·(b − a) with t an exact rational, so it lies exactly on segment ab.
std::vector<Epeck::Point_2> split_segment_exact(Vec2 a, Vec2 b, double lmax_m, SplitRule rule);

}  // namespace tsd::geometry::detail
