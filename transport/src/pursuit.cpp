#include "tsd/transport/pursuit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tsd/core/error.hpp"

namespace tsd::transport {

namespace {

/// The nearest point of segment a–b to p, as the fraction t along it (1 for a segment of no
/// length, which is passed as soon as it is met).
double foot_fraction(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  return l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 1.0;
}

}  // namespace

void Pursuit::validate() const {
  if (!std::isfinite(lookahead_m) || lookahead_m < 0) {
    throw Error(ErrorKind::kUsage, "--lookahead",
                fmt::format("must be ≥ 0 m, got {}", lookahead_m));
  }
  if (!std::isfinite(gain) || gain < 0) {
    throw Error(ErrorKind::kUsage, "--lookahead-gain", fmt::format("must be ≥ 0, got {}", gain));
  }
}

Vec2 pursuit_goal(const std::vector<Vec2>& subgoals, std::size_t k, Vec2 from, Vec2 pallet,
                  const Pursuit& pursuit) {
  if (!pursuit.on()) return subgoals[k];
  const Vec2 leg = subgoals[k] - from;
  const double t = foot_fraction(from, subgoals[k], pallet);
  const Vec2 foot = from + t * leg;
  const Vec2 pull = pursuit.gain * (foot - pallet);
  const double length = std::sqrt(dot(leg, leg));
  // Beyond the foot, lookahead_m along this leg and then the next ones (a leg of no length is
  // never left with a negative remainder: t is 1 there).
  double left = pursuit.lookahead_m - (1.0 - t) * length;
  if (left <= 0) return foot + (pursuit.lookahead_m / length) * leg + pull;
  for (std::size_t i = k + 1; i < subgoals.size(); ++i) {
    const Vec2 next = subgoals[i] - subgoals[i - 1];
    const double next_length = std::sqrt(dot(next, next));
    if (left <= next_length) return subgoals[i - 1] + (left / next_length) * next + pull;
    left -= next_length;
  }
  return subgoals.back();
}

bool on_next_leg(const std::vector<Vec2>& subgoals, std::size_t k, Vec2 from, Vec2 pallet) {
  if (k + 1 >= subgoals.size()) return false;
  const Vec2 a = subgoals[k];
  const Vec2 b = subgoals[k + 1];
  const double t_in = foot_fraction(from, a, pallet);
  const double t_out = foot_fraction(a, b, pallet);
  const double d_in = distance(pallet, from + t_in * (a - from));
  const double d_out = distance(pallet, a + t_out * (b - a));
  return t_out > 0 && d_out <= d_in;
}

}  // namespace tsd::transport
