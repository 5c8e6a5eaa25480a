// --method footprint: auto's route where the disc fits, else the pallet's rectangle in SE(2).

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "footprint_path.hpp"
#include "route_steps.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/footprint_space.hpp"
#include "tsd/planning/planner.hpp"

namespace tsd::planning {
namespace {

double direction(Vec2 a, Vec2 b) {
  return std::atan2(b.y - a.y, b.x - a.x);
}

/// `p` at the heading along `prefer`, or the nearest heading (in 64ths of a turn) at which the
/// rectangle is free there; none when it fits at no heading.
std::optional<Pose> free_pose(const geometry::FootprintSpace& space, Vec2 p, double prefer,
                              double grow_m) {
  constexpr int kTurns = 64;
  for (int k = 0; k <= kTurns / 2; ++k) {
    for (const int sign : {1, -1}) {
      const Pose pose{p, prefer + sign * k * 2 * std::numbers::pi / kTurns};
      if (space.pose_free(pose, grow_m)) return pose;
    }
  }
  return std::nullopt;
}

/// The pose a fraction `t` of the way from `a` to `b` (x, y linear, θ the shorter way).
Pose between(const Pose& a, const Pose& b, double t) {
  return {a.p + t * (b.p - a.p), a.theta + t * wrap_angle(b.theta - a.theta)};
}

}  // namespace

PlanResult plan_footprint_route(const geometry::Map& map, const PlannerConfig& config,
                                const Endpoints& overrides) {
  const auto t0 = std::chrono::steady_clock::now();
  PlannerConfig disc = config;
  disc.method = Method::kAuto;
  PlanResult as_disc = plan_route(map, disc, overrides);
  if (as_disc.ok() || as_disc.failure == PlanFailure::kDifferentParts) {
    as_disc.route.method = Method::kFootprint;
    return as_disc;
  }
  // The guide: the route of a disc as wide as the rectangle with its margin. Where even that
  // does not pass, the pallet passes at no heading: its message names the place.
  PlannerConfig thin = disc;
  // As footprint_path tests the rectangle: with its margin, grown by a step of the search.
  const FootprintSearch defaults;
  thin.clearance_m = 0.5 * config.object_width_m + config.footprint_margin_m + defaults.step_m;
  thin.turn_room_m = 0.0;
  thin.min_turn_gap_m = 0.0;
  PlanResult guided = plan_route(map, thin, overrides);
  if (!guided.ok()) return guided;
  Route route = std::move(guided.route);
  route.method = Method::kFootprint;
  route.lmax_m = config.lmax_m;
  route.footprint_length_m = config.object_length_m;
  route.footprint_width_m = config.object_width_m;
  route.footprint_margin_m = config.footprint_margin_m;
  const std::vector<Vec2> guide = route.polyline();
  const geometry::FootprintSpace space(route.workspace, config.object_length_m,
                                       config.object_width_m, config.footprint_margin_m);
  const auto start = free_pose(space, route.start, direction(guide[0], guide[1]), defaults.step_m);
  const auto goal = free_pose(space, route.goal, direction(guide[guide.size() - 2], guide.back()),
                              defaults.step_m);
  for (const auto& [pose, name, failure] : {std::tuple{start, "start", PlanFailure::kStartNearWall},
                                            std::tuple{goal, "goal", PlanFailure::kGoalNearWall}}) {
    if (!pose) {
      return no_route(
          failure,
          fmt::format("the {} × {} m pallet with its {:g} m margin fits {} {} at no "
                      "heading",
                      config.object_length_m, config.object_width_m, config.footprint_margin_m,
                      name, where(name == std::string("start") ? route.start : route.goal)));
    }
  }
  FootprintSearch search;
  // OMPL's seed is 32 bits and 0 means "any": fold the 64 bits, and never to 0.
  search.seed = static_cast<unsigned>(config.seed ^ (config.seed >> 32));
  if (search.seed == 0) search.seed = 0x9E3779B9U;
  search.iterations = config.footprint_iterations;
  geometry::Map part;
  part.parts = {route.workspace};
  const auto poses =
      footprint_path(space, geometry::bounding_box(part), *start, *goal, guide, search);
  if (!poses) {
    return no_route(
        PlanFailure::kNarrowPassage,
        fmt::format("no way for the {} × {} m pallet with its {:g} m margin found in {} "
                    "iterations (seed {}); more may find one",
                    config.object_length_m, config.object_width_m, config.footprint_margin_m,
                    config.footprint_iterations, config.seed));
  }
  // Sub-goals at the path's turns, legs longer than L_max split evenly; its poses every
  // kFootprintPathStep at most.
  route.subgoals.clear();
  route.footprint_path = {poses->front()};
  for (std::size_t i = 1; i < poses->size(); ++i) {
    const Pose& a = (*poses)[i - 1];
    const Pose& b = (*poses)[i];
    const double len = distance(a.p, b.p);
    const auto legs = std::max<long>(1, static_cast<long>(std::ceil(len / config.lmax_m)));
    for (long k = 1; k <= legs; ++k) {
      // The last one exactly at b (a + (b − a) may miss it by a rounding).
      const Pose s =
          k == legs ? b : between(a, b, static_cast<double>(k) / static_cast<double>(legs));
      route.subgoals.push_back(s.p);
      route.subgoal_headings.push_back(wrap_angle(s.theta));
    }
    const auto steps = std::max<long>(1, static_cast<long>(std::ceil(len / kFootprintPathStep)));
    for (long k = 1; k <= steps; ++k) {
      route.footprint_path.push_back(
          k == steps ? b : between(a, b, static_cast<double>(k) / static_cast<double>(steps)));
    }
  }
  route.length_m = polyline_length(route.polyline());
  // The contract, checked: every pose of the path keeps the rectangle and margin in the free
  // space, and so every move between two.
  for (std::size_t i = 1; i < route.footprint_path.size(); ++i) {
    if (!space.motion_free(route.footprint_path[i - 1], route.footprint_path[i])) {
      throw Error(ErrorKind::kInternal, "",
                  fmt::format("footprint path: the move to pose {} at {} meets a wall", i,
                              where(route.footprint_path[i].p)));
    }
  }
  PlanResult result;
  result.route = std::move(route);
  result.plan_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tsd::planning
