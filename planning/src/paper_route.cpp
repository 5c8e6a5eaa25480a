#include <algorithm>
#include <numeric>

#include "graph.hpp"
#include "route_steps.hpp"
#include "tsd/geometry/nearest.hpp"

namespace tsd::planning {

std::optional<std::vector<Vec2>> order_midpoints(const geometry::ClearanceMap& clearance,
                                                 Vec2 start, Vec2 goal,
                                                 const std::vector<geometry::Midpoint>& midpoints) {
  const int component = clearance.component_of(start);
  std::vector<Vec2> nodes{start};
  std::vector<Vec2> kept;
  for (const auto& m : midpoints) {
    if (clearance.component_of(m.p) == component) kept.push_back(m.p);
  }
  // Two inner vertices can share a midpoint (a corridor of parallel walls): keep one node.
  std::sort(kept.begin(), kept.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  nodes.insert(nodes.end(), kept.begin(), kept.end());
  nodes.push_back(goal);
  const std::size_t n = nodes.size();

  WeightedGraph g(n);
  const auto neighbours = geometry::k_nearest(nodes, kPaperNeighbours);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j : neighbours[i]) {
      // A pair may be found from both ends; test it once, from the lower index, unless only the
      // higher one lists it.
      const bool mutual =
          std::find(neighbours[j].begin(), neighbours[j].end(), i) != neighbours[j].end();
      if ((j > i || !mutual) && clearance.segment_clear(nodes[i], nodes[j])) {
        boost::add_edge(i, j, distance(nodes[i], nodes[j]), g);
      }
    }
  }
  // Start and goal that see each other need no midpoint at all.
  if (clearance.segment_clear(start, goal)) boost::add_edge(0, n - 1, distance(start, goal), g);

  const std::vector<std::size_t> path = dijkstra_path(g, 0, n - 1);
  if (path.empty()) return std::nullopt;
  std::vector<Vec2> out;
  out.reserve(path.size());
  for (std::size_t v : path) out.push_back(nodes[v]);
  return out;
}

std::vector<Vec2> subgoals_along(const std::vector<Vec2>& waypoints, double lmax_m,
                                 geometry::SplitRule rule) {
  std::vector<Vec2> out;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    // Algorithm 4, lines 2–8: split the leg between successive waypoints, then the waypoint.
    const auto via = geometry::split_segment(waypoints[i - 1], waypoints[i], lmax_m, rule);
    out.insert(out.end(), via.begin(), via.end());
    out.push_back(waypoints[i]);
  }
  return out;
}

void merge_close_waypoints(std::vector<Vec2>& waypoints, const geometry::ClearanceMap& clearance,
                           double min_gap_m) {
  if (waypoints.size() < 3) return;
  std::vector<Vec2> kept{waypoints.front()};
  for (std::size_t i = 1; i + 1 < waypoints.size(); ++i) {
    const Vec2 d = waypoints[i] - kept.back();
    if (dot(d, d) < min_gap_m * min_gap_m &&
        clearance.segment_clear(kept.back(), waypoints[i + 1])) {
      continue;
    }
    kept.push_back(waypoints[i]);
  }
  // The goal stays; the turn before it goes too when it is that near and the leg allows.
  const Vec2 goal = waypoints.back();
  if (kept.size() >= 2) {
    const Vec2 d = goal - kept.back();
    if (dot(d, d) < min_gap_m * min_gap_m && clearance.segment_clear(kept[kept.size() - 2], goal)) {
      kept.pop_back();
    }
  }
  kept.push_back(goal);
  waypoints = std::move(kept);
}

}  // namespace tsd::planning
