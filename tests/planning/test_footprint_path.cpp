#include <gtest/gtest.h>

#include <numbers>

#include "footprint_path.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner.hpp"

using namespace tsd;
using namespace tsd::planning;

namespace {

geometry::Map map(const char* name) {
  return geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
}

// Every motion of `path` free, from `start` to `goal`.
void expect_free_path(const geometry::FootprintSpace& space, const std::vector<Pose>& path,
                      const Pose& start, const Pose& goal) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_NEAR(distance(path.front().p, start.p), 0.0, 1e-9);
  EXPECT_NEAR(distance(path.back().p, goal.p), 0.0, 1e-9);
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_TRUE(space.motion_free(path[i - 1], path[i])) << "motion " << i;
  }
}

}  // namespace

TEST(FootprintPath, ThroughBothDoorsLengthwise) {
  const geometry::Map m = map("doors");
  const geometry::FootprintSpace space(m.parts[0], 1.2, 0.8, 0.05);
  const Pose start{*m.start, std::numbers::pi / 2};  // across the doors' axis at the start
  const Pose goal{*m.goal, 0.0};
  const auto path = footprint_path(space, geometry::bounding_box(m), start, goal,
                                   {*m.start, *m.goal}, FootprintSearch{});
  ASSERT_TRUE(path.has_value());
  expect_free_path(space, *path, start, goal);
  // The same seed, the same poses.
  const auto again = footprint_path(space, geometry::bounding_box(m), start, goal,
                                    {*m.start, *m.goal}, FootprintSearch{});
  ASSERT_TRUE(again.has_value());
  ASSERT_EQ(again->size(), path->size());
  for (std::size_t i = 0; i < path->size(); ++i) {
    EXPECT_EQ((*again)[i].p, (*path)[i].p);
    EXPECT_EQ((*again)[i].theta, (*path)[i].theta);
  }
}

TEST(FootprintPath, RoundTheCornerOfTheNarrowL) {
  const geometry::Map m = map("l_corridor");
  const geometry::FootprintSpace space(m.parts[0], 1.2, 0.8, 0.05);
  const Pose start{*m.start, std::numbers::pi};
  const Pose goal{*m.goal, std::numbers::pi / 2};
  const auto path = footprint_path(space, geometry::bounding_box(m), start, goal,
                                   {*m.start, {0.65, 0.65}, *m.goal}, FootprintSearch{});
  ASSERT_TRUE(path.has_value());
  expect_free_path(space, *path, start, goal);
}

TEST(FootprintPath, NoneWhenThePalletIsTooWideForTheDoor) {
  const geometry::Map m = map("doors");
  // 0.8 + 2 × 0.11 m: wider than the 1.0 m door, whatever the heading.
  const geometry::FootprintSpace space(m.parts[0], 1.2, 0.8, 0.11);
  FootprintSearch search;
  search.iterations = 2000;
  EXPECT_FALSE(footprint_path(space, geometry::bounding_box(m), {*m.start, 0.0}, {*m.goal, 0.0},
                              {*m.start, *m.goal}, search)
                   .has_value());
}

namespace {

// An independent check of a rectangle in a polygon (not FootprintSpace's GEOS): every corner
// inside the outer ring (even-odd) and no wall segment crossing or touching a side.
double cross(Vec2 o, Vec2 a, Vec2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) &&
         ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0) && std::min(a.x, b.x) <= std::max(c.x, d.x) &&
         std::min(c.x, d.x) <= std::max(a.x, b.x) && std::min(a.y, b.y) <= std::max(c.y, d.y) &&
         std::min(c.y, d.y) <= std::max(a.y, b.y);
}
bool inside(const Ring& ring, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    if ((ring[i].y > p.y) != (ring[j].y > p.y) &&
        p.x < (ring[j].x - ring[i].x) * (p.y - ring[i].y) / (ring[j].y - ring[i].y) + ring[i].x) {
      in = !in;
    }
  }
  return in;
}
bool rectangle_inside(const Ring& ring, const Pose& pose, double hl, double hw) {
  const Vec2 f = heading(pose.theta);
  const Vec2 l{-f.y, f.x};
  const Vec2 c[4] = {pose.p - hl * f - hw * l, pose.p + hl * f - hw * l, pose.p + hl * f + hw * l,
                     pose.p - hl * f + hw * l};
  for (int k = 0; k < 4; ++k) {
    if (!inside(ring, c[k])) return false;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      if (segments_meet(c[k], c[(k + 1) % 4], ring[i], ring[(i + 1) % ring.size()])) return false;
    }
  }
  return true;
}

PlannerConfig footprint_config() {
  PlannerConfig c;
  c.method = Method::kFootprint;
  return c;
}

/// The route's sub-goals with a heading, each checked to lie within `radius_m` of `door`.
std::size_t headed_within(const Route& route, Vec2 door, double radius_m) {
  std::size_t headed = 0;
  for (std::size_t i = 0; i < route.subgoals.size(); ++i) {
    if (!std::isfinite(route.subgoal_headings[i])) continue;
    ++headed;
    EXPECT_LT(distance(route.subgoals[i], door), radius_m) << "sub-goal " << i;
  }
  return headed;
}

}  // namespace

TEST(FootprintRoute, ThroughTheDoorsEveryPoseKeepsTheRectangleInside) {
  const geometry::Map m = map("doors");
  const PlanResult r = plan_route(m, footprint_config());
  ASSERT_TRUE(r.ok()) << r.message;
  const Route& route = r.route;
  EXPECT_EQ(route.method, Method::kFootprint);
  ASSERT_EQ(route.subgoal_headings.size(), route.subgoals.size());
  EXPECT_EQ(route.subgoals.back(), *m.goal);
  ASSERT_GE(route.footprint_path.size(), 2u);
  EXPECT_EQ(route.footprint_path.front().p, *m.start);
  EXPECT_EQ(route.footprint_path.back().p, *m.goal);
  const double hl = 0.5 * route.footprint_length_m + route.footprint_margin_m;
  const double hw = 0.5 * route.footprint_width_m + route.footprint_margin_m;
  EXPECT_DOUBLE_EQ(hw, 0.45);
  // The check itself: a rectangle wider than the 1.0 m door does not fit in it.
  EXPECT_TRUE(rectangle_inside(m.parts[0].outer, {{16.3, 4.0}, 0.0}, hl, 0.49));
  EXPECT_FALSE(rectangle_inside(m.parts[0].outer, {{16.3, 4.0}, 0.0}, hl, 0.51));
  for (std::size_t i = 0; i < route.footprint_path.size(); ++i) {
    EXPECT_TRUE(rectangle_inside(m.parts[0].outer, route.footprint_path[i], hl, hw))
        << "pose " << i;
    if (i > 0) {
      EXPECT_LE(distance(route.footprint_path[i - 1].p, route.footprint_path[i].p),
                kFootprintPathStep + 1e-9);
    }
  }
  // Sub-goals with a heading: the rectangle at it fits; without one (where the disc fits, in
  // the rooms), at every heading; and the doors' stretches have headings.
  std::size_t headed = 0;
  for (std::size_t i = 0; i < route.subgoals.size(); ++i) {
    const double h = route.subgoal_headings[i];
    headed += std::isfinite(h) ? 1 : 0;
    for (int k = 0; k < (std::isfinite(h) ? 1 : 16); ++k) {
      const double at = std::isfinite(h) ? h : k * std::numbers::pi / 16;
      EXPECT_TRUE(rectangle_inside(m.parts[0].outer, {route.subgoals[i], at}, hl, hw))
          << "sub-goal " << i << " at " << at;
    }
    const bool in_a_door =
        std::abs(route.subgoals[i].x - 8.1) < 1.0 || std::abs(route.subgoals[i].x - 16.3) < 1.0;
    if (in_a_door) {
      EXPECT_TRUE(std::isfinite(h)) << "sub-goal " << i;
    }
  }
  // Only the doors' stretches were searched in SE(2): the rooms keep auto's route.
  EXPECT_GE(headed, 2u);
  EXPECT_LT(headed, route.subgoals.size());
  for (std::size_t i = 1; i < route.polyline().size(); ++i) {
    EXPECT_LE(distance(route.polyline()[i - 1], route.polyline()[i]), 4.0 + 1e-9);
  }
  // Deterministic: the same poses again.
  const PlanResult again = plan_route(m, footprint_config());
  ASSERT_TRUE(again.ok());
  ASSERT_EQ(again.route.footprint_path.size(), route.footprint_path.size());
  for (std::size_t i = 0; i < route.footprint_path.size(); ++i) {
    EXPECT_EQ(again.route.footprint_path[i].p, route.footprint_path[i].p);
    EXPECT_EQ(again.route.footprint_path[i].theta, route.footprint_path[i].theta);
  }
}

TEST(FootprintRoute, TheDiscRouteWhereItFits) {
  const geometry::Map m = map("maze");
  PlannerConfig automatic;
  const PlanResult disc = plan_route(m, automatic);
  const PlanResult fp = plan_route(m, footprint_config());
  ASSERT_TRUE(disc.ok() && fp.ok());
  EXPECT_EQ(fp.route.method, Method::kFootprint);
  EXPECT_EQ(fp.route.subgoals, disc.route.subgoals);
  EXPECT_TRUE(fp.route.subgoal_headings.empty());
  EXPECT_TRUE(fp.route.footprint_path.empty());
}

TEST(FootprintRoute, APassageNarrowerThanThePalletIsRefusedByName) {
  // The doors map with its 1.0 m door narrowed to 0.85 m: less than 0.8 m + 2 × (0.05 + 0.01) m.
  geometry::Map m = map("doors");
  for (Vec2& v : m.parts[0].outer) {
    if (v.x > 16 && v.x < 16.5 && v.y == 3.5) v.y = 3.575;
    if (v.x > 16 && v.x < 16.5 && v.y == 4.5) v.y = 4.425;
  }
  const PlanResult r = plan_route(m, footprint_config());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure, PlanFailure::kNarrowPassage);
  EXPECT_NE(r.message.find("passage of 0.85 m near (16.30 4.00) is narrower than the 0.92 m"),
            std::string::npos)
      << r.message;
}

// The generated warehouse's office has a 1.1 m door: the disc (1.64 m) is refused there; the
// footprint route searches SE(2) only at that door. The guide (a thinner disc's shortest path)
// passes every rack corner at 0.46 m, where the disc does not fit on the guide itself but does
// a little off it: those corners are not narrow.
TEST(FootprintRoute, InTheWarehouseOnlyTheOfficeDoorIsSearchedInSe2) {
  const geometry::Map m = geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/warehouse.yaml");
  const Endpoints to_office{std::nullopt, Vec2{27, 45}};
  const PlanResult disc = plan_route(m, PlannerConfig{}, to_office);
  ASSERT_FALSE(disc.ok());
  EXPECT_NE(disc.message.find("passage of 1.10 m near (26.25 43.05)"), std::string::npos)
      << disc.message;
  const PlanResult r = plan_route(m, footprint_config(), to_office);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GE(headed_within(r.route, Vec2{26.25, 43.05}, 4.0), 2u);
}

// Two 6 × 6 m rooms, a 0.2 m wall between them with a 1.0 m door 0.5–1.5 m from the floor; the
// start in the first room's far corner, the goal in the second room's.
static geometry::Map beside_a_corner() {
  return geometry::parse_map_wkt(
      "GEOMETRYCOLLECTION(POLYGON((0 0, 6 0, 6 0.5, 6.2 0.5, 6.2 0, 12.2 0, 12.2 6, 6.2 6, "
      "6.2 1.5, 6 1.5, 6 6, 0 6, 0 0)), POINT(1.5 4.5), POINT(10.7 4.5))",
      "beside_a_corner");
}

// A door beside the rooms' corners (0.5 m from the floor): only its stretch is searched in
// SE(2); the rooms keep auto's route (no headings there), the whole route does not fall back.
TEST(FootprintRoute, ADoorBesideACornerIsSearchedInSe2Alone) {
  const geometry::Map m = beside_a_corner();
  const PlanResult r = plan_route(m, footprint_config());
  ASSERT_TRUE(r.ok()) << r.message;
  const std::size_t headed = headed_within(r.route, Vec2{6.1, 1.0}, 3.0);
  EXPECT_GE(headed, 1u);
  EXPECT_LT(headed, r.route.subgoals.size());
}

// Through a door the pallet is pushed straight, square to the door and in its middle, for its
// length either side of where the guide passes nearest the door's walls (here its near jamb: the
// wall is 0.2 m deep), so that a straight push lines it up, though the route comes from a corner
// of the room.
TEST(FootprintRoute, ThePalletCrossesADoorSquareAndInItsMiddle) {
  const geometry::Map m = beside_a_corner();
  const PlanResult r = plan_route(m, footprint_config());
  ASSERT_TRUE(r.ok()) << r.message;
  std::size_t near = 0;
  for (const Pose& p : r.route.footprint_path) {
    if (std::abs(p.p.x - 6.1) > 0.8) continue;
    ++near;
    EXPECT_NEAR(p.p.y, 1.0, 0.02) << p.p.x;
    EXPECT_LT(std::abs(wrap_angle(2 * p.theta) / 2), 0.015) << p.p.x;
  }
  EXPECT_GE(near, 15u);  // poses 0.1 m apart
}

TEST(FootprintRoute, ThirtySeedsEachPlanBothMapsWithinTheirChecks) {
  // The route's own check (an internal error if it fails) runs on every plan: no seed trips it.
  for (const char* name : {"doors", "l_corridor"}) {
    const geometry::Map m = map(name);
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      PlannerConfig c = footprint_config();
      c.seed = seed;
      const PlanResult r = plan_route(m, c);
      EXPECT_TRUE(r.ok()) << name << " seed " << seed << ": " << r.message;
    }
  }
}
