#include "tsd/geometry/map.hpp"

#include <algorithm>

namespace tsd::geometry {

std::size_t PolygonData::vertex_count() const {
  std::size_t n = outer.size();
  for (const Ring& h : holes) n += h.size();
  return n;
}

double signed_area(const Ring& r) {
  double a = 0.0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) a += cross(r[i], r[(i + 1) % n]);
  return 0.5 * a;
}

Box bounding_box(const Map& map) {
  Box b{{1e300, 1e300}, {-1e300, -1e300}};
  auto grow = [&b](Vec2 p) {
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  };
  for (const PolygonData& part : map.parts) {
    for (std::size_t r = 0; r < part.ring_count(); ++r) {
      for (Vec2 p : part.ring(r)) grow(p);
    }
  }
  return b;
}

}  // namespace tsd::geometry
