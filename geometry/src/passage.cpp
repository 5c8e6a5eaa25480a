#include "tsd/geometry/passage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "geos_context.hpp"
#include "geos_convert.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/simplify.hpp"

namespace tsd::geometry {
namespace {

using detail::GeomPtr;
using detail::PreparedPtr;

constexpr double kLadder = 1.3;  // ratio of one erosion's radius to the last
constexpr int kBisections = 5;   // 1.3^(1/32) < 1.01
constexpr int kQuadrantSegments = 4;
constexpr double kSimplifyOfRadius = 0.05;  // the ring is simplified by this much of r

/// The free space eroded by one radius: its connected parts, prepared, with their hole counts.
struct Erosion {
  std::vector<GeomPtr> parts;
  std::vector<PreparedPtr> prepared;
  std::vector<int> holes;
};

class Eroder {
 public:
  /// For radii from `r0` up: the ring is simplified once by kSimplifyOfRadius · r0 (a noisy
  /// ring of many vertices, at full cost, once) and for each radius r from that by
  /// kSimplifyOfRadius · r (few vertices left), so the region is within 10 % of r of the exact
  /// erosion.
  Eroder(const PolygonData& polygon, double r0) : base_(simplify_polygon(polygon, tolerance(r0))) {}

  /// The free space eroded by `r` ≥ r0.
  Erosion at(double r) {
    GEOSContextHandle_t ctx = ctx_.get();
    const GeomPtr base = detail::make_geos_polygon(ctx, simplify_polygon(base_, tolerance(r)));
    GEOSBufferParams* params = GEOSBufferParams_create_r(ctx);
    GEOSBufferParams_setQuadrantSegments_r(ctx, params, kQuadrantSegments);
    GeomPtr eroded(GEOSBufferWithParams_r(ctx, base.get(), params, -r), {ctx});
    GEOSBufferParams_destroy_r(ctx, params);
    if (!eroded) {
      throw Error(ErrorKind::kInternal, "", "GEOS buffer failed: " + ctx_.take_error());
    }
    Erosion e;
    for (const PolygonData& p : detail::read_geos_polygons(ctx, eroded.get())) {
      e.parts.push_back(detail::make_geos_polygon(ctx, p));
      e.prepared.emplace_back(GEOSPrepare_r(ctx, e.parts.back().get()),
                              detail::PreparedDeleter{ctx});
      e.holes.push_back(static_cast<int>(p.holes.size()));
    }
    return e;
  }

  /// True when going from `a` to the smaller `b` a passage closed: a part of `a` holds two or
  /// more parts of `b`, or one with fewer holes. (A part holding none shrank to nothing.)
  bool passage_closed(const Erosion& a, const Erosion& b) {
    GEOSContextHandle_t ctx = ctx_.get();
    std::vector<int> children(a.parts.size(), 0);
    std::vector<int> child_holes(a.parts.size(), 0);
    for (std::size_t j = 0; j < b.parts.size(); ++j) {
      const GeomPtr inside(GEOSPointOnSurface_r(ctx, b.parts[j].get()), {ctx});
      if (!inside) continue;
      for (std::size_t i = 0; i < a.parts.size(); ++i) {
        if (GEOSPreparedCovers_r(ctx, a.prepared[i].get(), inside.get()) == 1) {
          ++children[i];
          child_holes[i] += b.holes[j];
          break;
        }
      }
    }
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
      if (children[i] >= 2 || (children[i] == 1 && child_holes[i] < a.holes[i])) return true;
    }
    return false;
  }

 private:
  static double tolerance(double r) {
    return std::max(ClearanceMap::kSimplify, kSimplifyOfRadius * r);
  }

  detail::GeosContext ctx_;
  PolygonData base_;
};

}  // namespace

std::optional<double> narrowest_passage_m(const PolygonData& polygon, double min_width_m,
                                          double max_width_m, bool refine) {
  const int bisections = refine ? kBisections : 0;
  if (!(min_width_m > 0) || !(max_width_m >= min_width_m) || !std::isfinite(max_width_m)) {
    throw Error(ErrorKind::kInternal, "",
                fmt::format("narrowest_passage_m: widths must satisfy 0 < {} ≤ {}", min_width_m,
                            max_width_m));
  }
  double lo = 0.5 * min_width_m;
  Eroder eroder(polygon, lo);
  const double top = 0.5 * max_width_m;
  Erosion low = eroder.at(lo);
  while (!low.parts.empty() && lo < top) {
    double hi = std::min(kLadder * lo, top);
    Erosion high = eroder.at(hi);
    if (eroder.passage_closed(low, high)) {
      for (int i = 0; i < bisections; ++i) {
        const double mid = std::sqrt(lo * hi);
        Erosion m = eroder.at(mid);
        if (eroder.passage_closed(low, m)) {
          hi = mid;
        } else {
          lo = mid;
          low = std::move(m);
        }
      }
      return 2.0 * hi;
    }
    lo = hi;
    low = std::move(high);
  }
  return std::nullopt;
}

}  // namespace tsd::geometry
