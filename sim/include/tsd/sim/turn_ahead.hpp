#pragma once
// The route's next turn, as a policy that reads the route ahead is told it (ours, with goal
// headings): plain points and headings; the sim knows no planner.

#include "tsd/core/pose.hpp"

namespace tsd::sim {

/// The first sub-goal from the one in force on whose leg the route's heading changes by more
/// than a few tenths of a radian (modulo π).
struct TurnAhead {
  Pose at;        ///< the sub-goal it turns at, with the heading before the turn (rad)
  double to_rad;  ///< rad, the heading after it
  Vec2 towards;   ///< the sub-goal after the turn
};

}  // namespace tsd::sim
