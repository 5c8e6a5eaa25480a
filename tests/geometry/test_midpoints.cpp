#include <gtest/gtest.h>

#include "tsd/geometry/midpoints.hpp"

using namespace tsd;
using namespace tsd::geometry;

namespace {
std::vector<Vec2> points(const std::vector<Midpoint>& ms) {
  std::vector<Vec2> out;
  for (const auto& m : ms) out.push_back(m.p);
  return out;
}
}  // namespace

// Hand-worked: the L's only inner vertex (7 3) is nearest to the outer corner (10 0) (√18 m;
// every other outer vertex is ≥ 7 m away), so the midpoint is the turn's centre (8.5 1.5).
TEST(Midpoints, LCorridor) {
  const Workspace ws(PolygonData{{{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 3}, {0, 3}}, {}});
  EXPECT_EQ(points(generate_midpoints(ws)), (std::vector<Vec2>{{8.5, 1.5}}));
}

// Hand-worked: a U of 3 m corridors. Inner (6 3) pairs with (9 0), inner (3 3) with (0 0).
TEST(Midpoints, UCorridor) {
  const Workspace ws(
      PolygonData{{{0, 0}, {9, 0}, {9, 9}, {6, 9}, {6, 3}, {3, 3}, {3, 9}, {0, 9}}, {}});
  EXPECT_EQ(points(generate_midpoints(ws)), (std::vector<Vec2>{{7.5, 1.5}, {1.5, 1.5}}));
}

// Hand-worked: a square spiral of 2 m corridors, centreline (1 1)→(11 1)→(11 11)→(1 11)→(1 5)→(7
// 5). Inner vertices H(2 6), I(2 10), J(10 10), K(10 2) pair with E(0 4), D(0 12), C(12 12) and
// B(12 0): the midpoints are the four turn centres. K is √8 from both B and F(8 4): the tie goes to
// the lower outer index (B).
TEST(Midpoints, SquareSpiral) {
  const Workspace ws(PolygonData{{{0, 0},
                                  {12, 0},
                                  {12, 12},
                                  {0, 12},
                                  {0, 4},
                                  {8, 4},
                                  {8, 6},
                                  {2, 6},
                                  {2, 10},
                                  {10, 10},
                                  {10, 2},
                                  {0, 2}},
                                 {}});
  const auto mids = generate_midpoints(ws);
  EXPECT_EQ(points(mids), (std::vector<Vec2>{{1, 5}, {1, 11}, {11, 11}, {11, 1}}));
}

TEST(Midpoints, FilterTakesTheNearestAdmissiblePartner) {
  // Inner (0 0); outer (1 0) is nearest but rejected, so (0 3) is taken.
  const auto mids =
      generate_midpoints({{0, 0}}, {{1, 0}, {0, 3}, {5, 5}}, [](Vec2 m) { return m.y > 0; });
  ASSERT_EQ(mids.size(), 1u);
  EXPECT_EQ(mids[0].p, (Vec2{0, 1.5}));
  EXPECT_EQ(mids[0].outer, 1u);
  // Nothing admissible: no midpoint.
  EXPECT_TRUE(generate_midpoints({{0, 0}}, {{1, 0}}, [](Vec2) { return false; }).empty());
}

TEST(Midpoints, EmptyListsGiveNothing) {
  EXPECT_TRUE(generate_midpoints({}, {{1, 1}}).empty());
  EXPECT_TRUE(generate_midpoints({{1, 1}}, {}).empty());
}
