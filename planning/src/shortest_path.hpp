#pragma once
// Shortest paths inside a triangulated polygon: a Dijkstra search over the triangulation's
// portals picks the corridor of triangles, and the funnel algorithm pulls the path taut in it.

#include <optional>
#include <vector>

#include "tsd/geometry/navmesh.hpp"

namespace tsd::planning {

/// The taut path from `start` to `goal` through the corridor of triangles that a Dijkstra
/// search over portal midpoints (Boost.Graph) finds. Exact shortest within that corridor; the
/// corridor itself is chosen by midpoint distances, so in rare open layouts the path can be a
/// little longer than the global shortest (measured in docs/performance.md).
/// nullopt when either point is outside the mesh or they are not connected.
/// Complexity: O(T log T) for T triangles.
std::optional<std::vector<Vec2>> shortest_path(const geometry::NavMesh& mesh, Vec2 start,
                                               Vec2 goal);

/// The funnel algorithm ("simple stupid funnel"): the shortest path through a sequence of
/// portals, each given as (left, right) seen in the direction of travel. The first portal is
/// (start, start) and the last (goal, goal). O(portals) amortised.
std::vector<Vec2> funnel(const std::vector<std::pair<Vec2, Vec2>>& portals);

}  // namespace tsd::planning
