#include <gtest/gtest.h>

#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/navmesh.hpp"
#include "two_rooms.hpp"

using namespace tsd;
using namespace tsd::geometry;
using tsd::geometry::test::kDoor;
using tsd::geometry::test::kRooms;

TEST(Clearance, DistancesAndSegments) {
  const ClearanceMap cm(PolygonData{{{0, 0}, {20, 0}, {20, 3}, {0, 3}}, {}}, 0.8);
  EXPECT_NEAR(cm.wall_distance({5, 1.5}), 1.5, 1e-12);
  EXPECT_NEAR(cm.wall_distance({2, 1}, {10, 1}), 1.0, 1e-12);
  EXPECT_TRUE(cm.segment_clear({1, 1.5}, {19, 1.5}));
  EXPECT_FALSE(cm.segment_clear({1, 0.5}, {19, 0.5}));
  EXPECT_FALSE(cm.segment_clear({-1, 1.5}, {1, 1.5}));  // starts outside
  EXPECT_EQ(cm.components().size(), 1u);
}

TEST(Clearance, NarrowDoorSplitsTheFreeSpace) {
  EXPECT_EQ(ClearanceMap(kRooms, 0.8).components().size(), 1u);
  const ClearanceMap door(kDoor, 0.8);  // the door is 1.2 m: narrower than 1.6 m
  EXPECT_EQ(door.components().size(), 2u);
  EXPECT_NE(door.component_of({3, 3}), door.component_of({10, 3}));
  EXPECT_EQ(ClearanceMap(kDoor, 0.5).components().size(), 1u);  // 1.0 m fits a 1.2 m door
}

TEST(Clearance, MitredRegionIsInsideTheRoundOneAndKeepsTheClearance) {
  const PolygonData l{{{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 3}, {0, 3}}, {}};
  const ClearanceMap round(l, 0.8);
  const ClearanceMap mitre(l, 0.8, 16, CornerStyle::kMitre);
  EXPECT_LT(mitre.tolerance(), round.tolerance());
  EXPECT_LT(round.tolerance(), 0.015);
  ASSERT_EQ(mitre.components().size(), 1u);
  // Every vertex of the mitred region keeps the full clearance; the round one's within tolerance.
  for (Vec2 p : mitre.components()[0].outer) {
    EXPECT_GE(round.wall_distance(p), 0.8 - 1e-9);
    EXPECT_GE(round.component_of(p), 0);
  }
  for (Vec2 p : round.components()[0].outer)
    EXPECT_GE(round.wall_distance(p), 0.8 - round.tolerance() - 1e-9);
}

TEST(NavMesh, TrianglesCoverThePolygonAndNeighboursAreSymmetric) {
  const PolygonData room{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {4, 6}, {6, 6}, {6, 4}}}};
  const NavMesh mesh(room);
  double area = 0;
  const auto& v = mesh.vertices();
  for (std::size_t t = 0; t < mesh.triangles().size(); ++t) {
    const auto& tri = mesh.triangles()[t];
    const Vec2 a = v[static_cast<std::size_t>(tri.vertex[0])];
    const Vec2 b = v[static_cast<std::size_t>(tri.vertex[1])];
    const Vec2 c = v[static_cast<std::size_t>(tri.vertex[2])];
    EXPECT_GT(cross(b - a, c - a), 0);  // counter-clockwise
    area += 0.5 * cross(b - a, c - a);
    for (int n : tri.neighbor) {
      if (n < 0) continue;
      const auto& nt = mesh.triangles()[static_cast<std::size_t>(n)];
      EXPECT_NE(std::find(nt.neighbor.begin(), nt.neighbor.end(), static_cast<int>(t)),
                nt.neighbor.end());
    }
  }
  EXPECT_NEAR(area, 96.0, 1e-9);
  EXPECT_GE(mesh.locate({1, 1}), 0);
  EXPECT_EQ(mesh.locate({5, 5}), -1);   // in the hole
  EXPECT_EQ(mesh.locate({11, 5}), -1);  // outside
}
