#include "tsd/planning/planner.hpp"

#include <fmt/format.h>

#include <chrono>

#include "route_steps.hpp"
#include "shortest_path.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/navmesh.hpp"
#include "tsd/geometry/simplify.hpp"
#include "tsd/geometry/workspace.hpp"
#include "turn_room.hpp"

namespace tsd::planning {
namespace {

/// More sub-goals than any robot will follow: a sign of an --lmax far too small for the map.
constexpr double kMaxSubgoals = 1e6;

/// The part holding `p`, or throws naming where `p` is instead.
std::size_t part_holding(const std::vector<geometry::Workspace>& parts, Vec2 p, const char* name,
                         bool from_flag) {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].contains(p)) return i;
  }
  std::string why = "outside the free space";
  for (const auto& ws : parts) {
    if (const std::size_t h = ws.hole_containing(p); h > 0) {
      why = fmt::format("inside hole {} (an obstacle)", h);
    }
  }
  throw Error(from_flag ? ErrorKind::kUsage : ErrorKind::kInvalidData,
              from_flag ? std::string("--") + name : "",
              fmt::format("{} {} is {}", name, where(p), why));
}

/// The taut path from start to goal through `space`'s component holding both, if any.
std::optional<std::vector<Vec2>> path_in(const geometry::ClearanceMap& space, Vec2 start,
                                         Vec2 goal) {
  const int comp = space.component_of(start);
  if (comp < 0 || comp != space.component_of(goal)) return std::nullopt;
  const geometry::NavMesh mesh(space.components()[static_cast<std::size_t>(comp)]);
  return shortest_path(mesh, start, goal);
}

}  // namespace

std::string where(Vec2 p) {
  return fmt::format("({:.2f} {:.2f})", p.x, p.y);
}

PlanResult no_route(PlanFailure failure, std::string message) {
  PlanResult r;
  r.failure = failure;
  r.message = std::move(message);
  return r;
}

PlanResult planned(Route route, std::chrono::steady_clock::time_point t0) {
  PlanResult result;
  result.route = std::move(route);
  result.plan_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::string_view plan_failure_name(PlanFailure f) {
  switch (f) {
    case PlanFailure::kNone:
      return "";
    case PlanFailure::kDifferentParts:
      return "different_parts";
    case PlanFailure::kStartNearWall:
      return "start_near_wall";
    case PlanFailure::kGoalNearWall:
      return "goal_near_wall";
    case PlanFailure::kNarrowPassage:
      return "narrow_passage";
    case PlanFailure::kMidpointGraphDisconnected:
      return "midpoint_graph_disconnected";
  }
  return "";
}

PlanResult plan_route(const geometry::Map& map, const PlannerConfig& config,
                      const Endpoints& overrides) {
  const auto t0 = std::chrono::steady_clock::now();
  config.validate();
  if (config.method == Method::kFootprint) return plan_footprint_route(map, config, overrides);
  const std::optional<Vec2> start = overrides.start ? overrides.start : map.start;
  const std::optional<Vec2> goal = overrides.goal ? overrides.goal : map.goal;
  if (!start || !goal) {
    throw Error(ErrorKind::kUsage, "",
                "the map has no start and goal points: give --start X,Y and --goal X,Y");
  }

  std::vector<geometry::Workspace> parts;
  for (const auto& p : map.parts) parts.emplace_back(p);
  const std::size_t part = part_holding(parts, *start, "start", overrides.start.has_value());
  const std::size_t goal_part = part_holding(parts, *goal, "goal", overrides.goal.has_value());
  if (part != goal_part) {
    return no_route(PlanFailure::kDifferentParts,
                    fmt::format("start {} and goal {} lie in different parts of the map "
                                "(polygons {} and {}), which no passage connects",
                                where(*start), where(*goal), part, goal_part));
  }
  const geometry::Workspace& ws = parts[part];
  const double c = config.clearance_m;
  const geometry::ClearanceMap clearance(ws.polygon(), c, config.arc_segments);
  for (const auto& [p, name] : {std::pair{*start, "start"}, std::pair{*goal, "goal"}}) {
    const double d = clearance.wall_distance(p);
    if (d < c - clearance.tolerance() || clearance.component_of(p) < 0) {
      return no_route(std::string_view(name) == "start" ? PlanFailure::kStartNearWall
                                                        : PlanFailure::kGoalNearWall,
                      fmt::format("{} {} is {:.2f} m from the nearest wall, nearer than "
                                  "the {:.2f} m clearance the pallet needs",
                                  name, where(p), d, c));
    }
  }
  if (clearance.component_of(*start) != clearance.component_of(*goal)) {
    const Bottleneck b = find_bottleneck(ws.polygon(), *start, *goal, c, config.arc_segments);
    return no_route(PlanFailure::kNarrowPassage,
                    fmt::format("passage of {:.2f} m near {} is narrower than the {:.2f} m "
                                "the pallet needs",
                                b.width_m, where(b.where), 2 * c));
  }

  Route route;
  route.start = *start;
  route.goal = *goal;
  route.method = config.method;
  route.lmax_m = config.lmax_m;
  route.clearance_m = c;
  route.workspace = ws.polygon();
  // Vertices are classified on the ring the clearance region was eroded from, so noise far
  // below the pallet's size (sub-millimetre zig-zags, rounding) makes no inner vertices.
  const geometry::Workspace plan_ws(
      geometry::simplify_polygon(ws.polygon(), geometry::ClearanceMap::kSimplify));
  for (const auto& v : plan_ws.classify_vertices()) {
    if (v.kind != geometry::VertexKind::kFlat) route.vertices.push_back(v);
  }
  // Only pairs whose midpoint the pallet can occupy: across the corridor, not along a wall
  // (docs/paper-mapping.md, Algorithm 2).
  const int free_component = clearance.component_of(*start);
  route.midpoints = geometry::generate_midpoints(plan_ws, [&clearance, free_component](Vec2 m) {
    return clearance.component_of(m) == free_component;
  });

  std::vector<Vec2> waypoints;
  if (config.method == Method::kPaper) {
    auto ordered = order_midpoints(clearance, *start, *goal, route.midpoints);
    if (!ordered) {
      return no_route(PlanFailure::kMidpointGraphDisconnected,
                      "the paper's midpoint graph does not connect start and goal "
                      "with the clearance; --method auto plans without it");
    }
    waypoints = std::move(*ordered);
  } else {
    // Plan in the mitred erosion too (one turn per corner instead of one per chord) and take
    // its path unless it is more than config.mitre_detour times longer: the mitred region is a
    // little smaller than the exact one and can close a passage only the exact region admits.
    auto path = path_in(clearance, *start, *goal);
    if (!path) {
      throw Error(ErrorKind::kInternal, "", "shortest path failed in a connected component");
    }
    const geometry::ClearanceMap mitred(ws.polygon(), c, config.arc_segments,
                                        geometry::CornerStyle::kMitre);
    if (auto sharp = path_in(mitred, *start, *goal);
        sharp && polyline_length(*sharp) <= config.mitre_detour * polyline_length(*path)) {
      path = std::move(sharp);
    }
    waypoints = std::move(*path);
    merge_close_waypoints(waypoints, clearance, config.min_turn_gap_m);
  }
  if (config.turn_room_m > 0) {
    detail::make_turn_room(waypoints, clearance, config.turn_room_m, config.turn_shift_m);
  }
  const double pieces = polyline_length(waypoints) / config.lmax_m;
  if (pieces > kMaxSubgoals) {
    throw Error(
        ErrorKind::kUsage, "--lmax",
        fmt::format(
            "{:g} m would cut the {:.1f} m route into about {:.3g} legs, more than {:g}: raise it",
            config.lmax_m, polyline_length(waypoints), pieces, kMaxSubgoals));
  }
  const auto rule =
      config.method == Method::kPaper ? geometry::SplitRule::kPaper : geometry::SplitRule::kEven;
  route.subgoals = subgoals_along(waypoints, config.lmax_m, rule);
  if (route.subgoals.empty()) route.subgoals.push_back(*goal);  // start == goal
  route.length_m = polyline_length(route.polyline());

  // The contract, checked rather than assumed: every leg keeps the clearance.
  const auto line = route.polyline();
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (!(line[i - 1] == line[i]) && !clearance.segment_clear(line[i - 1], line[i])) {
      throw Error(
          ErrorKind::kInternal, "",
          fmt::format("leg {} from {} to {} comes within {:.4f} m of a wall (clearance {:.4f} m)",
                      i, where(line[i - 1]), where(line[i]),
                      clearance.wall_distance(line[i - 1], line[i]), c));
    }
  }

  return planned(std::move(route), t0);
}

}  // namespace tsd::planning
