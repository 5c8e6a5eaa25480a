#include "tsd/geometry/map.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "tsd/core/error.hpp"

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

namespace {

/// Even–odd crossings of a ray to +x from `p` with `ring`.
bool in_ring(const Ring& ring, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Vec2 a = ring[i];
    const Vec2 b = ring[(i + 1) % n];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x)) in = !in;
  }
  return in;
}

}  // namespace

std::optional<std::size_t> part_holding(const Map& map, Vec2 p) {
  for (std::size_t i = 0; i < map.parts.size(); ++i) {
    const PolygonData& part = map.parts[i];
    if (!in_ring(part.outer, p)) continue;
    if (std::none_of(part.holes.begin(), part.holes.end(),
                     [p](const Ring& h) { return in_ring(h, p); })) {
      return i;
    }
  }
  return std::nullopt;
}

const PolygonData& start_part(const Map& map, const std::string& source) {
  if (!map.start || !map.goal) {
    throw Error(ErrorKind::kInvalidData, source,
                "the map has no start and goal points (a map.yaml gives them as start: [x, y] "
                "and goal: [x, y])");
  }
  const auto i = part_holding(map, *map.start);
  if (!i) {
    throw Error(ErrorKind::kInvalidData, source,
                fmt::format("the start ({:.2f} {:.2f}) is in no part of the map", map.start->x,
                            map.start->y));
  }
  return map.parts[*i];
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
