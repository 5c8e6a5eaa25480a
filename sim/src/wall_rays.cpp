#include "tsd/sim/wall_rays.hpp"

#include <algorithm>
#include <cmath>

namespace tsd::sim {

std::vector<double> wall_ranges(const std::vector<Ring>& walls, Vec2 origin, double first_rad,
                                int count, double range_m) {
  constexpr double kTwoPi = 6.28318530717958647692;
  std::vector<double> out(static_cast<std::size_t>(std::max(count, 0)), range_m);
  for (int k = 0; k < count; ++k) {
    const Vec2 d = heading(first_rad + kTwoPi * k / count);
    double best = range_m;
    for (const Ring& ring : walls) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 a = ring[i];
        const Vec2 e = ring[(i + 1) % ring.size()] - a;
        // origin + t d = a + s e, t ≥ 0, s in [0, 1].
        const double den = cross(d, e);
        if (std::abs(den) < 1e-12) continue;  // parallel: its ends are met by the next segments
        const Vec2 w = a - origin;
        const double t = cross(w, e) / den;
        const double s = cross(w, d) / den;
        if (t >= 0 && s >= 0 && s <= 1) best = std::min(best, t);
      }
    }
    out[static_cast<std::size_t>(k)] = best;
  }
  return out;
}

}  // namespace tsd::sim
