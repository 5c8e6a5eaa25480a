// BM_PathEngine/<map>/<engine>: the shortest-path step alone, funnel (what auto uses) against
// OMPL's PRM* and RRT* with a fixed 0.2 s budget and simplification, in the same eroded region.
// Counter length_m: the path length each finds (lower is better); time: what it costs.

#include <benchmark/benchmark.h>

#include <string>

#include "ompl_path.hpp"
#include "shortest_path.hpp"
#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/geometry/navmesh.hpp"
#include "tsd/planning/planner_config.hpp"

namespace {

using namespace tsd;

void engine(benchmark::State& state, const std::string& name, int which) {
  const auto map = geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
  const planning::PlannerConfig config;
  const geometry::ClearanceMap space(map.parts[0], config.clearance_m, config.arc_segments);
  double length = 0;
  unsigned seed = 1;
  for (auto _ : state) {
    std::optional<std::vector<Vec2>> path;
    if (which == 0) {
      const geometry::NavMesh mesh(
          space.components()[static_cast<std::size_t>(space.component_of(*map.start))]);
      path = planning::shortest_path(mesh, *map.start, *map.goal);
    } else {
      planning::OmplOptions o;
      o.planner = which == 1 ? planning::OmplPlanner::kPrmStar : planning::OmplPlanner::kRrtStar;
      o.time_s = 0.2;
      o.seed = seed++;
      path = planning::ompl_path(space, *map.start, *map.goal, o);
    }
    if (!path) {
      state.SkipWithError("no path found");
      return;
    }
    length += polyline_length(*path);
  }
  state.counters["length_m"] = length / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}

const int registered = [] {
  for (const char* map : {"corridor", "simple_polygon", "complex_polygon", "maze"}) {
    const char* names[] = {"funnel", "prmstar", "rrtstar"};
    for (int e = 0; e < 3; ++e) {
      auto* b = benchmark::RegisterBenchmark(
          (std::string("BM_PathEngine/") + map + "/" + names[e]).c_str(),
          [map, e](benchmark::State& s) { engine(s, map, e); });
      b->Unit(benchmark::kMillisecond);
      if (e > 0) b->Iterations(5);
    }
  }
  return 0;
}();

}  // namespace
