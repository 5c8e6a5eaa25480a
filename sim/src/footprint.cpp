#include "footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tsd::sim::detail {

std::array<Vec2, 4> corners(Pose pose, double length, double width) {
  const Vec2 ax = heading(pose.theta);
  const Vec2 ay{-ax.y, ax.x};
  const Vec2 hx = (length / 2) * ax;
  const Vec2 hy = (width / 2) * ay;
  return {pose.p - hx - hy, pose.p + hx - hy, pose.p + hx + hy, pose.p - hx + hy};
}

double extent_along(double theta, double length, double width, Vec2 u) {
  const Vec2 ax = heading(theta);
  return std::abs(dot(u, ax)) * length / 2 + std::abs(cross(ax, u)) * width / 2;
}

double ray_exit(double theta, double length, double width, Vec2 u) {
  const Vec2 ax = heading(theta);
  const double along_x = std::abs(dot(u, ax));
  const double along_y = std::abs(cross(ax, u));
  const double tx = along_x > 1e-12 ? (length / 2) / along_x : 1e300;
  const double ty = along_y > 1e-12 ? (width / 2) / along_y : 1e300;
  return std::min(tx, ty);
}

bool overlap(Pose a, double la, double wa, Pose b, double lb, double wb, double margin) {
  const auto ca = corners(a, la, wa);
  const auto cb = corners(b, lb, wb);
  constexpr double kQuarter = 1.5707963267948966;
  const Vec2 axes[4] = {heading(a.theta), heading(a.theta + kQuarter), heading(b.theta),
                        heading(b.theta + kQuarter)};
  auto span = [](const std::array<Vec2, 4>& c, Vec2 axis) {
    double lo = std::numeric_limits<double>::max();
    double hi = -lo;
    for (Vec2 p : c) {
      lo = std::min(lo, dot(p, axis));
      hi = std::max(hi, dot(p, axis));
    }
    return std::pair{lo, hi};
  };
  for (Vec2 axis : axes) {
    const auto [a_lo, a_hi] = span(ca, axis);
    const auto [b_lo, b_hi] = span(cb, axis);
    if (a_hi + margin < b_lo || b_hi + margin < a_lo) return false;  // a separating axis
  }
  return true;
}

bool inside(const std::vector<Ring>& rings, Vec2 p) {
  bool in = false;
  for (const Ring& r : rings) {
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
      if ((r[i].y > p.y) != (r[j].y > p.y) &&
          p.x < (r[j].x - r[i].x) * (p.y - r[i].y) / (r[j].y - r[i].y) + r[i].x) {
        in = !in;
      }
    }
  }
  return in;
}

bool sees(const std::vector<Ring>& rings, Vec2 a, Vec2 b) {
  auto side = [](Vec2 p, Vec2 q, Vec2 r) { return cross(q - p, r - p); };
  for (const Ring& ring : rings) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const Vec2 c = ring[j];
      const Vec2 d = ring[i];
      const double d1 = side(a, b, c);
      const double d2 = side(a, b, d);
      const double d3 = side(c, d, a);
      const double d4 = side(c, d, b);
      if (d1 * d2 <= 0 && d3 * d4 <= 0 &&
          std::max(std::min(a.x, b.x), std::min(c.x, d.x)) <=
              std::min(std::max(a.x, b.x), std::max(c.x, d.x)) &&
          std::max(std::min(a.y, b.y), std::min(c.y, d.y)) <=
              std::min(std::max(a.y, b.y), std::max(c.y, d.y))) {
        return false;
      }
    }
  }
  return true;
}

bool clear_inside(const std::vector<Ring>& rings, Vec2 p, double gap) {
  if (!inside(rings, p)) return false;
  for (const Ring& r : rings) {
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
      const Vec2 d = r[i] - r[j];
      const double len2 = dot(d, d);
      const double t = len2 > 0 ? std::clamp(dot(p - r[j], d) / len2, 0.0, 1.0) : 0.0;
      if (distance(p, r[j] + t * d) < gap) return false;
    }
  }
  return true;
}

}  // namespace tsd::sim::detail
