#include "shortest_path.hpp"

#include <cassert>

#include "graph.hpp"

namespace tsd::planning {

std::vector<Vec2> funnel(const std::vector<std::pair<Vec2, Vec2>>& portals) {
  assert(!portals.empty());
  std::vector<Vec2> path{portals.front().first};
  Vec2 apex = portals.front().first;
  Vec2 left = portals.front().first;
  Vec2 right = portals.front().second;
  std::size_t apex_i = 0;
  std::size_t left_i = 0;
  std::size_t right_i = 0;
  auto restart_at = [&](Vec2 p, std::size_t idx, std::size_t& i) {
    path.push_back(p);
    apex = left = right = p;
    apex_i = left_i = right_i = idx;
    i = apex_i;
  };
  for (std::size_t i = 1; i < portals.size(); ++i) {
    const Vec2 l = portals[i].first;
    const Vec2 r = portals[i].second;
    // The right edge narrows when r is left of (or on) apex→right; it may not pass the left edge.
    if (cross(right - apex, r - apex) >= 0) {
      if (apex == right || cross(left - apex, r - apex) < 0) {
        right = r;
        right_i = i;
      } else {
        restart_at(left, left_i, i);
        continue;
      }
    }
    if (cross(left - apex, l - apex) <= 0) {
      if (apex == left || cross(right - apex, l - apex) > 0) {
        left = l;
        left_i = i;
      } else {
        restart_at(right, right_i, i);
        continue;
      }
    }
  }
  path.push_back(portals.back().first);
  std::vector<Vec2> out;
  for (Vec2 p : path) {
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  }
  return out;
}

namespace {

/// The portal between triangle `t` and its neighbour across side `side`, as (left, right) for a
/// path leaving `t`: in a counter-clockwise triangle the side opposite vertex i runs from
/// vertex i+1 (on the right) to vertex i+2 (on the left).
std::pair<Vec2, Vec2> portal(const geometry::NavMesh& mesh, int t, int side) {
  const auto& tri = mesh.triangles()[static_cast<std::size_t>(t)];
  const auto& v = mesh.vertices();
  return {v[static_cast<std::size_t>(tri.vertex[static_cast<std::size_t>((side + 2) % 3)])],
          v[static_cast<std::size_t>(tri.vertex[static_cast<std::size_t>((side + 1) % 3)])]};
}

int side_towards(const geometry::NavMesh& mesh, int from, int to) {
  const auto& tri = mesh.triangles()[static_cast<std::size_t>(from)];
  for (int s = 0; s < 3; ++s) {
    if (tri.neighbor[static_cast<std::size_t>(s)] == to) return s;
  }
  return -1;
}

}  // namespace

std::optional<std::vector<Vec2>> shortest_path(const geometry::NavMesh& mesh, Vec2 start,
                                               Vec2 goal) {
  const int ts = mesh.locate(start);
  const int tg = mesh.locate(goal);
  if (ts < 0 || tg < 0) return std::nullopt;
  if (ts == tg) return std::vector<Vec2>{start, goal};

  // Graph nodes: one per shared edge (portal), then start and goal. Within a triangle every pair
  // of its portals is linked by the distance between their midpoints.
  const auto& tris = mesh.triangles();
  std::vector<int> node_of(tris.size() * 3, -1);
  std::vector<std::pair<int, int>> node_tris;  // the two triangles of each portal node
  std::vector<Vec2> node_pos;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    for (int s = 0; s < 3; ++s) {
      const int n = tris[t].neighbor[static_cast<std::size_t>(s)];
      if (n < 0 || static_cast<std::size_t>(n) < t) continue;
      const int id = static_cast<int>(node_pos.size());
      node_of[t * 3 + static_cast<std::size_t>(s)] = id;
      node_of[static_cast<std::size_t>(n) * 3 +
              static_cast<std::size_t>(side_towards(mesh, n, static_cast<int>(t)))] = id;
      const auto [a, b] = portal(mesh, static_cast<int>(t), s);
      node_pos.push_back(0.5 * (a + b));
      node_tris.emplace_back(static_cast<int>(t), n);
    }
  }
  const std::size_t s_node = node_pos.size();
  const std::size_t g_node = s_node + 1;
  WeightedGraph g(node_pos.size() + 2);
  auto link_triangle = [&](int t, std::size_t extra, Vec2 extra_pos) {
    int ids[3];
    for (int s = 0; s < 3; ++s) {
      ids[s] = node_of[static_cast<std::size_t>(t) * 3 + static_cast<std::size_t>(s)];
    }
    for (int a = 0; a < 3; ++a) {
      if (ids[a] < 0) continue;
      if (extra != SIZE_MAX) {
        boost::add_edge(extra, static_cast<std::size_t>(ids[a]),
                        distance(extra_pos, node_pos[static_cast<std::size_t>(ids[a])]), g);
      }
      for (int b = a + 1; b < 3 && extra == SIZE_MAX; ++b) {
        if (ids[b] < 0) continue;
        boost::add_edge(static_cast<std::size_t>(ids[a]), static_cast<std::size_t>(ids[b]),
                        distance(node_pos[static_cast<std::size_t>(ids[a])],
                                 node_pos[static_cast<std::size_t>(ids[b])]),
                        g);
      }
    }
  };
  for (std::size_t t = 0; t < tris.size(); ++t) link_triangle(static_cast<int>(t), SIZE_MAX, {});
  link_triangle(ts, s_node, start);
  link_triangle(tg, g_node, goal);
  const std::vector<std::size_t> nodes = dijkstra_path(g, s_node, g_node);
  if (nodes.empty()) return std::nullopt;

  // Portal nodes → the corridor of triangles. A path may touch a portal of the triangle it is
  // in without crossing it (ties); stepping back out of such a triangle undoes the crossing.
  std::vector<int> corridor{ts};
  for (std::size_t k = 1; k + 1 < nodes.size(); ++k) {
    const auto [a, b] = node_tris[nodes[k]];
    if (corridor.back() != a && corridor.back() != b) corridor.pop_back();
    const int cur = corridor.back();
    const int next = cur == a ? b : a;
    if (corridor.size() >= 2 && corridor[corridor.size() - 2] == next) {
      corridor.pop_back();
    } else {
      corridor.push_back(next);
    }
  }
  if (corridor.back() != tg && corridor.size() >= 2 && corridor[corridor.size() - 2] == tg) {
    corridor.pop_back();
  }
  if (corridor.back() != tg) return std::nullopt;  // cannot happen for a connected mesh

  std::vector<std::pair<Vec2, Vec2>> portals{{start, start}};
  for (std::size_t k = 0; k + 1 < corridor.size(); ++k) {
    portals.push_back(portal(mesh, corridor[k], side_towards(mesh, corridor[k], corridor[k + 1])));
  }
  portals.emplace_back(goal, goal);
  return funnel(portals);
}

}  // namespace tsd::planning
