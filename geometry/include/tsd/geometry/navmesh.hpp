#pragma once
// A constrained Delaunay triangulation (CGAL) of a polygon, as plain arrays for path search.

#include <array>
#include <memory>
#include <vector>

#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// One counter-clockwise triangle. `neighbor[i]` is the triangle across the edge opposite
/// vertex i, or -1 when that edge is a wall.
struct NavTriangle {
  std::array<int, 3> vertex{};
  std::array<int, 3> neighbor{};
};

/// Triangles covering exactly the interior of a polygon with holes.
class NavMesh {
 public:
  /// Triangulates `polygon` (rings must not cross). O(n log n).
  explicit NavMesh(const PolygonData& polygon);
  ~NavMesh();
  NavMesh(const NavMesh&) = delete;
  NavMesh& operator=(const NavMesh&) = delete;

  const std::vector<Vec2>& vertices() const { return vertices_; }
  const std::vector<NavTriangle>& triangles() const { return triangles_; }
  /// The triangle that contains `p` (on its boundary counts), or -1 outside the polygon.
  int locate(Vec2 p) const;

 private:
  struct Impl;
  std::vector<Vec2> vertices_;
  std::vector<NavTriangle> triangles_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tsd::geometry
