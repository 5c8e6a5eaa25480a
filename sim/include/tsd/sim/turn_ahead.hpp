#pragma once
// The route's next turn, as a policy that reads the route ahead is told it (ours, with goal
// headings): plain points and headings; the sim knows no planner.

#include <cstddef>
#include <optional>
#include <vector>

#include "tsd/core/pose.hpp"

namespace tsd::sim {

/// The first sub-goal from the one in force on whose leg the route's heading changes by more
/// than a few tenths of a radian (modulo π).
struct TurnAhead {
  Pose at;        ///< the sub-goal it turns at, with the heading before the turn (rad)
  double to_rad;  ///< rad, the heading after it
  Vec2 towards;   ///< the sub-goal after the turn
};

/// rad: a route with headings turns where two sub-goals' headings differ by more (modulo π).
inline constexpr double kTurnAheadRad = 0.3;

/// What a policy that reads the route ahead is told at a route's point `k`, the goal in force:
/// its heading, the point after it, and the route's next turn.
struct RouteAhead {
  double heading = NAN;           ///< rad, NaN for none
  std::optional<Pose> after;      ///< the point after k and its heading (rad, NaN for none)
  std::optional<TurnAhead> turn;  ///< the route's next turn from k on
};

/// For the goal `points[k]` of a route with `headings` (one per point, rad, NaN where none;
/// empty for a route without headings: then nothing is told): the heading at k, the point
/// after it, and the first point j > k whose heading differs from the one before it by more
/// than kTurnAheadRad, looked for only along points with headings (a turn beyond one shown
/// none is not this one's).
RouteAhead route_ahead(const std::vector<Vec2>& points, const std::vector<double>& headings,
                       std::size_t k);

}  // namespace tsd::sim
