#include "tsd/geometry/workspace.hpp"

#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>

#include "cgal_types.hpp"

namespace tsd::geometry {

using detail::Epick;
using detail::to_epick;

struct Workspace::Impl {
  CGAL::Polygon_with_holes_2<Epick> pwh;
};

namespace {

CGAL::Polygon_2<Epick> to_cgal(const Ring& r) {
  CGAL::Polygon_2<Epick> poly;
  for (Vec2 p : r) poly.push_back(to_epick(p));
  return poly;
}

/// Reverses `ring` (and `poly`) unless its exact orientation is `want`.
void orient(Ring& ring, CGAL::Polygon_2<Epick>& poly, CGAL::Orientation want) {
  if (poly.size() >= 3 && poly.orientation() != want) {
    poly.reverse_orientation();
    std::reverse(ring.begin(), ring.end());
  }
}

}  // namespace

Workspace::Workspace(const PolygonData& polygon)
    : polygon_(polygon), impl_(std::make_unique<Impl>()) {
  auto outer = to_cgal(polygon_.outer);
  orient(polygon_.outer, outer, CGAL::COUNTERCLOCKWISE);
  impl_->pwh = CGAL::Polygon_with_holes_2<Epick>(outer);
  for (Ring& h : polygon_.holes) {
    auto hole = to_cgal(h);
    orient(h, hole, CGAL::CLOCKWISE);
    impl_->pwh.add_hole(hole);
  }
}

Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

std::vector<ClassifiedVertex> Workspace::classify_vertices() const {
  std::vector<ClassifiedVertex> out;
  out.reserve(polygon_.vertex_count());
  for (std::size_t r = 0; r < polygon_.ring_count(); ++r) {
    const Ring& ring = polygon_.ring(r);
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      // Free space lies left of every edge, so a left turn is a convex corner of the free space.
      const CGAL::Orientation o = CGAL::orientation(to_epick(ring[(i + n - 1) % n]),
                                                    to_epick(ring[i]), to_epick(ring[(i + 1) % n]));
      VertexKind kind = VertexKind::kFlat;
      if (o == CGAL::LEFT_TURN) kind = VertexKind::kOuter;
      if (o == CGAL::RIGHT_TURN) kind = VertexKind::kInner;
      out.push_back({ring[i], r, i, kind});
    }
  }
  return out;
}

bool Workspace::contains(Vec2 p) const {
  const auto q = to_epick(p);
  if (impl_->pwh.outer_boundary().bounded_side(q) != CGAL::ON_BOUNDED_SIDE) return false;
  return std::all_of(impl_->pwh.holes_begin(), impl_->pwh.holes_end(),
                     [&q](const auto& h) { return h.bounded_side(q) == CGAL::ON_UNBOUNDED_SIDE; });
}

std::size_t Workspace::hole_containing(Vec2 p) const {
  const auto q = to_epick(p);
  std::size_t index = 1;
  for (auto h = impl_->pwh.holes_begin(); h != impl_->pwh.holes_end(); ++h, ++index) {
    if (h->bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE) return index;
  }
  return 0;
}

}  // namespace tsd::geometry
