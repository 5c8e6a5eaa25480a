#include "tsd/geometry/clearance.hpp"

#include <cmath>
#include <numbers>

#include "geos_context.hpp"
#include "geos_convert.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/simplify.hpp"

namespace tsd::geometry {

using detail::GeomPtr;
using detail::PreparedPtr;

struct ClearanceMap::Impl {
  detail::GeosContext ctx;
  GeomPtr polygon{nullptr, {nullptr}};
  GeomPtr walls{nullptr, {nullptr}};
  PreparedPtr prepared_polygon{nullptr, {nullptr}};
  PreparedPtr prepared_walls{nullptr, {nullptr}};
  std::vector<GeomPtr> component_geoms;
  std::vector<PreparedPtr> prepared_components;
};

ClearanceMap::ClearanceMap(const PolygonData& polygon, double clearance_m, int quadrant_segments,
                           CornerStyle corners)
    : clearance_m_(clearance_m), impl_(std::make_unique<Impl>()) {
  GEOSContextHandle_t ctx = impl_->ctx.get();
  impl_->polygon = detail::make_geos_polygon(ctx, polygon);
  impl_->walls = GeomPtr(GEOSBoundary_r(ctx, impl_->polygon.get()), {ctx});
  impl_->prepared_polygon = PreparedPtr(GEOSPrepare_r(ctx, impl_->polygon.get()), {ctx});
  impl_->prepared_walls = PreparedPtr(GEOSPrepare_r(ctx, impl_->walls.get()), {ctx});

  // Round joins are drawn as chords, which lie nearer the wall corner than the true arc, and
  // GEOS simplifies the input ring by up to 1% of the distance before offsetting it: the
  // region may reach that much nearer the walls, never less near, so every point that keeps
  // the clearance exactly is inside it.
  // The region is eroded from the polygon simplified by kSimplify (distances are still measured
  // to the real walls), which bounds GEOS's buffer time on noisy rings.
  const double chord = corners == CornerStyle::kMitre
                           ? 0.0
                           : 1.0 - std::cos(std::numbers::pi / (4.0 * quadrant_segments));
  tolerance_m_ = kSimplify + clearance_m * (0.01 + chord);
  PolygonData base = simplify_polygon(polygon, kSimplify);
  // A noisy ring (a scan vectorised cell by cell: vertices centimetres apart, zig-zagging) makes
  // the raw offset curves loop over each other and GEOS's noding of them grows far beyond
  // n log n (docs/performance.md, "Noisy rings"). When simplifying by kNoise · clearance
  // drops more than a tenth of the vertices, that simplified ring is eroded by clearance +
  // kNoise · clearance instead: it lies within that distance of the real walls, so the region
  // stays inside the exact one (a little smaller, never nearer the walls). Clean rings, whose
  // vertices are all real corners, are eroded as before.
  const double noise = kNoise * clearance_m;
  double erode_by = clearance_m;
  if (noise > kSimplify) {
    PolygonData coarse = simplify_polygon(polygon, noise);
    if (10 * coarse.vertex_count() < 9 * base.vertex_count()) {
      base = std::move(coarse);
      erode_by += noise;
    }
  }
  const GeomPtr simplified = detail::make_geos_polygon(ctx, base);
  GEOSBufferParams* params = GEOSBufferParams_create_r(ctx);
  GEOSBufferParams_setQuadrantSegments_r(ctx, params, quadrant_segments);
  if (corners == CornerStyle::kMitre) {
    // A bevel sits mitre_limit × clearance from the corner, so it keeps the clearance too.
    GEOSBufferParams_setJoinStyle_r(ctx, params, GEOSBUF_JOIN_MITRE);
    GEOSBufferParams_setMitreLimit_r(ctx, params, 2.0);
  } else {
    GEOSBufferParams_setJoinStyle_r(ctx, params, GEOSBUF_JOIN_ROUND);
  }
  GeomPtr eroded(GEOSBufferWithParams_r(ctx, simplified.get(), params, -erode_by), {ctx});
  GEOSBufferParams_destroy_r(ctx, params);
  if (!eroded) {
    throw Error(ErrorKind::kInternal, "", "GEOS buffer failed: " + impl_->ctx.take_error());
  }
  components_ = detail::read_geos_polygons(ctx, eroded.get());
  for (const PolygonData& c : components_) {
    impl_->component_geoms.push_back(detail::make_geos_polygon(ctx, c));
    impl_->prepared_components.emplace_back(GEOSPrepare_r(ctx, impl_->component_geoms.back().get()),
                                            detail::PreparedDeleter{ctx});
  }
}

ClearanceMap::~ClearanceMap() = default;

double ClearanceMap::wall_distance(Vec2 p) const {
  GEOSContextHandle_t ctx = impl_->ctx.get();
  const GeomPtr g = detail::make_geos_point(ctx, p);
  double d = 0.0;
  GEOSPreparedDistance_r(ctx, impl_->prepared_walls.get(), g.get(), &d);
  return d;
}

double ClearanceMap::wall_distance(Vec2 a, Vec2 b) const {
  if (a == b) return wall_distance(a);
  GEOSContextHandle_t ctx = impl_->ctx.get();
  const GeomPtr g = detail::make_geos_segment(ctx, a, b);
  double d = 0.0;
  GEOSPreparedDistance_r(ctx, impl_->prepared_walls.get(), g.get(), &d);
  return d;
}

bool ClearanceMap::inside(Vec2 p) const {
  GEOSContextHandle_t ctx = impl_->ctx.get();
  const GeomPtr g = detail::make_geos_point(ctx, p);
  return GEOSPreparedContainsProperly_r(ctx, impl_->prepared_polygon.get(), g.get()) == 1;
}

bool ClearanceMap::segment_clear(Vec2 a, Vec2 b) const {
  // A segment that stays a positive distance from every wall cannot cross one, so one endpoint
  // inside is enough.
  if (!inside(a)) return false;
  const double d = wall_distance(a, b);
  return d > 0 && d >= clearance_m_ - tolerance_m_ - 1e-9;
}

int ClearanceMap::component_of(Vec2 p) const {
  GEOSContextHandle_t ctx = impl_->ctx.get();
  const GeomPtr g = detail::make_geos_point(ctx, p);
  for (std::size_t i = 0; i < impl_->prepared_components.size(); ++i) {
    if (GEOSPreparedCovers_r(ctx, impl_->prepared_components[i].get(), g.get()) == 1) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace tsd::geometry
