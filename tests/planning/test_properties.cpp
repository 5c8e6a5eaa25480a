// Property tests over seeded generated maps: every route keeps the contract, and auto's route
// is within 1.2 × the shortest path that keeps the clearance.

#include <gtest/gtest.h>

#include "graph.hpp"
#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/generators.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner.hpp"

using namespace tsd;
using namespace tsd::planning;

namespace {

/// Reference shortest path length with the clearance: a visibility graph over every vertex of
/// the eroded region (arcs at 4 chords per quadrant, a region at most 1.6 cm larger than the
/// exact one, so this length is a lower bound of the true one) plus start and goal.
/// O(V² log n): only for test-sized maps.
double reference_length(const geometry::PolygonData& poly, Vec2 start, Vec2 goal, double c) {
  const geometry::ClearanceMap fine(poly, c, 4);
  const int comp = fine.component_of(start);
  std::vector<Vec2> nodes{start, goal};
  const auto& region = fine.components()[static_cast<std::size_t>(comp)];
  for (std::size_t r = 0; r < region.ring_count(); ++r) {
    for (Vec2 p : region.ring(r)) nodes.push_back(p);
  }
  WeightedGraph g(nodes.size());
  const double slack = fine.tolerance() + 1e-6;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes.size(); ++j) {
      if (fine.inside(nodes[i]) && fine.wall_distance(nodes[i], nodes[j]) >= c - slack) {
        boost::add_edge(i, j, distance(nodes[i], nodes[j]), g);
      }
    }
  }
  const auto path = dijkstra_path(g, 0, 1);
  double len = 0;
  for (std::size_t k = 1; k < path.size(); ++k) len += distance(nodes[path[k - 1]], nodes[path[k]]);
  return len;
}

void check_route(const geometry::Map& map, const std::string& what, bool compare_to_reference) {
  PlannerConfig config;
  const PlanResult r = plan_route(map, config);
  ASSERT_TRUE(r.ok()) << what << ": " << r.message;
  const Route& route = r.route;
  const geometry::ClearanceMap cm(route.workspace, route.clearance_m);
  const auto line = route.polyline();
  for (std::size_t i = 1; i < line.size(); ++i) {
    EXPECT_GE(cm.wall_distance(line[i]), route.clearance_m - cm.tolerance() - 1e-9)
        << what << " sub-goal " << i;
    EXPECT_LE(distance(line[i - 1], line[i]), config.lmax_m + 1e-9) << what << " leg " << i;
    EXPECT_TRUE(cm.segment_clear(line[i - 1], line[i])) << what << " leg " << i;
  }
  EXPECT_EQ(route.subgoals.back(), *map.goal) << what;
  EXPECT_GE(route.length_m, distance(*map.start, *map.goal) - 1e-9) << what;
  if (compare_to_reference) {
    const double ref = reference_length(route.workspace, *map.start, *map.goal, route.clearance_m);
    EXPECT_LE(route.length_m, 1.2 * ref)
        << what << ": auto " << route.length_m << " m, shortest " << ref << " m";
  }
}

}  // namespace

TEST(Properties, RandomCorridors) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    check_route(geometry::make_random_corridor(seed, 6, 3.0),
                "corridor seed " + std::to_string(seed), true);
  }
}

TEST(Properties, SpiralsZigzagsAndPillaredRooms) {
  check_route(geometry::make_spiral(9, 4.0, 2.6), "spiral", true);
  check_route(geometry::make_zigzag(8, 6.0, 150.0, 3.0), "zigzag 150", true);
  check_route(geometry::make_zigzag(8, 6.0, 100.0, 3.0), "zigzag 100", true);
  check_route(geometry::make_pillared_room(24, 16, 1.0, 4.0), "pillars", true);
}

TEST(Properties, Mazes) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    geometry::MazeSpec spec;
    spec.rows = 6;
    spec.cols = 6;
    spec.seed = seed;
    check_route(geometry::make_maze(spec), "maze seed " + std::to_string(seed), true);
  }
  geometry::MazeSpec big;
  big.rows = 30;
  big.cols = 30;
  check_route(geometry::make_maze(big), "maze 30x30", false);
}
