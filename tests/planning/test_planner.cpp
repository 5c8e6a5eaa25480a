#include <gtest/gtest.h>

#include <fmt/format.h>

#include "tsd/core/sha256.hpp"

#include <cmath>

#include "route_steps.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner.hpp"

using namespace tsd;
using namespace tsd::planning;

namespace {

geometry::Map shipped(const std::string& name) {
  return geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
}

PlannerConfig with(Method m, double lmax = 4.0) {
  PlannerConfig c;
  c.method = m;
  c.lmax_m = lmax;
  return c;
}

/// The route contract: legs ≤ lmax, every leg clear, last sub-goal = goal.
void expect_valid(const geometry::Map& map, const Route& r) {
  ASSERT_FALSE(r.subgoals.empty());
  EXPECT_EQ(r.subgoals.back(), r.goal);
  const geometry::ClearanceMap cm(r.workspace, r.clearance_m);
  const auto line = r.polyline();
  for (std::size_t i = 1; i < line.size(); ++i) {
    EXPECT_LE(distance(line[i - 1], line[i]), r.lmax_m + 1e-9) << "leg " << i;
    EXPECT_TRUE(cm.segment_clear(line[i - 1], line[i])) << "leg " << i;
  }
  EXPECT_GE(r.length_m, distance(*map.start, *map.goal) - 1e-9);
}

}  // namespace

TEST(Planner, AutoPlansEveryShippedMap) {
  for (const char* name :
       {"corridor", "simple_polygon", "complex_polygon", "maze", "sle6", "sle8", "sle12"}) {
    for (double lmax : {2.0, 4.0, 6.0}) {
      const auto map = shipped(name);
      const PlanResult r = plan_route(map, with(Method::kAuto, lmax));
      ASSERT_TRUE(r.ok()) << name << ": " << r.message;
      expect_valid(map, r.route);
    }
  }
}

TEST(Planner, PaperPlansTheMapsItsMidpointGraphConnects) {
  for (const char* name : {"corridor", "simple_polygon", "complex_polygon", "maze", "sle12"}) {
    const auto map = shipped(name);
    const PlanResult paper = plan_route(map, with(Method::kPaper));
    ASSERT_TRUE(paper.ok()) << name << ": " << paper.message;
    expect_valid(map, paper.route);
    // auto must not be worse than the paper where the paper's method works.
    const PlanResult best = plan_route(map, with(Method::kAuto));
    EXPECT_LE(best.route.length_m, paper.route.length_m + 1e-9) << name;
  }
}

TEST(Planner, PaperSplitsLegsWithAlgorithm3) {
  // A straight 20 m corridor at L_max 6: sub-goals at 6, 12, 18 m, then the goal.
  const geometry::Map map = geometry::parse_map_wkt(
      "GEOMETRYCOLLECTION(POLYGON((0 0, 22 0, 22 3, 0 3, 0 0)), POINT(1 1.5), POINT(21 1.5))", "t");
  const PlanResult r = plan_route(map, with(Method::kPaper, 6.0));
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.route.subgoals.size(), 4u);
  EXPECT_NEAR(r.route.subgoals[0].x, 7.0, 1e-9);
  EXPECT_NEAR(r.route.subgoals[2].x, 19.0, 1e-9);
  EXPECT_EQ(r.route.subgoals[3], (Vec2{21, 1.5}));
}

// Regression: on a thick-walled grid maze the paper's midpoints sit at doorways beside wall ends,
// successive midpoints do not see each other, and --method paper has no route (maps/README.md).
TEST(Planner, PaperMethodReportsTheGapOnTheGridMaze) {
  const PlanResult r = plan_route(shipped("maze_grid"), with(Method::kPaper));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.failure, PlanFailure::kMidpointGraphDisconnected);
  EXPECT_EQ(plan_failure_name(r.failure), "midpoint_graph_disconnected");
  EXPECT_NE(r.message.find("midpoint graph does not connect"), std::string::npos) << r.message;
  EXPECT_EQ(r.error_line().rfind("no feasible route: the paper's midpoint graph", 0), 0u);
}

// Golden digests of maps/maze.wkt's routes (every sub-goal, in hex floats) pin the planner
// across versions (CGAL, GEOS, Boost.Graph, or a change of ours that moves any sub-goal by one
// bit fails here). Printed by this test on Debian 12; when a change is meant, pin the new
// digests and say why in its commit.
TEST(Planner, GoldenRouteDigestsOnTheMaze) {
  const auto map = shipped("maze");
  for (const auto& [method, digest] :
       {std::pair{Method::kAuto,
                  "b1e97fbc87b1c1147cdf461bc264caf66ef59e9787e0a815cacf186e8dc32cb7"},
        std::pair{Method::kPaper,
                  "b82986b548e1cf0be6dc43f7cfa35457a4c9e702a1a1b5630ceb660e3fe9f713"}}) {
    const PlanResult r = plan_route(map, with(method));
    ASSERT_TRUE(r.ok()) << r.message;
    std::string trace;
    for (const Vec2 p : r.route.subgoals) trace += fmt::format("{:a} {:a}\n", p.x, p.y);
    EXPECT_EQ(sha256_hex(trace), digest) << method_name(method) << ":\n" << trace;
  }
}

TEST(Planner, IsDeterministic) {
  const auto map = shipped("maze");
  const PlanResult a = plan_route(map, with(Method::kAuto));
  const PlanResult b = plan_route(map, with(Method::kAuto));
  EXPECT_EQ(a.route.subgoals, b.route.subgoals);
}

TEST(Planner, NarrowPassageIsNamedWithItsPlace) {
  // Two rooms joined by a 1.2 m door at x 6..7, y 2.4..3.6.
  const geometry::Map map = geometry::parse_map_wkt(
      "GEOMETRYCOLLECTION(POLYGON((0 0, 6 0, 6 2.4, 7 2.4, 7 0, 13 0, 13 6, 7 6, 7 3.6, 6 3.6, 6 "
      "6, 0 6, 0 0)),"
      " POINT(3 3), POINT(10 3))",
      "t");
  const PlanResult r = plan_route(map, with(Method::kAuto));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure, PlanFailure::kNarrowPassage);
  EXPECT_EQ(r.message.rfind("passage of 1.20 m near (6.", 0), 0u) << r.message;
  EXPECT_NE(r.message.find("narrower than the 1.64 m"), std::string::npos) << r.message;
}

TEST(Planner, StartTooNearAWallOrInAnotherPartIsNoRoute) {
  const geometry::Map near = geometry::parse_map_wkt(
      "GEOMETRYCOLLECTION(POLYGON((0 0, 10 0, 10 4, 0 4, 0 0)), POINT(0.3 2), POINT(8 2))", "t");
  const PlanResult r = plan_route(near, with(Method::kAuto));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure, PlanFailure::kStartNearWall);
  EXPECT_NE(r.message.find("start (0.30 2.00) is 0.30 m from the nearest wall"), std::string::npos)
      << r.message;
  const PlanResult g = plan_route(near, with(Method::kAuto), Endpoints{Vec2{2, 2}, Vec2{9.8, 2}});
  EXPECT_EQ(g.failure, PlanFailure::kGoalNearWall);

  const geometry::Map parts = geometry::parse_map_wkt(
      "MULTIPOLYGON(((0 0, 5 0, 5 5, 0 5, 0 0)), ((10 0, 15 0, 15 5, 10 5, 10 0)))", "t");
  const PlanResult p =
      plan_route(parts, with(Method::kAuto), Endpoints{Vec2{2.5, 2.5}, Vec2{12.5, 2.5}});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.failure, PlanFailure::kDifferentParts);
  EXPECT_NE(p.message.find("different parts"), std::string::npos) << p.message;
}

TEST(Planner, BadEndpointsAndConfigThrow) {
  const geometry::Map room = geometry::parse_map_wkt(
      "GEOMETRYCOLLECTION(POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 6 4, 6 6, 4 6, 4 4)), "
      "POINT(5 5), POINT(8 8))",
      "t");
  try {
    plan_route(room, with(Method::kAuto));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidData);
    EXPECT_NE(std::string(e.what()).find("inside hole 1"), std::string::npos) << e.what();
  }
  try {
    plan_route(room, with(Method::kAuto), Endpoints{Vec2{20, 20}, std::nullopt});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
  }
  geometry::Map no_points = room;
  no_points.start.reset();
  no_points.goal.reset();
  EXPECT_THROW(plan_route(no_points, with(Method::kAuto)), Error);
  EXPECT_THROW(plan_route(room, with(Method::kAuto, 0.0), Endpoints{Vec2{1, 1}, Vec2{8, 8}}),
               Error);
  EXPECT_THROW(plan_route(room, with(Method::kAuto, -1.0), Endpoints{Vec2{1, 1}, Vec2{8, 8}}),
               Error);
}

TEST(Planner, WarehouseGridRouteTurnsOnlyWhereItTurns) {
  // maps/warehouse.yaml: a 2°-turned SLAM-like grid, so every wall is a pixel staircase.
  const geometry::Map map = geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/warehouse.yaml");
  const PlanResult r = plan_route(map, PlannerConfig{});
  ASSERT_TRUE(r.ok()) << r.message;
  expect_valid(map, r.route);
  const auto line = r.route.polyline();
  int turns = 0;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const Vec2 a = line[i] - line[i - 1];
    const Vec2 b = line[i + 1] - line[i];
    if (std::abs(std::atan2(cross(a, b), dot(a, b))) > 10.0 * 3.14159265358979 / 180) ++turns;
    EXPECT_GE(std::sqrt(dot(a, a)), 0.6)
        << "sub-goal " << i << " is within 2 ε_success of the last";
  }
  const double legs = std::ceil(r.route.length_m / PlannerConfig{}.lmax_m);
  EXPECT_LE(static_cast<double>(r.route.subgoals.size()), 1.5 * legs + turns)
      << r.route.subgoals.size() << " sub-goals, " << turns << " turns, " << r.route.length_m
      << " m";
  EXPECT_LE(turns, 6);  // out of the bay, into the aisle, the cross aisle, the west aisle
}

TEST(Planner, TurnsWithinTwoSuccessRadiiMergeWhereTheClearanceAllows) {
  const geometry::Map room =
      geometry::parse_map_wkt("POLYGON((-5 -5, 15 -5, 15 5, -5 5, -5 -5))", "room");
  const geometry::ClearanceMap clear(room.parts[0], 0.82);
  std::vector<Vec2> w{{0, 0}, {5, 0}, {5.3, 0.1}, {5.5, 0.3}, {10, 0}, {10.2, 0}};
  merge_close_waypoints(w, clear, 0.6);
  // (5.3, 0.1) and (5.5, 0.3) are within 0.6 m of (5, 0), (10, 0) of the goal, which stays.
  EXPECT_EQ(w, (std::vector<Vec2>{{0, 0}, {5, 0}, {10.2, 0}}));
  // A shortcut that would leave the clearance keeps the turn: (0, 3.9) to (0.3, 0) crosses the
  // hole.
  std::vector<Vec2> blocked{{0, 0}, {0, 3.9}, {0.3, 3.9}, {0.3, 0}};
  const geometry::Map notch = geometry::parse_map_wkt(
      "POLYGON((-2 -2, 2.5 -2, 2.5 5.5, -2 5.5, -2 -2), (-0.5 1, 0.8 1, 0.8 3, -0.5 3, -0.5 1))",
      "notch");
  const geometry::ClearanceMap around(notch.parts[0], 0.3);
  merge_close_waypoints(blocked, around, 0.6);
  EXPECT_EQ(blocked.size(), 4u);
}
