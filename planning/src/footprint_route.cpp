// --method footprint: auto's route where the disc fits, else the pallet's rectangle in SE(2).

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "footprint_path.hpp"
#include "route_steps.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/footprint_space.hpp"
#include "tsd/planning/planner.hpp"

namespace tsd::planning {
namespace {

/// m: a narrow stretch no longer than this is a door, which the pallet is pushed through
/// straight, from its length before the door's pose (door_between) to its length after it.
constexpr double kDoorStretch = 4.5;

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

/// Calls `f` with the poses that cut the move from `p` to `q` into the fewest equal steps of at
/// most `step` m (x, y linear, θ the shorter way), `q` itself last and exactly.
template <class F>
void in_steps(const Pose& p, const Pose& q, double step, F&& f) {
  const auto n = std::max<long>(1, static_cast<long>(std::ceil(distance(p.p, q.p) / step)));
  for (long k = 1; k <= n; ++k) {
    f(k == n ? q : between(p, q, static_cast<double>(k) / static_cast<double>(n)));
  }
}

/// A polyline's points every `step` m at most along it (its vertices included), with the arc
/// length at each.
struct Samples {
  std::vector<Vec2> points;
  std::vector<double> s;
};
Samples sample_polyline(const std::vector<Vec2>& line, double step) {
  Samples out{{line.front()}, {0.0}};
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double len = distance(line[i - 1], line[i]);
    const auto n = std::max<long>(1, static_cast<long>(std::ceil(len / step)));
    for (long k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      out.points.push_back(k == n ? line[i] : line[i - 1] + t * (line[i] - line[i - 1]));
      out.s.push_back(out.s.back() + len / static_cast<double>(n));
    }
  }
  return out;
}

/// The part of `line` (sampled as `at`) from sample a to sample b.
std::vector<Vec2> piece_of(const std::vector<Vec2>& line, const Samples& at, std::size_t a,
                           std::size_t b) {
  std::vector<Vec2> out{at.points[a]};
  // Vertices of the line strictly between the two samples' arc lengths.
  double s = 0.0;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    s += distance(line[i - 1], line[i]);
    if (s > at.s[a] + 1e-9 && s < at.s[b] - 1e-9) out.push_back(line[i]);
  }
  out.push_back(at.points[b]);
  return out;
}

/// The stretches of the guide where the disc does not fit within `reach_m` of it (the guide, a
/// thinner disc's shortest path, runs closer to the walls at every corner; `reach_m` is less
/// than its clearance, so a point that near is never beyond a wall), each widened by `margin_m`
/// along it and on to the first sample where the disc itself fits (overlapping ones joined):
/// [first, last] sample indices. The samples just outside them are where the disc fits.
std::vector<std::pair<std::size_t, std::size_t>> narrow_stretches(
    const geometry::ClearanceMap& disc, const Samples& at, double reach_m, double margin_m) {
  const std::size_t n = at.points.size();
  auto fits_near = [&](Vec2 p) {
    if (disc.component_of(p) >= 0) return true;
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * std::numbers::pi * k / 16;
      if (disc.component_of(p + reach_m * Vec2{std::cos(a), std::sin(a)}) >= 0) return true;
    }
    return false;
  };
  std::vector<char> narrow(n, 0);
  for (std::size_t i = 0; i < n; ++i) narrow[i] = fits_near(at.points[i]) ? 0 : 1;
  std::vector<char> near(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!narrow[i]) continue;
    for (std::size_t j = i; j < n && at.s[j] - at.s[i] <= margin_m; ++j) near[j] = 1;
    for (std::size_t j = i + 1; j-- > 0 && at.s[i] - at.s[j] <= margin_m;) near[j] = 1;
  }
  // On to where the disc fits, so that auto's route can start and end there.
  for (std::size_t i = 1; i < n; ++i) {
    if (near[i - 1] && !near[i] && disc.component_of(at.points[i]) < 0) near[i] = 1;
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    if (near[i + 1] && !near[i] && disc.component_of(at.points[i]) < 0) near[i] = 1;
  }
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!near[i]) continue;
    if (!out.empty() && out.back().second + 1 == i) {
      out.back().second = i;
    } else {
      out.emplace_back(i, i);
    }
  }
  return out;
}

/// The most the rectangle at `pose` can be grown and still be free, m (to 5 mm), at most `cap_m`;
/// negative when it is not free at all.
double fit_gap(const geometry::FootprintSpace& space, const Pose& pose, double cap_m) {
  if (!space.pose_free(pose)) return -1.0;
  double lo = 0.0;
  double hi = cap_m;
  while (hi - lo > 0.005) {
    const double mid = 0.5 * (lo + hi);
    (space.pose_free(pose, mid) ? lo : hi) = mid;
  }
  return lo;
}

/// A door on the guide between samples a and b: where the guide passes nearest the walls, the
/// pose there at which the rectangle keeps the most clear (its heading in 256ths of a half turn,
/// then moved across to the middle in 2 cm steps up to 0.3 m, and both again), headed the way
/// the guide goes; with the sample it is at. None where the pallet does not fit there.
struct Door {
  Pose pose;
  std::size_t at = 0;
};
std::optional<Door> door_between(const geometry::FootprintSpace& space,
                                 const geometry::ClearanceMap& walls, const Samples& at,
                                 std::size_t a, std::size_t b) {
  std::size_t k = a;
  double nearest = INFINITY;
  for (std::size_t i = a; i <= b; ++i) {
    const double d = walls.wall_distance(at.points[i]);
    if (d < nearest) {
      nearest = d;
      k = i;
    }
  }
  const double cap = 0.5;
  Pose best{at.points[k], 0.0};
  double gap = -1.0;
  auto try_pose = [&](const Pose& pose) {
    const double g = fit_gap(space, pose, cap);
    if (g > gap) {
      gap = g;
      best = pose;
    }
  };
  // Turned, then moved across; twice (off the middle the best heading leans).
  constexpr int kTurns = 256;
  for (int round = 0; round < 2; ++round) {
    const Vec2 here = best.p;
    for (int t = 0; t < kTurns; ++t) try_pose({here, std::numbers::pi * t / kTurns});
    if (gap < 0.0) return std::nullopt;
    const Pose square = best;
    const Vec2 across = heading(square.theta + 0.5 * std::numbers::pi);
    for (double o = -0.3; o <= 0.3 + 1e-9; o += 0.02)
      try_pose({square.p + o * across, square.theta});
  }
  // (Headed the way the stretch goes: near a jamb the guide may run almost across the door.)
  const Vec2 way = at.points[b] - at.points[a];
  if (dot(heading(best.theta), way) < 0) best.theta = wrap_angle(best.theta + std::numbers::pi);
  return Door{best, k};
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
  const geometry::Box bounds = geometry::bounding_box(part);
  route.subgoals.clear();
  route.subgoal_headings.clear();
  route.footprint_path = {*start};

  // Appends the rectangle's SE(2) path from a to b along `along`: sub-goals at its turns with
  // their headings, legs longer than L_max split evenly, poses every kFootprintPathStep at most.
  auto append_poses = [&](const std::vector<Pose>& poses) {
    const Pose& a = poses.front();
    if (distance(route.footprint_path.back().p, a.p) > 1e-9 ||
        std::abs(wrap_angle(route.footprint_path.back().theta - a.theta)) > 1e-9) {
      route.footprint_path.push_back(a);  // turning where the disc fits: any heading does
    }
    for (std::size_t i = 1; i < poses.size(); ++i) {
      const Pose& p = poses[i - 1];
      const Pose& q = poses[i];
      in_steps(p, q, config.lmax_m, [&](const Pose& g) {
        route.subgoals.push_back(g.p);
        route.subgoal_headings.push_back(wrap_angle(g.theta));
      });
      in_steps(p, q, kFootprintPathStep, [&](const Pose& g) { route.footprint_path.push_back(g); });
    }
  };
  auto append_se2 = [&](const Pose& a, const Pose& b, const std::vector<Vec2>& along) {
    const auto poses = footprint_path(space, bounds, a, b, along, search);
    if (!poses) return false;
    append_poses(*poses);
    return true;
  };
  // Appends auto's route for the disc from a to b (sub-goals without headings but the last,
  // which gets `arrive`: the pose the SE(2) path after it starts from), poses headed along it.
  auto append_disc = [&](Vec2 a, Vec2 b, double arrive) {
    const PlanResult piece = plan_route(map, disc, Endpoints{a, b});
    if (!piece.ok()) return false;
    Vec2 at = a;
    for (const Vec2 g : piece.route.subgoals) {
      const double h = direction(at, g);
      route.footprint_path.push_back({at, h});
      in_steps({at, h}, {g, h}, kFootprintPathStep,
               [&](const Pose& q) { route.footprint_path.push_back(q); });
      route.subgoals.push_back(g);
      route.subgoal_headings.push_back(NAN);
      at = g;
    }
    route.subgoal_headings.back() = arrive;
    return true;
  };

  // Only where the disc does not fit (widened by the pallet's length, so that it is lined up
  // before a door and still after it) is the rectangle searched in SE(2); elsewhere auto's route.
  // Where that cannot be joined up, the whole route in SE(2).
  const geometry::ClearanceMap disc_space(route.workspace, config.clearance_m);
  const Samples at = sample_polyline(guide, kFootprintPathStep);
  const auto stretches = narrow_stretches(disc_space, at, config.clearance_m - thin.clearance_m,
                                          config.object_length_m);
  const std::size_t last = at.points.size() - 1;
  auto along_at = [&](std::size_t i) {
    return i < last ? direction(at.points[i], at.points[i + 1])
                    : direction(at.points[i - 1], at.points[i]);
  };
  // Appends the SE(2) path of a stretch from a to b (samples). Through a door (a stretch no
  // longer than kDoorStretch) it is pushed straight, at the heading at which it keeps the most
  // clear there, from the pallet's length before it to as far after it (its near end then half
  // its length clear of the door's middle: on a shorter way out it turns with its trailing end
  // still in the frame), so that it comes in lined up: the SE(2) path to there and on from there
  // (where those do not join up, one path for the stretch).
  auto append_through = [&](const Pose& pa, const Pose& pb, std::size_t a, std::size_t b) {
    const double approach = config.object_length_m;
    if (at.s[b] - at.s[a] <= kDoorStretch) {
      if (const auto door = door_between(space, disc_space, at, a, b)) {
        const Vec2 u = heading(door->pose.theta);
        const Pose in{door->pose.p - approach * u, door->pose.theta};
        const Pose out{door->pose.p + approach * u, door->pose.theta};
        std::size_t i = door->at;
        while (i > a && at.s[door->at] - at.s[i] < approach) --i;
        std::size_t j = door->at;
        while (j < b && at.s[j] - at.s[door->at] < approach) ++j;
        const std::size_t mark_s = route.subgoals.size();
        const std::size_t mark_p = route.footprint_path.size();
        if (i > a && j < b && space.motion_free(in, out, defaults.step_m, defaults.step_m) &&
            append_se2(pa, in, piece_of(guide, at, a, i))) {
          append_poses({in, out});
          if (append_se2(out, pb, piece_of(guide, at, j, b))) return true;
        }
        route.subgoals.resize(mark_s);
        route.subgoal_headings.resize(mark_s);
        route.footprint_path.resize(mark_p);
      }
    }
    return append_se2(pa, pb, piece_of(guide, at, a, b));
  };

  bool pieced =
      !stretches.empty() && (stretches.front().first > 0 || stretches.back().second < last);
  if (pieced) {
    Vec2 cursor = route.start;
    for (const auto& [first, final] : stretches) {
      // The samples just outside the stretch, where the disc fits (none at the route's ends).
      const bool from_room = first > 0;
      const bool to_room = final < last;
      const std::size_t a = from_room ? first - 1 : 0;
      const std::size_t b = to_room ? final + 1 : last;
      const auto pa =
          from_room ? free_pose(space, at.points[a], along_at(a), defaults.step_m) : start;
      const auto pb = to_room ? free_pose(space, at.points[b], along_at(b), defaults.step_m) : goal;
      pieced = pa && pb &&
               (!from_room || append_disc(cursor, at.points[a], wrap_angle(pa->theta))) &&
               append_through(*pa, *pb, a, b);
      if (!pieced) break;
      cursor = pb->p;
    }
    if (pieced && stretches.back().second < last) {
      pieced = append_disc(cursor, route.goal, NAN);
    }
  }
  if (!pieced) {
    route.subgoals.clear();
    route.subgoal_headings.clear();
    route.footprint_path = {*start};
    if (!append_se2(*start, *goal, guide)) {
      return no_route(
          PlanFailure::kNarrowPassage,
          fmt::format("no way for the {} × {} m pallet with its {:g} m margin found in {} "
                      "iterations (seed {}); more may find one",
                      config.object_length_m, config.object_width_m, config.footprint_margin_m,
                      config.footprint_iterations, config.seed));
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
  return planned(std::move(route), t0);
}

}  // namespace tsd::planning
