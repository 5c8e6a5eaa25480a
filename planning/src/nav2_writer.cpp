// The route as a graph file for the ROS 2 Nav2 Route Server (package nav2_route, plugin
// nav2_route::GeoJsonGraphFileLoader as on ros-navigation/navigation2 `main` in 2025; the
// package is released for Jazzy and Kilted, whose API docs list the same loader). Followed:
//  - nav2_route/README.md, "File Formats": node and edge ids unique across both; edges carry
//    `startid` and `endid`; nodes carry `coordinates` and should carry `frame`; `cost` and
//    `overridable` are recommended; anything else goes under `metadata`.
//  - nav2_route/src/plugins/graph_file_loaders/geojson_graph_file_loader.cpp: Point features are
//    nodes (properties.id, optional properties.frame, geometry.coordinates[0..1]);
//    MultiLineString (or LineString) features are edges (properties.id, startid, endid, optional
//    cost, overridable, metadata, operations); edges are directional, start → end.
//  - nav2_route/graphs/aws_graph.geojson and the GeoJsonGraphFileSaver: top-level "type":
//    "FeatureCollection", "name": "graph", "crs" {"type": "name", "properties": {"name":
//    "urn:ogc:def:crs:EPSG::3857"}}, then "features"; one feature per line; edge geometry
//    [[[x0, y0], [x1, y1]]]. The crs member is the samples' (geojson_crs.hpp; the route GeoJSON
//    declares the same): the loader ignores it and the coordinates are metres in the frame
//    named by each node's "frame".

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geojson_crs.hpp"
#include "tsd/planning/writers.hpp"

namespace tsd::planning {
namespace {

using Json = nlohmann::ordered_json;

// Same micrometre rounding as the GeoJSON output, so both files name the same points.
double metres(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;
}

Json position(Vec2 p) {
  return Json::array({metres(p.x), metres(p.y)});
}

Json node_feature(std::size_t id, Vec2 p, Json metadata) {
  Json props = Json::object();
  props["id"] = id;
  props["frame"] = "map";
  props["metadata"] = std::move(metadata);
  return Json{{"type", "Feature"},
              {"properties", std::move(props)},
              {"geometry", {{"type", "Point"}, {"coordinates", position(p)}}}};
}

Json edge_feature(std::size_t id, std::size_t from, std::size_t to, Vec2 a, Vec2 b) {
  Json props = Json::object();
  props["id"] = id;
  props["startid"] = from;
  props["endid"] = to;
  // The leg length is what the default DistanceScorer would compute; writing it lets the graph be
  // used without scorers, and overridable leaves scorers (costmap, penalties) free to re-score.
  props["cost"] = metres(distance(a, b));
  props["overridable"] = true;
  return Json{{"type", "Feature"},
              {"properties", std::move(props)},
              {"geometry",
               {{"type", "MultiLineString"},
                {"coordinates", Json::array({Json::array({position(a), position(b)})})}}}};
}

}  // namespace

std::string route_to_nav2_graph(const Route& route) {
  const std::vector<Vec2> nodes = route.polyline();
  std::vector<Json> features;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Json meta = Json::object();
    if (i == 0) {
      meta["kind"] = "start";
    } else {
      meta["kind"] = i + 1 == nodes.size() ? "goal" : "subgoal";
      meta["subgoal_index"] = i - 1;  // the "index" of the same point in tsdplan's GeoJSON
    }
    features.push_back(node_feature(i, nodes[i], std::move(meta)));
  }
  // Forward edges only: the pallet is pushed, so the route cannot be run backwards. Edge ids
  // follow the node ids because nav2 requires ids unique across nodes and edges.
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    features.push_back(edge_feature(nodes.size() + i, i, i + 1, nodes[i], nodes[i + 1]));
  }

  std::string out = std::string("{\"type\":\"FeatureCollection\",\"name\":\"graph\",\"crs\":") +
                    detail::kGeoJsonCrs + ",\"features\":[\n";
  for (std::size_t i = 0; i < features.size(); ++i) {
    out += features[i].dump();
    out += i + 1 < features.size() ? ",\n" : "\n";
  }
  out += "]}\n";
  return out;
}

}  // namespace tsd::planning
