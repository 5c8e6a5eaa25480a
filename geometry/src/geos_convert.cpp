#include "geos_convert.hpp"

#include <algorithm>

namespace tsd::geometry::detail {
namespace {

GEOSGeometry* make_ring(GEOSContextHandle_t ctx, const Ring& r) {
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(ctx, static_cast<unsigned>(r.size() + 1), 2);
  for (std::size_t i = 0; i <= r.size(); ++i) {
    const Vec2 p = r[i % r.size()];
    GEOSCoordSeq_setXY_r(ctx, seq, static_cast<unsigned>(i), p.x, p.y);
  }
  return GEOSGeom_createLinearRing_r(ctx, seq);
}

Ring read_ring(GEOSContextHandle_t ctx, const GEOSGeometry* ring) {
  const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(ctx, ring);
  unsigned n = 0;
  GEOSCoordSeq_getSize_r(ctx, seq, &n);
  Ring out;
  for (unsigned i = 0; i + 1 < n; ++i) {  // the last point repeats the first
    double x = 0.0;
    double y = 0.0;
    GEOSCoordSeq_getXY_r(ctx, seq, i, &x, &y);
    out.push_back({x, y});
  }
  return out;
}

}  // namespace

GeomPtr make_geos_polygon(GEOSContextHandle_t ctx, const PolygonData& poly) {
  GEOSGeometry* shell = make_ring(ctx, poly.outer);
  std::vector<GEOSGeometry*> holes;
  for (const Ring& h : poly.holes) holes.push_back(make_ring(ctx, h));
  return GeomPtr(
      GEOSGeom_createPolygon_r(ctx, shell, holes.data(), static_cast<unsigned>(holes.size())),
      {ctx});
}

GeomPtr make_geos_point(GEOSContextHandle_t ctx, Vec2 p) {
  return GeomPtr(GEOSGeom_createPointFromXY_r(ctx, p.x, p.y), {ctx});
}

GeomPtr make_geos_segment(GEOSContextHandle_t ctx, Vec2 a, Vec2 b) {
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(ctx, 2, 2);
  GEOSCoordSeq_setXY_r(ctx, seq, 0, a.x, a.y);
  GEOSCoordSeq_setXY_r(ctx, seq, 1, b.x, b.y);
  return GeomPtr(GEOSGeom_createLineString_r(ctx, seq), {ctx});
}

std::vector<PolygonData> read_geos_polygons(GEOSContextHandle_t ctx, const GEOSGeometry* g) {
  std::vector<PolygonData> out;
  if (g == nullptr || GEOSisEmpty_r(ctx, g) == 1) return out;
  const int type = GEOSGeomTypeId_r(ctx, g);
  if (type == GEOS_MULTIPOLYGON || type == GEOS_GEOMETRYCOLLECTION) {
    for (int i = 0, n = GEOSGetNumGeometries_r(ctx, g); i < n; ++i) {
      auto parts = read_geos_polygons(ctx, GEOSGetGeometryN_r(ctx, g, i));
      out.insert(out.end(), parts.begin(), parts.end());
    }
    return out;
  }
  if (type != GEOS_POLYGON) return out;
  PolygonData poly;
  poly.outer = read_ring(ctx, GEOSGetExteriorRing_r(ctx, g));
  if (signed_area(poly.outer) < 0) std::reverse(poly.outer.begin(), poly.outer.end());
  for (int h = 0, n = GEOSGetNumInteriorRings_r(ctx, g); h < n; ++h) {
    Ring ring = read_ring(ctx, GEOSGetInteriorRingN_r(ctx, g, h));
    if (signed_area(ring) > 0) std::reverse(ring.begin(), ring.end());
    poly.holes.push_back(std::move(ring));
  }
  out.push_back(std::move(poly));
  return out;
}

}  // namespace tsd::geometry::detail
