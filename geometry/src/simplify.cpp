#include "tsd/geometry/simplify.hpp"

#include "geos_context.hpp"
#include "geos_convert.hpp"

namespace tsd::geometry {

PolygonData simplify_polygon(const PolygonData& polygon, double tolerance_m) {
  if (tolerance_m <= 0) return polygon;
  detail::GeosContext ctx;
  const detail::GeomPtr g = detail::make_geos_polygon(ctx.get(), polygon);
  const detail::GeomPtr s(GEOSTopologyPreserveSimplify_r(ctx.get(), g.get(), tolerance_m),
                          {ctx.get()});
  auto polys = detail::read_geos_polygons(ctx.get(), s.get());
  if (polys.size() != 1) return polygon;  // the simplifier keeps one polygon; be safe anyway
  return polys[0];
}

}  // namespace tsd::geometry
