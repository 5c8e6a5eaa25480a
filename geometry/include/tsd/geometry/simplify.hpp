#pragma once

#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// Douglas–Peucker simplification that keeps the polygon valid (GEOS's topology-preserving
/// simplifier): every ring stays within `tolerance_m` of the original and no ring starts to
/// cross another. Removes the sub-millimetre zig-zags and rounding noise that would otherwise
/// cost quadratic time in GEOS's buffer and fill the vertex classification with noise.
/// O(n log n) typical. Returns the input unchanged when tolerance_m ≤ 0.
PolygonData simplify_polygon(const PolygonData& polygon, double tolerance_m);

}  // namespace tsd::geometry
