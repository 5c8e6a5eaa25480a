#pragma once
// What a transport run needs from planning: whether a model suits the goals it will be shown,
// the route it pushes (with the default's fall-back from the paper's method to auto), and the
// re-planner its recovery uses. What tsdtransport calls, here so that tests reach it.

#include <optional>
#include <string>

#include "tsd/geometry/map.hpp"
#include "tsd/planning/planner.hpp"
#include "tsd/transport/transport.hpp"

namespace tsd::transport {

/// Throws Error(kUsage), naming --lookahead or --lmax, when a model trained in an SLE of side
/// `sle_m` would be shown goals farther than half that side: the moving goal `lookahead` ahead
/// when pursuing, else a sub-goal a leg (`lmax_m`) away. `model` names it in the message.
void check_model_reach(const std::string& model, double sle_m, const TransportConfig& config,
                       double lmax_m);

/// The route a run pushes and how it was planned.
struct RunRoute {
  planning::PlanResult plan;
  planning::PlannerConfig config;  ///< what planned it: method auto after a fall-back
  /// When the paper's method was left for auto: why it had no route (its message up to ';').
  std::optional<std::string> fell_back;
};
/// Plans `map` with `config`. With `paper_else_auto` (tsdtransport's default, no --method
/// given), a paper-method plan whose midpoint graph does not join start and goal is planned
/// again with auto, which is taken when it has a route. Errors as plan_route's, naming no file.
RunRoute plan_run_route(const geometry::Map& map, const planning::PlannerConfig& config,
                        const planning::Endpoints& ends, bool paper_else_auto);

/// Recovery's re-planner: from where the pallet is to `goal` with `config`, or, when the pallet
/// is too near a wall for that clearance, with the pallet's bare half-diagonal; none when
/// neither plans (the trial keeps its sub-goals). Holds its own copy of the map.
Replanner replanner(const geometry::Map& map, const planning::PlannerConfig& config, Vec2 goal);

}  // namespace tsd::transport
