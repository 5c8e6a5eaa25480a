#include <gtest/gtest.h>

#include "shortest_path.hpp"

using namespace tsd;
using namespace tsd::planning;

// Hand-worked: in the L corridor the taut path from (1 1) to (8.5 9) bends once, at the inner
// corner (7 3).
TEST(ShortestPath, LCorridorBendsAtTheInnerCorner) {
  const geometry::NavMesh mesh(
      geometry::PolygonData{{{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 3}, {0, 3}}, {}});
  const auto path = shortest_path(mesh, {1, 1}, {8.5, 9});
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(*path, (std::vector<Vec2>{{1, 1}, {7, 3}, {8.5, 9}}));
}

TEST(ShortestPath, StraightWhenVisibleAndAroundAHole) {
  const geometry::PolygonData room{{{0, 0}, {10, 0}, {10, 10}, {0, 10}},
                                   {{{4, 2}, {4, 8}, {6, 8}, {6, 2}}}};
  const geometry::NavMesh mesh(room);
  const auto direct = shortest_path(mesh, {1, 1}, {9, 1});
  ASSERT_TRUE(direct.has_value());
  EXPECT_EQ(direct->size(), 2u);
  // From (1 5) to (9 5) the pillar forces two corners, (4 8)(6 8) or (4 2)(6 2): 2·√(9+9) + 2.
  const auto around = shortest_path(mesh, {1, 5}, {9, 5});
  ASSERT_TRUE(around.has_value());
  EXPECT_NEAR(polyline_length(*around), 2 * std::sqrt(18.0) + 2, 1e-9);
  EXPECT_FALSE(shortest_path(mesh, {5, 5}, {9, 5}).has_value());  // starts inside the pillar
}

TEST(Funnel, StraightPortalsGiveAStraightLine) {
  const std::vector<std::pair<Vec2, Vec2>> portals{
      {{0, 0}, {0, 0}}, {{1, 1}, {1, -1}}, {{2, 1}, {2, -1}}, {{3, 0}, {3, 0}}};
  EXPECT_EQ(funnel(portals), (std::vector<Vec2>{{0, 0}, {3, 0}}));
}
