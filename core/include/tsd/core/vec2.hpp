#pragma once
// Plain 2-D value types passed between modules (no third-party type crosses a module edge).

#include <cmath>
#include <vector>

namespace tsd {

/// A point or vector in the map frame, metres.
struct Vec2 {
  double x = 0.0;  ///< m
  double y = 0.0;  ///< m

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
};

/// Dot product.
constexpr double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
/// z of the cross product: > 0 when b is counter-clockwise of a.
constexpr double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
/// Euclidean length, m.
inline double norm(Vec2 a) {
  return std::hypot(a.x, a.y);
}
/// Euclidean distance, m.
inline double distance(Vec2 a, Vec2 b) {
  return norm(a - b);
}

/// A closed ring of vertices, first vertex not repeated at the end.
using Ring = std::vector<Vec2>;

/// Total length of a polyline, m.
inline double polyline_length(const std::vector<Vec2>& pts) {
  double len = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) len += distance(pts[i - 1], pts[i]);
  return len;
}

}  // namespace tsd
