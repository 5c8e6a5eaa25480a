#pragma once
// The planner's steps, one function each (planner.cpp strings them together).

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/midpoints.hpp"
#include "tsd/geometry/split.hpp"

namespace tsd::planning {

struct PlannerConfig;
struct Endpoints;
struct PlanResult;
struct Route;
enum class PlanFailure : std::uint8_t;

/// "(x.xx y.yy)": a place in a message (planner.cpp).
std::string where(Vec2 p);
/// The answer "no route" for `failure`, with its message (planner.cpp).
PlanResult no_route(PlanFailure failure, std::string message);
/// The answer `route`, planned since `t0` (planner.cpp).
PlanResult planned(Route route, std::chrono::steady_clock::time_point t0);

/// --method footprint (footprint_route.cpp): auto's route when the disc fits or the parts
/// differ; else the pallet's rectangle in SE(2) along the route of a disc as wide as it, with
/// headings at the sub-goals and Route::footprint_path.
PlanResult plan_footprint_route(const geometry::Map& map, const PlannerConfig& config,
                                const Endpoints& overrides);

/// Nearest candidates whose visibility is tested per node of the paper's midpoint graph: the
/// graph stays O(m·k) edges instead of all O(m²) pairs.
inline constexpr std::size_t kPaperNeighbours = 24;

/// Puts the paper's midpoints in visiting order: a shortest path (Boost.Graph Dijkstra) from
/// start to goal over {start, midpoints, goal}, where two nodes are linked when the segment
/// between them keeps the clearance. Midpoints outside the start's eroded component are dropped
/// (the pallet cannot stand there). Each node tests its kPaperNeighbours nearest nodes.
/// Returns start, the midpoints used, goal; nullopt when the graph does not connect them.
std::optional<std::vector<Vec2>> order_midpoints(const geometry::ClearanceMap& clearance,
                                                 Vec2 start, Vec2 goal,
                                                 const std::vector<geometry::Midpoint>& midpoints);

/// Algorithm 4: the sub-goals along `waypoints` (start first): every waypoint after the start,
/// with Algorithm 3's split points inserted into legs longer than `lmax_m`. The last sub-goal is
/// the last waypoint.
std::vector<Vec2> subgoals_along(const std::vector<Vec2>& waypoints, double lmax_m,
                                 geometry::SplitRule rule);

/// Ours (auto): interior waypoints nearer than `min_gap_m` to the waypoint kept before them are
/// dropped where the leg from that waypoint to the next one still keeps the clearance, so no two
/// turns sit within the sub-goal radius of each other (corners of a pillar, a wall's kink a few
/// centimetres long); the last turn goes too when it is that near the goal. Start and goal
/// always stay. O(n) clearance tests.
void merge_close_waypoints(std::vector<Vec2>& waypoints, const geometry::ClearanceMap& clearance,
                           double min_gap_m);

/// The narrowest passage that separates start and goal when the clearance disconnects them.
struct Bottleneck {
  double width_m = 0.0;  ///< m, twice the largest clearance that still connects them
  Vec2 where;            ///< m, a point in the passage
};

/// Binary search on the clearance for the largest value that keeps start and goal connected,
/// then locates the passage along the path at that clearance. Preconditions: start and goal
/// are in `polygon`, each at least `clearance_m` from the walls, and disconnected at
/// `clearance_m`. About 14 erosions of the polygon: O(14 · n log n).
Bottleneck find_bottleneck(const geometry::PolygonData& polygon, Vec2 start, Vec2 goal,
                           double clearance_m, int arc_segments);

}  // namespace tsd::planning
