#include "tsd/sim/turn_ahead.hpp"

#include <cmath>

namespace tsd::sim {

RouteAhead route_ahead(const std::vector<Vec2>& points, const std::vector<double>& headings,
                       std::size_t k) {
  RouteAhead out;
  if (headings.empty() || k >= points.size() || headings.size() != points.size()) return out;
  out.heading = headings[k];
  if (k + 1 < points.size()) out.after = Pose{points[k + 1], headings[k + 1]};
  for (std::size_t j = k + 1; j < points.size() && !out.turn; ++j) {
    if (!std::isfinite(headings[j]) || !std::isfinite(headings[j - 1])) break;
    if (std::abs(wrap_angle(2 * (headings[j] - headings[j - 1])) / 2) > kTurnAheadRad) {
      out.turn = TurnAhead{{points[j - 1], headings[j - 1]}, headings[j], points[j]};
    }
  }
  return out;
}

}  // namespace tsd::sim
