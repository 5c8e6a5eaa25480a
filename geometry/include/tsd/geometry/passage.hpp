#pragma once
// The narrowest passage of a polygon's free space.

#include <optional>

#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// Width of the narrowest passage of `polygon`'s free space, m: 2r for the least r at which
/// the free space eroded by r (a disc of radius r kept off every wall) changes by a passage
/// closing — a part splitting in two, or an obstacle joining a wall or another obstacle.
/// Widths from `min_width_m` to `max_width_m` are searched, on a ladder of erosions 1.3 apart
/// then by bisection to within 1 %; none (nullopt) when no passage closes there, e.g. in a room
/// without obstacles, which shrinks to nothing without one. A passage that opens and is cut off
/// between two rungs of the ladder (a small room behind a door barely narrower than the room)
/// can be missed. About 15 GEOS buffers of the polygon for a map in metres. With `refine`
/// false, no bisection: the ladder's rung, an upper bound at most 1.3 times too wide.
std::optional<double> narrowest_passage_m(const PolygonData& polygon, double min_width_m,
                                          double max_width_m, bool refine = true);

}  // namespace tsd::geometry
