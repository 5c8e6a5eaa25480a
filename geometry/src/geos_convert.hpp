#pragma once
// Conversions between the plain polygon types and GEOS geometries.

#include <vector>

#include "geos_context.hpp"
#include "tsd/geometry/map.hpp"

namespace tsd::geometry::detail {

/// A GEOS polygon of `poly` (rings closed on the way in).
GeomPtr make_geos_polygon(GEOSContextHandle_t ctx, const PolygonData& poly);
/// A GEOS point.
GeomPtr make_geos_point(GEOSContextHandle_t ctx, Vec2 p);
/// A GEOS two-point line string.
GeomPtr make_geos_segment(GEOSContextHandle_t ctx, Vec2 a, Vec2 b);
/// Every polygon of a Polygon or MultiPolygon (empty geometries give none), outer rings
/// counter-clockwise and holes clockwise.
std::vector<PolygonData> read_geos_polygons(GEOSContextHandle_t ctx, const GEOSGeometry* g);

}  // namespace tsd::geometry::detail
