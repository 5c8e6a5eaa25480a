#pragma once
// What the planner returns: the sub-goals, and what it saw on the way (for the writers).

#include <string>
#include <vector>

#include "tsd/geometry/map.hpp"
#include "tsd/geometry/midpoints.hpp"
#include "tsd/geometry/workspace.hpp"
#include "tsd/planning/planner_config.hpp"

namespace tsd::planning {

/// A planned route. `subgoals` are in visiting order and the last one equals `goal`; every leg
/// (start → subgoals[0] → …) is at most lmax long and keeps the clearance.
struct Route {
  Vec2 start;
  Vec2 goal;
  std::vector<Vec2> subgoals;
  double length_m = 0.0;  ///< start, then every sub-goal
  Method method = Method::kAuto;
  double lmax_m = 0.0;
  double clearance_m = 0.0;

  /// The polygon the route runs in (the map part holding the start), normalised.
  geometry::PolygonData workspace;
  std::vector<geometry::ClassifiedVertex> vertices;  ///< inner and outer vertices (no flats)
  std::vector<geometry::Midpoint> midpoints;         ///< Algorithm 2's output on `workspace`

  /// Start followed by every sub-goal.
  std::vector<Vec2> polyline() const;
};

/// Outcome of planning. `ok` false is an expected answer ("no feasible route"), with the reason
/// in `message`; bad input throws Error instead.
struct PlanResult {
  bool ok = false;
  Route route;
  std::string message;   ///< when !ok: why, naming the place (e.g. the narrowest passage)
  double plan_ms = 0.0;  ///< wall time of plan_route
};

}  // namespace tsd::planning
