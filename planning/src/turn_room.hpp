#pragma once
// Making room at the route's turns: the robot has to get round the pallet there.

#include <vector>

#include "tsd/core/vec2.hpp"
#include "tsd/geometry/clearance.hpp"

namespace tsd::planning::detail {

/// Moves every interior point of `waypoints` (start and goal stay) by at most `shift_m` to where
/// the wall distance reaches clearance + `room_m`, or as near it as the corridor allows, taking
/// among the best places the nearest to where the point was. Both legs of a moved point stay
/// clear (ClearanceMap::segment_clear). Points are moved in order, each against its already
/// moved predecessor.
void make_turn_room(std::vector<Vec2>& waypoints, const geometry::ClearanceMap& clearance,
                    double room_m, double shift_m);

}  // namespace tsd::planning::detail
