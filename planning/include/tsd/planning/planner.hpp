#pragma once

#include <optional>

#include "tsd/geometry/map.hpp"
#include "tsd/planning/planner_config.hpp"
#include "tsd/planning/route.hpp"

namespace tsd::planning {

/// Start and goal given on the command line, overriding the map's points.
struct Endpoints {
  std::optional<Vec2> start;
  std::optional<Vec2> goal;
};

/// Plans the sub-goal route of `map` (the map's start and goal unless `overrides` gives them).
/// Throws Error: kUsage for a bad config, a missing start/goal or a flag point off the map;
/// kInvalidData for a map point off the map. Returns !ok with a message naming the place when
/// no route keeps the clearance (start too near a wall, a passage too narrow, disconnected parts,
/// or, for the paper method, a midpoint graph that does not reach). Deterministic.
PlanResult plan_route(const geometry::Map& map, const PlannerConfig& config,
                      const Endpoints& overrides = {});

}  // namespace tsd::planning
