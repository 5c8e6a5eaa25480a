// tsdbench: Google Benchmark over the hot paths (CONTRACTS.md names). BM_Plan/<map>: one
// tsd::planning::plan_route call with the default configuration; items = plans.

#include <benchmark/benchmark.h>

#include <string>

#include "tsd/geometry/generators.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner.hpp"

namespace {

void plan_map(benchmark::State& state, const tsd::geometry::Map& map,
              tsd::planning::Method method) {
  tsd::planning::PlannerConfig config;
  config.method = method;
  std::size_t vertices = 0;
  for (const auto& p : map.parts) vertices += p.vertex_count();
  for (auto _ : state) {
    auto r = tsd::planning::plan_route(map, config);
    if (!r.ok()) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["vertices"] = static_cast<double>(vertices);
}

tsd::geometry::Map maze_of(int side) {
  tsd::geometry::MazeSpec spec;
  spec.rows = side;
  spec.cols = side;
  spec.seed = 1;
  return tsd::geometry::make_maze(spec);
}

void register_all() {
  using tsd::planning::Method;
  for (const char* name : {"corridor", "simple_polygon", "complex_polygon", "maze", "maze_grid"}) {
    const auto map = tsd::geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
    benchmark::RegisterBenchmark((std::string("BM_Plan/") + name).c_str(),
                                 [map](benchmark::State& s) { plan_map(s, map, Method::kAuto); })
        ->Unit(benchmark::kMillisecond);
  }
  for (const char* name : {"corridor", "simple_polygon", "complex_polygon", "maze"}) {
    const auto map = tsd::geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
    benchmark::RegisterBenchmark((std::string("BM_Plan/") + name + "/paper").c_str(),
                                 [map](benchmark::State& s) { plan_map(s, map, Method::kPaper); })
        ->Unit(benchmark::kMillisecond);
  }
  // --method footprint: SE(2) where the disc does not fit (doors, l_corridor), and on maps where
  // the disc fits, its cost beside auto's.
  for (const char* name : {"doors", "l_corridor", "maze", "complex_polygon"}) {
    const auto map = tsd::geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
    benchmark::RegisterBenchmark(
        (std::string("BM_Plan/") + name + "/footprint").c_str(),
        [map](benchmark::State& s) { plan_map(s, map, Method::kFootprint); })
        ->Unit(benchmark::kMillisecond);
  }
  // Generated mazes for the growth rate (35×35 ≈ 4,900 vertices): vertices grow with side²,
  // cost should grow close to n log n.
  for (int side : {10, 20, 35, 50}) {
    const auto map = maze_of(side);
    benchmark::RegisterBenchmark(
        ("BM_Plan/maze_generated_" + std::to_string(side) + "x" + std::to_string(side)).c_str(),
        [map](benchmark::State& s) { plan_map(s, map, Method::kAuto); })
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
