#pragma once
// What the planner returns: the sub-goals, and what it saw on the way (for the writers).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tsd/core/pose.hpp"
#include "tsd/geometry/map.hpp"
#include "tsd/geometry/midpoints.hpp"
#include "tsd/geometry/workspace.hpp"
#include "tsd/planning/planner_config.hpp"

namespace tsd::planning {

/// m, the longest step between two poses of Route::footprint_path.
inline constexpr double kFootprintPathStep = 0.1;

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
  /// footprint, where the disc did not fit: the pallet's heading at each sub-goal, rad, and
  /// its poses along the whole route no more than kFootprintPathStep apart (first the start).
  /// Empty otherwise.
  std::vector<double> subgoal_headings;
  std::vector<Pose> footprint_path;

  /// The object's rectangle and margin the footprint path keeps, m (0 when none).
  double footprint_length_m = 0.0;
  double footprint_width_m = 0.0;
  double footprint_margin_m = 0.0;

  /// Start followed by every sub-goal.
  std::vector<Vec2> polyline() const;
};

/// Why a map has no route: the answer "no" (exit 1), never bad input (which throws Error).
enum class PlanFailure : std::uint8_t {
  kNone,                       ///< a route
  kDifferentParts,             ///< start and goal in parts of the map no passage joins
  kStartNearWall,              ///< the start nearer a wall than the clearance
  kGoalNearWall,               ///< the goal nearer a wall than the clearance
  kNarrowPassage,              ///< every way from start to goal narrower than 2 × clearance
  kMidpointGraphDisconnected,  ///< the paper's method: its midpoints do not join start and goal
};
/// Its name: "different_parts", "start_near_wall", "goal_near_wall", "narrow_passage",
/// "midpoint_graph_disconnected" ("" for kNone).
std::string_view plan_failure_name(PlanFailure f);
/// What the programs print before a failure's message: "no feasible route".
inline constexpr std::string_view kNoRoute = "no feasible route";

/// Outcome of planning: a route, or why there is none.
struct PlanResult {
  PlanFailure failure = PlanFailure::kNone;
  Route route;
  /// When failed: why, naming the place (e.g. the narrowest passage), without kNoRoute.
  std::string message;
  double plan_ms = 0.0;  ///< wall time of plan_route

  bool ok() const { return failure == PlanFailure::kNone; }
  /// "no feasible route: " and the message: the line the programs print.
  std::string error_line() const { return std::string(kNoRoute) + ": " + message; }
};

}  // namespace tsd::planning
