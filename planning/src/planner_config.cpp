#include "tsd/planning/planner_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tsd/core/error.hpp"

namespace tsd::planning {

const char* method_name(Method m) { return m == Method::kPaper ? "paper" : "auto"; }

void PlannerConfig::validate() const {
  if (!std::isfinite(lmax_m) || lmax_m <= 0) {
    throw Error(ErrorKind::kUsage, "--lmax", fmt::format("must be a positive number of metres, got {}", lmax_m));
  }
  if (!std::isfinite(clearance_m) || clearance_m < 0) {
    throw Error(ErrorKind::kUsage, "--clearance",
                fmt::format("must be a non-negative number of metres, got {}", clearance_m));
  }
  if (arc_segments < 2 || arc_segments > 256) {
    throw Error(ErrorKind::kUsage, "arc_segments", fmt::format("must be in [2, 256], got {}", arc_segments));
  }
}

}  // namespace tsd::planning
