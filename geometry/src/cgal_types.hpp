#pragma once
// The kernel choice, made once: EPICK (exact predicates, double constructions) for the
// workspace, EPECK (exact constructions) where the design asks for exact points.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "tsd/core/vec2.hpp"

namespace tsd::geometry::detail {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

inline Epick::Point_2 to_epick(Vec2 p) {
  return {p.x, p.y};
}
inline Epeck::Point_2 to_epeck(Vec2 p) {
  return {p.x, p.y};
}
inline Vec2 to_vec2(const Epeck::Point_2& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

}  // namespace tsd::geometry::detail
