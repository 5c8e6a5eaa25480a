#include <gtest/gtest.h>

#include <numbers>

#include "footprint_path.hpp"
#include "tsd/geometry/map_io.hpp"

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
    EXPECT_EQ((*again)[i].p.x, (*path)[i].p.x);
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
