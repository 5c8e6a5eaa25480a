// GeoJSON (RFC 7946) output of tsdplan and the one-line --json summary; the kinds and members
// are those of CONTRACTS.md (section tsdplan).

#include <cassert>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geojson_crs.hpp"
#include "tsd/core/version.hpp"
#include "tsd/planning/writers.hpp"

namespace tsd::planning {
namespace {

// ordered_json keeps members in insertion order, so "type" leads each object as GeoJSON readers
// expect and the summary line keeps the order CONTRACTS.md spells out.
using Json = nlohmann::ordered_json;

// Rounding to a micrometre makes the output byte-identical across runs and platforms that differ
// only in the last bits, and keeps it short: nlohmann prints the shortest decimal that reads back
// to the same double, so 2.5 is written "2.5". Dividing by the exact integer `per_unit` (rather
// than multiplying by the inexact 1e-6) gives the double nearest the rounded decimal, so no tail
// of 9s appears.
double round_to(double v, double per_unit) {
  const double r = std::round(v * per_unit) / per_unit;
  return r == 0.0 ? 0.0 : r;  // never "-0.0"
}
double metres(double v) {
  return round_to(v, 1e6);
}

Json position(Vec2 p) {
  return Json::array({metres(p.x), metres(p.y)});
}

[[maybe_unused]] double signed_area(const Ring& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    twice += cross(ring[i], ring[(i + 1) % ring.size()]);
  }
  return 0.5 * twice;
}

// Rings are stored open (tsd::Ring); GeoJSON wants the first position repeated at the end.
Json closed_ring(const Ring& ring) {
  Json out = Json::array();
  for (const Vec2& p : ring) {
    out.push_back(position(p));
  }
  if (!ring.empty()) {
    out.push_back(position(ring.front()));
  }
  return out;
}

Json feature(const char* kind, Json geometry, Json properties = Json::object()) {
  Json props = Json::object();
  props["kind"] = kind;
  for (auto& [key, value] : properties.items()) {
    props[key] = std::move(value);
  }
  Json f = Json::object();
  f["type"] = "Feature";
  f["properties"] = std::move(props);
  f["geometry"] = std::move(geometry);
  return f;
}

Json point_geometry(Vec2 p) {
  return Json{{"type", "Point"}, {"coordinates", position(p)}};
}

Json workspace_feature(const geometry::PolygonData& poly) {
  // Route::workspace is normalised by the planner; the writer relies on it rather than reversing
  // rings, which would break the (ring, index) references of the vertex features.
  assert(signed_area(poly.outer) > 0.0 && "workspace outer ring must be counter-clockwise");
  Json rings = Json::array({closed_ring(poly.outer)});
  for (const Ring& hole : poly.holes) {
    assert(signed_area(hole) < 0.0 && "workspace holes must be clockwise");
    rings.push_back(closed_ring(hole));
  }
  return feature("workspace", Json{{"type", "Polygon"}, {"coordinates", std::move(rings)}});
}

// The paper's sub-task space: an SLE of side L_env = 2·L_max^w centred on the sub-goal.
Json subtask_space_feature(Vec2 c, double lmax, std::size_t index) {
  const Ring square = {{c.x - lmax, c.y - lmax},
                       {c.x + lmax, c.y - lmax},
                       {c.x + lmax, c.y + lmax},
                       {c.x - lmax, c.y + lmax}};
  return feature("subtask_space",
                 Json{{"type", "Polygon"}, {"coordinates", Json::array({closed_ring(square)})}},
                 Json{{"index", index}});
}

Json route_feature(const Route& route) {
  Json line = Json::array();
  for (const Vec2& p : route.polyline()) {
    line.push_back(position(p));
  }
  return feature("route", Json{{"type", "LineString"}, {"coordinates", std::move(line)}},
                 Json{{"length_m", metres(route.length_m)},
                      {"lmax", metres(route.lmax_m)},
                      {"method", method_name(route.method)}});
}

const char* vertex_kind_name(geometry::VertexKind kind) {
  switch (kind) {
    case geometry::VertexKind::kInner:
      return "inner_vertex";
    case geometry::VertexKind::kOuter:
      return "outer_vertex";
    case geometry::VertexKind::kFlat:
      break;
  }
  return nullptr;
}

}  // namespace

std::string route_to_geojson(const Route& route) {
  // Features are listed bottom layer first, so viewers that draw in file order (geojson.io,
  // QGIS) show the points above the areas.
  std::vector<Json> features;
  if (route.workspace.outer.size() >= 3) {
    features.push_back(workspace_feature(route.workspace));
  }
  for (std::size_t i = 0; i < route.subgoals.size(); ++i) {
    features.push_back(subtask_space_feature(route.subgoals[i], route.lmax_m, i));
  }
  features.push_back(route_feature(route));
  for (const geometry::ClassifiedVertex& v : route.vertices) {
    const char* kind = vertex_kind_name(v.kind);
    if (kind == nullptr) {
      continue;  // flat vertices are neither kind and are not drawn
    }
    features.push_back(
        feature(kind, point_geometry(v.p), Json{{"ring", v.ring}, {"index", v.index}}));
  }
  for (std::size_t i = 0; i < route.midpoints.size(); ++i) {
    features.push_back(
        feature("midpoint", point_geometry(route.midpoints[i].p), Json{{"index", i}}));
  }
  if (!route.footprint_path.empty()) {
    // The pallet's centre every kFootprintPathStep at most, and its heading there; between two
    // the pallet moves straight and turns the shorter way (docs/cli.md).
    Json line = Json::array();
    Json headings = Json::array();
    for (const Pose& p : route.footprint_path) {
      line.push_back(position(p.p));
      headings.push_back(round_to(wrap_angle(p.theta), 1e6));
    }
    features.push_back(feature("footprint_path",
                               Json{{"type", "LineString"}, {"coordinates", std::move(line)}},
                               Json{{"headings_rad", std::move(headings)},
                                    {"length_m", metres(route.footprint_length_m)},
                                    {"width_m", metres(route.footprint_width_m)},
                                    {"margin_m", metres(route.footprint_margin_m)}}));
  }
  for (std::size_t i = 0; i < route.subgoals.size(); ++i) {
    Json props{{"index", i}};
    if (i < route.subgoal_headings.size() && std::isfinite(route.subgoal_headings[i])) {
      props["heading_rad"] = round_to(route.subgoal_headings[i], 1e6);
    }
    features.push_back(feature("subgoal", point_geometry(route.subgoals[i]), std::move(props)));
  }
  features.push_back(feature("start", point_geometry(route.start)));
  features.push_back(feature("goal", point_geometry(route.goal)));

  Json meta = Json::object();
  meta["version"] = tsd::version();
  meta["frame"] = "map";
  meta["units"] = "m";
  meta["lmax"] = metres(route.lmax_m);
  meta["method"] = method_name(route.method);
  meta["clearance_m"] = metres(route.clearance_m);

  // One feature per line: compact, yet a change to the route shows as a readable diff.
  std::string out = std::string("{\"type\":\"FeatureCollection\",\"crs\":") + detail::kGeoJsonCrs +
                    ",\"tsd\":" + meta.dump() + ",\"features\":[\n";
  for (std::size_t i = 0; i < features.size(); ++i) {
    out += features[i].dump();
    out += i + 1 < features.size() ? ",\n" : "\n";
  }
  out += "]}\n";
  return out;
}

std::string route_summary_json(const Route& route, double plan_ms) {
  Json line = Json::object();
  line["subgoals"] = route.subgoals.size();
  line["length_m"] = metres(route.length_m);
  line["plan_ms"] = round_to(plan_ms, 1e3);  // a microsecond is below the timer's noise
  line["method"] = method_name(route.method);
  return line.dump();
}

}  // namespace tsd::planning
