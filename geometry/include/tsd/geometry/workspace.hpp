#pragma once
// The workspace of one map part, held as a CGAL Polygon_with_holes_2 (EPICK: exact predicates)
// behind a plain interface.

#include <memory>
#include <vector>

#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// How a vertex meets the free space.
enum class VertexKind {
  kInner,  ///< reflex w.r.t. the free space: pokes into the corridor (the paper's inner vertex)
  kOuter,  ///< convex w.r.t. the free space (the paper's outer vertex)
  kFlat,   ///< collinear neighbours: neither
};

/// A vertex with its classification. `ring` 0 is the outer ring, 1.. the holes.
struct ClassifiedVertex {
  Vec2 p;
  std::size_t ring = 0;
  std::size_t index = 0;
  VertexKind kind = VertexKind::kFlat;
};

/// One connected polygon of free space. Immutable after construction.
class Workspace {
 public:
  /// Builds from a validated polygon (parse_map_wkt's output). Orientation is normalised again
  /// here, so hand-built polygons of either direction are accepted.
  explicit Workspace(const PolygonData& polygon);
  ~Workspace();
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;

  /// The polygon, outer ring counter-clockwise and holes clockwise.
  const PolygonData& polygon() const { return polygon_; }

  /// Classifies every vertex with exact orientation predicates (a left turn is convex because
  /// the free space is on the left of every edge). O(n).
  std::vector<ClassifiedVertex> classify_vertices() const;

  /// True when `p` is strictly inside the free space (not on a wall, not in a hole).
  /// O(n) exact point-in-polygon.
  bool contains(Vec2 p) const;

  /// Index (1..) of the hole whose closed area contains `p`, or 0 when none does.
  std::size_t hole_containing(Vec2 p) const;

 private:
  struct Impl;
  PolygonData polygon_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tsd::geometry
