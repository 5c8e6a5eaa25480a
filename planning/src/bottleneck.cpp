#include <cmath>

#include "route_steps.hpp"
#include "shortest_path.hpp"
#include "tsd/geometry/navmesh.hpp"

namespace tsd::planning {
namespace {

bool connected(const geometry::ClearanceMap& cm, Vec2 start, Vec2 goal) {
  const int c = cm.component_of(start);
  return c >= 0 && c == cm.component_of(goal);
}

}  // namespace

Bottleneck find_bottleneck(const geometry::PolygonData& polygon, Vec2 start, Vec2 goal,
                           double clearance_m, int arc_segments) {
  double lo = 0.0;  // connected: start and goal lie in the same polygon
  double hi = clearance_m;
  for (int i = 0; i < 14 && hi - lo > 1e-4; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (connected(geometry::ClearanceMap(polygon, mid, arc_segments), start, goal)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  Bottleneck b{2.0 * lo, 0.5 * (start + goal)};

  // Walk the path that still exists at `lo` and find where it leaves the start's component at
  // `hi`: the passage lies between the last point in that component and the next point in any
  // other one.
  const geometry::ClearanceMap low(polygon, lo, arc_segments);
  const int comp = low.component_of(start);
  if (comp < 0) return b;
  const geometry::NavMesh mesh(low.components()[static_cast<std::size_t>(comp)]);
  const auto path = shortest_path(mesh, start, goal);
  if (!path) return b;
  const geometry::ClearanceMap high(polygon, hi, arc_segments);
  const int start_comp = high.component_of(start);
  constexpr double kStep = 0.05;  // m between samples along the path
  double along = 0.0;
  double last_in = -1.0;
  for (std::size_t i = 1; i < path->size(); ++i) {
    const Vec2 a = (*path)[i - 1];
    const Vec2 d = (*path)[i] - a;
    const double len = norm(d);
    const auto samples = static_cast<int>(std::ceil(len / kStep));
    for (int k = 0; k < samples; ++k) {
      const double s = k * kStep;
      const Vec2 p = a + (s / len) * d;
      const int c = high.component_of(p);
      if (c == start_comp) last_in = along + s;
      if (c >= 0 && c != start_comp && last_in >= 0) {
        // The middle of the gap, measured back along the path.
        const double target = 0.5 * (last_in + along + s);
        double walked = 0.0;
        for (std::size_t j = 1; j < path->size(); ++j) {
          const double l = distance((*path)[j - 1], (*path)[j]);
          if (walked + l >= target) {
            b.where = (*path)[j - 1] + ((target - walked) / l) * ((*path)[j] - (*path)[j - 1]);
            return b;
          }
          walked += l;
        }
        return b;
      }
    }
    along += len;
  }
  return b;
}

}  // namespace tsd::planning
