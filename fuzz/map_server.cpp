// Fuzz target: a ROS map_server map (map.yaml, then its image), read and traced as tsdplan
// reads it, then planned when it has a start and a goal. (The units check tsdplan also runs on
// every map is fuzzed by wkt_plan, with any polygons; here it would halve the rate.)

#include <string>

#include "fuzz_input.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner.hpp"

namespace {

void run(const std::vector<std::string>& parts) {
  // The YAML names its image; the corpus's say "map.pgm" (the bytes may be of any format).
  const std::string yaml = tsd::fuzz::scratch_file("map.yaml", parts[0]);
  tsd::fuzz::scratch_file("map.pgm", parts[1]);
  const tsd::geometry::Map map = tsd::geometry::read_map_file(yaml);
  if (!map.start || !map.goal) return;
  (void)tsd::planning::plan_route(map, tsd::planning::PlannerConfig{});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tsd::fuzz::expect_answer(run, tsd::fuzz::split_parts(data, size, 2));
  return 0;
}
