#pragma once

#include "tsd/core/vec2.hpp"

namespace tsd {

/// A planar pose in the map frame.
struct Pose {
  Vec2 p;            ///< m
  double theta = 0;  ///< rad, counter-clockwise from +x
};

/// Unit vector of heading `theta`.
inline Vec2 heading(double theta) {
  return {std::cos(theta), std::sin(theta)};
}

/// `v` rotated into the frame of heading `theta` (x forward, y to the left).
inline Vec2 to_local(Vec2 v, double theta) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

/// Angle wrapped into (−π, π].
inline double wrap_angle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

}  // namespace tsd
