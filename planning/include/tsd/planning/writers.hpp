#pragma once
// Output formats of tsdplan (CONTRACTS.md). Each returns the whole file as a string; the caller
// writes it atomically.

#include <string>

#include "tsd/planning/route.hpp"

namespace tsd::planning {

/// GeoJSON FeatureCollection with the kinds of CONTRACTS.md and the top-level "tsd" member.
std::string route_to_geojson(const Route& route);

/// A readable SVG: walls, free space, inner/outer vertices, midpoints, sub-task squares, route,
/// numbered sub-goals, start, goal, scale bar and legend. Plain SVG 1.1 (renders the same in a
/// browser and rsvg-convert).
std::string route_to_svg(const Route& route);

/// The route as a ROS 2 nav2 route-server graph (GeoJSON nodes and edges, frame "map", m).
std::string route_to_nav2_graph(const Route& route);

/// One summary line: {"subgoals":n,"length_m":L,"plan_ms":t,"method":"..."}.
std::string route_summary_json(const Route& route, double plan_ms);

}  // namespace tsd::planning
