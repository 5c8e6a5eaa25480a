#include "turn_room.hpp"

#include <algorithm>
#include <cmath>

namespace tsd::planning::detail {

void make_turn_room(std::vector<Vec2>& waypoints, const geometry::ClearanceMap& clearance,
                    double room_m, double shift_m) {
  if (room_m <= 0 || shift_m <= 0 || waypoints.size() < 3) return;
  const double want = clearance.clearance() + room_m;
  constexpr double kStep = 0.1;    // m, grid of candidate places
  constexpr double kEqual = 0.02;  // m, wall distances this close count as equally good
  const int n = static_cast<int>(std::ceil(shift_m / kStep));
  for (std::size_t i = 1; i + 1 < waypoints.size(); ++i) {
    const Vec2 at = waypoints[i];
    const Vec2 prev = waypoints[i - 1];
    const Vec2 next = waypoints[i + 1];
    // Best: the most room (capped at `want`, in steps of kEqual), then the smallest shift.
    auto level = [&](Vec2 p) {
      return std::floor(std::min(want, clearance.wall_distance(p)) / kEqual + 1e-9);
    };
    double best_level = level(at);
    if (best_level >= std::floor(want / kEqual + 1e-9)) continue;  // room enough already
    Vec2 best = at;
    double best_shift = 0.0;
    for (int dx = -n; dx <= n; ++dx) {
      for (int dy = -n; dy <= n; ++dy) {
        const Vec2 p{at.x + dx * kStep, at.y + dy * kStep};
        const double shift = distance(p, at);
        if (shift > shift_m + 1e-9) continue;
        const double l = level(p);
        if (l < best_level || (l == best_level && shift >= best_shift)) continue;
        if (!clearance.inside(p) || !clearance.segment_clear(prev, p) ||
            !clearance.segment_clear(p, next)) {
          continue;
        }
        best = p;
        best_level = l;
        best_shift = shift;
      }
    }
    waypoints[i] = best;
  }
}

}  // namespace tsd::planning::detail
