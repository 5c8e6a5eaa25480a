#pragma once
// A floor plan as read from WKT: polygons in metres plus optional start and goal.

#include <optional>
#include <string>
#include <vector>

#include "tsd/core/vec2.hpp"

namespace tsd::geometry {

/// One polygon of the map: the outer ring and its holes (obstacles). Rings are stored without
/// the closing vertex. After reading, the outer ring is counter-clockwise and every hole
/// clockwise, so the free space is on the left of every edge.
struct PolygonData {
  Ring outer;
  std::vector<Ring> holes;

  /// Number of vertices over all rings.
  std::size_t vertex_count() const;
  /// Ring `r`: 0 is the outer ring, 1.. the holes.
  const Ring& ring(std::size_t r) const { return r == 0 ? outer : holes[r - 1]; }
  std::size_t ring_count() const { return 1 + holes.size(); }
};

/// A map: one or more polygons (the parts of a MULTIPOLYGON) and the start and goal of the
/// object, when the file gives them.
struct Map {
  std::vector<PolygonData> parts;
  std::optional<Vec2> start;  ///< m, the object's start
  std::optional<Vec2> goal;   ///< m, the object's goal
};

/// Maps with more vertices (coordinates, for WKT) are refused (exit 65): planning costs grow
/// about linearly in them (docs/performance.md, "Noisy rings"), and this bounds a plan to
/// minutes and about a gigabyte.
inline constexpr std::size_t kMaxMapVertices = 1'000'000;

/// Axis-aligned bounding box, m.
struct Box {
  Vec2 min;
  Vec2 max;
};

/// Signed area of a ring, m²: positive when counter-clockwise (shoelace formula).
double signed_area(const Ring& ring);

/// The part of `map` whose free space holds `p` (inside its outer ring, in none of its holes;
/// even–odd crossings), or none. O(vertices).
std::optional<std::size_t> part_holding(const Map& map, Vec2 p);

/// The part holding the map's start, for programs that simulate in one part; throws
/// Error(kInvalidData, naming `source`) when the map has no start or the start is in no part.
const PolygonData& start_part(const Map& map, const std::string& source);

/// Bounding box of every ring of every part. Precondition: at least one vertex.
Box bounding_box(const Map& map);

}  // namespace tsd::geometry
