// BM_GridImport/<map>: one read of a ROS map_server map (YAML, image, thresholds) and its
// vectorisation into the polygon tsd plans in (tsd::geometry::read_map_file); items = maps.
// BM_Plan/<grid map>: planning on the vectorised map. `site_100m` is generated here: a
// 2,000 × 2,000-cell grid (100 × 100 m at 5 cm) of rack blocks, pillars and specks, turned 2°.
// BM_Plan/zigzag_room/<n>: a 60 × 40 m room whose n-vertex walls zig-zag by up to 3 cm (a scan
// vectorised cell by cell, the hard case for GEOS's erosion).

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "tsd/core/atomic_file.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/geometry/occupancy_grid.hpp"
#include "tsd/planning/planner.hpp"

namespace {

using namespace tsd;
using namespace tsd::geometry;

PolygonData turned_box(double x0, double y0, double x1, double y1) {
  const double a = 2.0 * 3.14159265358979 / 180;
  auto t = [a](double x, double y) {
    return Vec2{std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y};
  };
  PolygonData p;
  p.outer = {t(x0, y0), t(x1, y0), t(x1, y1), t(x0, y1)};
  return p;
}

/// Writes the 100 m site's map.yaml and image to the temp folder; returns the YAML's path.
std::string write_site() {
  OccupancyGrid g;
  g.resolution_m = 0.05;
  g.origin = {{-6.0, -2.0}, 0.0};
  g.width = 2000;
  g.height = 2000;
  g.cells.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height),
                 kCellUnknown);
  fill_polygon(g, turned_box(-0.3, -0.3, 92.3, 92.3), kCellOccupied);
  fill_polygon(g, turned_box(0, 0, 92, 92), kCellFree);
  for (double x = 4; x + 2.4 < 90; x += 5.6) {
    for (double y = 6; y + 12 < 88; y += 15) {
      fill_polygon(g, turned_box(x, y, x + 2.4, y + 12), kCellOccupied);
      fill_polygon(g, turned_box(x + 0.1, y + 0.1, x + 2.3, y + 11.9), kCellUnknown);
    }
  }
  for (double x = 3; x < 90; x += 15)
    fill_polygon(g, turned_box(x, 2.8, x + 0.4, 3.2), kCellOccupied);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> c(0, 1999);
  for (int i = 0; i < 3000; ++i) {
    const int x = c(rng);
    const int y = c(rng);
    if (g.at(x, y) == kCellFree) g.at(x, y) = kCellOccupied;
  }
  const auto dir = std::filesystem::temp_directory_path() / "tsdbench_site";
  std::filesystem::create_directories(dir);
  const std::string yaml = (dir / "site_100m.yaml").string();
  write_files_atomic(
      occupancy_grid_files(g, yaml, "site_100m.pgm", Vec2{2.0, 1.5}, Vec2{85.0, 93.0}));
  return yaml;
}

/// The zig-zag room: n vertices, start (3, 3), goal (57, 37).
Map zigzag_room(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(0.0, 0.03);
  Map m;
  PolygonData room;
  const int per = n / 4;
  for (int side = 0; side < 4; ++side) {
    const double len = side % 2 == 0 ? 60 : 40;
    for (int i = 0; i < per; ++i) {
      const double t = static_cast<double>(i) / per;
      const double j = t * len > 0.1 && t * len < len - 0.1 ? jitter(rng) : 0.0;
      const Vec2 p = side == 0   ? Vec2{60 * t, j}
                     : side == 1 ? Vec2{60 - j, 40 * t}
                     : side == 2 ? Vec2{60 - 60 * t, 40 - j}
                                 : Vec2{j, 40 - 40 * t};
      room.outer.push_back(p);
    }
  }
  m.parts.push_back(std::move(room));
  m.start = Vec2{3, 3};
  m.goal = Vec2{57, 37};
  return m;
}

void import(benchmark::State& state, const std::string& yaml) {
  std::size_t vertices = 0;
  for (auto _ : state) {
    const Map m = read_map_file(yaml);
    vertices = 0;
    for (const auto& p : m.parts) vertices += p.vertex_count();
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["vertices"] = static_cast<double>(vertices);
}

/// The process's peak resident memory so far, MB (meaningful for one benchmark run alone).
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void plan(benchmark::State& state, const Map& map) {
  for (auto _ : state) {
    auto r = planning::plan_route(map, planning::PlannerConfig{});
    if (!r.ok()) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["peak_rss_mb"] = peak_rss_mb();
}

const bool registered = [] {
  const std::string warehouse = std::string(TSD_MAPS_DIR) + "/warehouse.yaml";
  const std::string site = write_site();
  benchmark::RegisterBenchmark("BM_GridImport/warehouse", [warehouse](benchmark::State& s) {
    import(s, warehouse);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_GridImport/site_100m", [site](benchmark::State& s) {
    import(s, site);
  })->Unit(benchmark::kMillisecond);
  for (const auto& [name, path] :
       {std::pair{"warehouse", warehouse}, std::pair{"site_100m", site}}) {
    const Map map = read_map_file(path);
    benchmark::RegisterBenchmark((std::string("BM_Plan/") + name).c_str(),
                                 [map](benchmark::State& s) { plan(s, map); })
        ->Unit(benchmark::kMillisecond);
  }
  for (int n : {20'000, 200'000}) {
    const Map map = zigzag_room(n);
    benchmark::RegisterBenchmark(("BM_Plan/zigzag_room/" + std::to_string(n)).c_str(),
                                 [map](benchmark::State& s) { plan(s, map); })
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
