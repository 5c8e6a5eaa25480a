#include <gtest/gtest.h>

#include "tsd/geometry/map_io.hpp"
#include "tsd/geometry/workspace.hpp"

using namespace tsd;
using namespace tsd::geometry;

namespace {
std::size_t count(const std::vector<ClassifiedVertex>& vs, VertexKind k) {
  std::size_t n = 0;
  for (const auto& v : vs) n += v.kind == k ? 1 : 0;
  return n;
}
}  // namespace

TEST(Workspace, LCorridorHasOneInnerVertex) {
  const Workspace ws(PolygonData{{{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 3}, {0, 3}}, {}});
  const auto vs = ws.classify_vertices();
  EXPECT_EQ(count(vs, VertexKind::kInner), 1u);
  EXPECT_EQ(count(vs, VertexKind::kOuter), 5u);
  for (const auto& v : vs) {
    if (v.kind == VertexKind::kInner) {
      EXPECT_EQ(v.p, (Vec2{7, 3}));
    }
  }
}

TEST(Workspace, ClassificationDoesNotDependOnInputOrientation) {
  const Workspace ws(
      PolygonData{{{0, 3}, {7, 3}, {7, 10}, {10, 10}, {10, 0}, {0, 0}}, {}});  // clockwise
  EXPECT_EQ(count(ws.classify_vertices(), VertexKind::kInner), 1u);
  EXPECT_GT(signed_area(ws.polygon().outer), 0);
}

TEST(Workspace, HoleCornersAreInnerAndCollinearVerticesFlat) {
  // A room with a square pillar; (5 0) is a collinear vertex on the bottom wall.
  const Map m =
      parse_map_wkt("POLYGON((0 0, 5 0, 10 0, 10 10, 0 10, 0 0), (4 4, 6 4, 6 6, 4 6, 4 4))", "t");
  const Workspace ws(m.parts[0]);
  const auto vs = ws.classify_vertices();
  EXPECT_EQ(count(vs, VertexKind::kOuter), 4u);
  EXPECT_EQ(count(vs, VertexKind::kInner), 4u);
  EXPECT_EQ(count(vs, VertexKind::kFlat), 1u);
  for (const auto& v : vs) {
    if (v.ring == 1) {
      EXPECT_EQ(v.kind, VertexKind::kInner);
    }
  }
}

TEST(Workspace, ContainsExcludesWallsAndHoles) {
  const Map m =
      parse_map_wkt("POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 6 4, 6 6, 4 6, 4 4))", "t");
  const Workspace ws(m.parts[0]);
  EXPECT_TRUE(ws.contains({1, 1}));
  EXPECT_FALSE(ws.contains({5, 5}));
  EXPECT_FALSE(ws.contains({0, 5}));   // on the wall
  EXPECT_FALSE(ws.contains({11, 5}));  // outside
  EXPECT_EQ(ws.hole_containing({5, 5}), 1u);
  EXPECT_EQ(ws.hole_containing({1, 1}), 0u);
}
