// Fuzz target: a WKT map, read as tsdplan reads it (with its units check), then planned by auto
// and by the paper's method when it has a start and a goal.

#include <string>

#include "fuzz_input.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/geometry/units_check.hpp"
#include "tsd/planning/planner.hpp"

namespace {

void run(const std::vector<std::string>& parts) {
  const tsd::geometry::Map map = tsd::geometry::parse_map_wkt(parts[0], "fuzz.wkt");
  (void)tsd::geometry::units_warning(map);
  if (!map.start || !map.goal) return;
  for (const auto method : {tsd::planning::Method::kAuto, tsd::planning::Method::kPaper}) {
    tsd::planning::PlannerConfig config;
    config.method = method;
    (void)tsd::planning::plan_route(map, config);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tsd::fuzz::expect_answer(run, tsd::fuzz::split_parts(data, size, 1));
  return 0;
}
