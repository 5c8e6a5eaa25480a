#pragma once
// What a transport run needs from planning: whether a model suits the goals it will be shown,
// the route it pushes (with the default's fall-back from the paper's method to auto), and the
// re-planner its recovery uses. What tsdtransport calls, here so that tests reach it.

#include <optional>
#include <string>

#include "tsd/geometry/map.hpp"
#include "tsd/planning/planner.hpp"
#include "tsd/transport/report.hpp"
#include "tsd/transport/transport.hpp"

namespace tsd::transport {

/// Throws Error(kUsage) when a model does not suit the goals a run shows it: naming --model for
/// one trained end to end in a map (`sle_m` 0) unless the run is `end_to_end`; naming
/// --lookahead or --lmax when one trained in an SLE of side `sle_m` would be shown goals farther
/// than half that side (the moving goal `lookahead` ahead when pursuing, else a sub-goal a leg,
/// `lmax_m`, away). `model` names it in the message. Nothing to check end to end.
void check_model_reach(const std::string& model, double sle_m, const TransportConfig& config,
                       double lmax_m, bool end_to_end = false);

/// The route a run pushes and how it was planned.
struct RunRoute {
  planning::PlanResult plan;
  planning::PlannerConfig config;  ///< what planned it: method auto after a fall-back
  /// When the paper's method was left for auto: why it had no route (its message up to ';').
  std::optional<std::string> fell_back;
  /// m, the clearance asked for, when the route keeps the turn room along its whole length
  /// (config.clearance_m is then that plus the turn room); none otherwise.
  std::optional<double> asked_clearance_m = std::nullopt;
  /// Whether the paper's method planned the asked clearance and only the widened route is
  /// auto's (fell_back then says why).
  bool widened_off_paper = false;
  bool widened() const { return asked_clearance_m.has_value(); }
};
/// A widened route is taken only if it is at most this many times as long as the narrower one.
inline constexpr double kWidenedLengthRatio = 1.1;
/// Plans `map` with `config`. With `paper_else_auto` (tsdtransport's default, no --method
/// given), a paper-method plan whose midpoint graph does not join start and goal is planned
/// again with auto, which is taken when it has a route. Ours, with a turn room (the paper's
/// method and auto; not footprint): the route is also planned with the clearance widened by the
/// turn room — the pallet then keeps that room from the walls along every leg, not only at
/// turns — and that route (falling back to auto as above; when the asked clearance did not, its
/// note says the clearance was widened) is taken when it plans, within plan_route's limits, and
/// is at most kWidenedLengthRatio times as long (a passage too narrow for it, or a long way
/// round, keeps the route of the asked clearance). Errors as plan_route's, naming no file.
RunRoute plan_run_route(const geometry::Map& map, const planning::PlannerConfig& config,
                        const planning::Endpoints& ends, bool paper_else_auto);

/// The note tsdtransport prints when the route is not the paper's method's although no --method
/// asked otherwise (`route.fell_back`), without the program and file; none otherwise.
std::optional<std::string> fallback_note(const RunRoute& route);

/// The paper's Table 4 baseline (--end-to-end): one leg from the start straight to the goal
/// (legs unlimited, method auto, no turn room: the planner only checks the endpoints), no route
/// to pursue, and the end-to-end step limit unless `keep_leg_steps`.
void make_end_to_end(planning::PlannerConfig& plan, TransportConfig& config, bool keep_leg_steps,
                     int end_to_end_steps);

/// The headings a run shows the policy for a route's sub-goals: the route's, and where it plans
/// none (the disc's stretches of a footprint route) for a sub-goal within `reach_m` of route
/// before the next one it plans one for, the leg's direction, so that the pallet comes to a door
/// lengthwise (an earlier ablation with the scripted pusher: 287/300 through maps/doors.wkt
/// against 244/300 when those sub-goals had none); for the others none (the sub-goal itself, as
/// the scripted pusher pushes on a route without headings; to the warehouse's office, 80/100
/// against 48/100 with the leg's direction everywhere). `start` is where the first leg begins.
/// Empty stays empty.
inline constexpr double kLengthwiseReachM = 8.0;
std::vector<double> lengthwise(const std::vector<Vec2>& subgoals,
                               const std::vector<double>& headings, Vec2 start,
                               double reach_m = kLengthwiseReachM);

/// The task a run pushes along `route`: its walls, start and sub-goals (only the goal when
/// `end_to_end`), the world, and recovery's re-planner (none end to end).
TransportTask task_along(const geometry::Map& map, const RunRoute& route,
                         const sim::SimConfig& world, bool end_to_end);

/// Records in `info` (whose policy members the caller set) what the run does: the map as given,
/// L_max (0 end to end), the method ("end-to-end" end to end), recovery, the pass radius, the
/// lookahead (its gain only when pursuing), the trials of the whole run, the shard, and the
/// route's sub-goal count, length and clearance.
void describe_run(RunInfo& info, const std::string& map, const RunRoute& route,
                  const std::string& method, const TransportConfig& config,
                  std::size_t trials_total, Shard shard, bool end_to_end);

/// Recovery's re-planner: from where the pallet is to `goal` with `config`, or, when the pallet
/// is too near a wall for that clearance, with `asked_clearance_m` (a widened route's asked
/// one) when given and smaller, then with the pallet's bare half-diagonal; none when none plans
/// (the trial keeps its sub-goals). Holds its own copy of the map.
Replanner replanner(const geometry::Map& map, const planning::PlannerConfig& config, Vec2 goal,
                    std::optional<double> asked_clearance_m = std::nullopt);

}  // namespace tsd::transport
