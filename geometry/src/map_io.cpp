#include "tsd/geometry/map_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "geos_context.hpp"
#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"

namespace tsd::geometry {
namespace {

using detail::GeomPtr;
using detail::GeosContext;

[[noreturn]] void fail(const std::string& source, const std::string& why) {
  throw Error(ErrorKind::kInvalidData, source, "invalid map: " + why);
}

/// Deeper nesting than any map needs; GEOS's recursive reader would overflow the stack on
/// tens of thousands of levels.
constexpr int kMaxNesting = 32;
/// WKT longer than this is refused before it is read: kMaxMapVertices coordinates need less.
constexpr std::size_t kMaxWktBytes = 100'000'000;
/// Coordinates beyond this are not a floor plan in metres, and distances there lose precision.
constexpr double kMaxCoordinate = 1e6;

/// Checks what GEOS's reader does not: nesting depth, and text after the geometry.
void check_structure(std::string_view wkt, const std::string& source) {
  int depth = 0;
  std::size_t end = std::string_view::npos;
  for (std::size_t i = 0; i < wkt.size() && end == std::string_view::npos; ++i) {
    if (wkt[i] == '(') {
      if (++depth > kMaxNesting) {
        fail(source, fmt::format("parentheses nested deeper than {} levels", kMaxNesting));
      }
    } else if (wkt[i] == ')') {
      if (--depth == 0) end = i + 1;
    }
  }
  if (end != std::string_view::npos) {
    const std::size_t rest = wkt.find_first_not_of(" \t\r\n;", end);
    if (rest != std::string_view::npos) {
      fail(source, fmt::format("unexpected text after the geometry at character {}: '{}'", rest + 1,
                               wkt.substr(rest, std::min<std::size_t>(20, wkt.size() - rest))));
    }
  }
}

void check_coordinate(double x, double y, const std::string& source, const std::string& where) {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    fail(source, fmt::format("non-finite coordinate ({} {}) at {}", x, y, where));
  }
  if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate) {
    fail(source, fmt::format("coordinate ({:.6g} {:.6g}) at {} is beyond {:g} m", x, y, where,
                             kMaxCoordinate));
  }
}

/// Reads a GEOS ring into a Ring: closing vertex and repeated consecutive vertices dropped.
Ring read_ring(GeosContext& ctx, const GEOSGeometry* ring, const std::string& source,
               const std::string& where) {
  const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(ctx.get(), ring);
  unsigned int n = 0;
  GEOSCoordSeq_getSize_r(ctx.get(), seq, &n);
  Ring out;
  out.reserve(n);
  for (unsigned int i = 0; i < n; ++i) {
    double x = 0.0;
    double y = 0.0;
    GEOSCoordSeq_getXY_r(ctx.get(), seq, i, &x, &y);
    check_coordinate(x, y, source, fmt::format("vertex {} of {}", i, where));
    const Vec2 p{x, y};
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  }
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

PolygonData read_polygon(GeosContext& ctx, const GEOSGeometry* poly, const std::string& source,
                         std::size_t part) {
  PolygonData data;
  const std::string where = fmt::format("polygon {}", part);
  data.outer = read_ring(ctx, GEOSGetExteriorRing_r(ctx.get(), poly), source, where + " shell");
  if (signed_area(data.outer) < 0) std::reverse(data.outer.begin(), data.outer.end());
  const int holes = GEOSGetNumInteriorRings_r(ctx.get(), poly);
  for (int h = 0; h < holes; ++h) {
    const GEOSGeometry* hole = GEOSGetInteriorRingN_r(ctx.get(), poly, h);
    if (GEOSisEmpty_r(ctx.get(), hole) == 1) continue;  // "EMPTY": valid, and no obstacle
    Ring ring = read_ring(ctx, hole, source, fmt::format("{} hole {}", where, h + 1));
    if (signed_area(ring) > 0) std::reverse(ring.begin(), ring.end());
    data.holes.push_back(std::move(ring));
  }
  return data;
}

/// GEOS's own validity reason and location, as shapely's explain_validity prints them.
void check_valid(GeosContext& ctx, const GEOSGeometry* g, const std::string& source) {
  char* reason = nullptr;
  GEOSGeometry* location = nullptr;
  const char valid = GEOSisValidDetail_r(ctx.get(), g, 0, &reason, &location);
  if (valid == 1) return;
  std::string why = reason != nullptr ? reason : ctx.take_error();
  if (location != nullptr) {
    double x = 0.0;
    double y = 0.0;
    GEOSGeomGetX_r(ctx.get(), location, &x);
    GEOSGeomGetY_r(ctx.get(), location, &y);
    why += fmt::format(" at ({} {})", x, y);
    GEOSGeom_destroy_r(ctx.get(), location);
  }
  if (reason != nullptr) GEOSFree_r(ctx.get(), reason);
  fail(source, why.empty() ? "invalid geometry" : why);
}

void add_polygons(GeosContext& ctx, const GEOSGeometry* g, const std::string& source, Map& map) {
  const int type = GEOSGeomTypeId_r(ctx.get(), g);
  if (type == GEOS_POLYGON) {
    if (GEOSisEmpty_r(ctx.get(), g) == 1) fail(source, "the polygon is empty");
    map.parts.push_back(read_polygon(ctx, g, source, map.parts.size()));
  } else if (type == GEOS_MULTIPOLYGON) {
    for (int i = 0, n = GEOSGetNumGeometries_r(ctx.get(), g); i < n; ++i) {
      add_polygons(ctx, GEOSGetGeometryN_r(ctx.get(), g, i), source, map);
    }
  } else {
    char* name = GEOSGeomType_r(ctx.get(), g);
    const std::string type_name = name != nullptr ? name : "geometry";
    GEOSFree_r(ctx.get(), name);
    fail(source, type_name +
                     " is not a polygon: a map is a POLYGON, a MULTIPOLYGON, or a "
                     "GEOMETRYCOLLECTION of polygons with a start and a goal POINT");
  }
}

Vec2 read_point(GeosContext& ctx, const GEOSGeometry* g, const std::string& source) {
  if (GEOSisEmpty_r(ctx.get(), g) == 1) fail(source, "POINT EMPTY cannot be a start or goal");
  double x = 0.0;
  double y = 0.0;
  GEOSGeomGetX_r(ctx.get(), g, &x);
  GEOSGeomGetY_r(ctx.get(), g, &y);
  check_coordinate(x, y, source, "a POINT");
  return {x, y};
}

}  // namespace

Map parse_map_wkt(std::string_view wkt, const std::string& source) {
  if (wkt.find_first_not_of(" \t\r\n") == std::string_view::npos) fail(source, "the file is empty");
  if (wkt.find('\0') != std::string_view::npos) fail(source, "the file is not text (NUL byte)");
  if (const std::size_t first = wkt.find_first_not_of(" \t\r\n");
      first != std::string_view::npos && wkt[first] == '{') {
    fail(source,
         "this looks like JSON (GeoJSON?): tsd reads maps as WKT or as a ROS map_server "
         "map.yaml (docs/maps.md); ogr2ogr -f CSV -lco GEOMETRY=AS_WKT writes WKT");
  }
  if (wkt.size() > kMaxWktBytes) {
    throw Error(ErrorKind::kInvalidData, source,
                fmt::format("map too large: {} bytes of WKT, more than the {} tsd reads",
                            wkt.size(), kMaxWktBytes));
  }
  check_structure(wkt, source);
  GeosContext ctx;
  GEOSWKTReader* reader = GEOSWKTReader_create_r(ctx.get());
  const std::string text(wkt);
  GeomPtr geom(GEOSWKTReader_read_r(ctx.get(), reader, text.c_str()), {ctx.get()});
  GEOSWKTReader_destroy_r(ctx.get(), reader);
  if (!geom) {
    const std::string e = ctx.take_error();
    fail(source, e.empty() ? "not WKT" : e);
  }

  if (const int n = GEOSGetNumCoordinates_r(ctx.get(), geom.get());
      n > static_cast<int>(kMaxMapVertices)) {
    throw Error(ErrorKind::kInvalidData, source,
                fmt::format("map too large: {} coordinates, more than the {} tsd plans in", n,
                            kMaxMapVertices));
  }
  Map map;
  std::vector<const GEOSGeometry*> points;
  if (GEOSGeomTypeId_r(ctx.get(), geom.get()) == GEOS_GEOMETRYCOLLECTION) {
    for (int i = 0, n = GEOSGetNumGeometries_r(ctx.get(), geom.get()); i < n; ++i) {
      const GEOSGeometry* member = GEOSGetGeometryN_r(ctx.get(), geom.get(), i);
      if (GEOSGeomTypeId_r(ctx.get(), member) == GEOS_POINT) {
        points.push_back(member);
      } else {
        add_polygons(ctx, member, source, map);
        check_valid(ctx, member, source);
      }
    }
    if (points.size() != 0 && points.size() != 2) {
      fail(source, fmt::format("GEOMETRYCOLLECTION has {} POINT(s); expected 2 (start, then goal) "
                               "or none",
                               points.size()));
    }
  } else {
    add_polygons(ctx, geom.get(), source, map);
    check_valid(ctx, geom.get(), source);
  }
  if (map.parts.empty()) fail(source, "no polygon in the map");
  if (points.size() == 2) {
    map.start = read_point(ctx, points[0], source);
    map.goal = read_point(ctx, points[1], source);
  }
  return map;
}

bool is_grid_map(const std::string& path) {
  auto ends = [&path](std::string_view e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".yaml") || ends(".yml");
}

Map read_map_file(const std::string& path, const MapReadOptions& options) {
  if (!is_grid_map(path)) {
    std::error_code ec;
    if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxWktBytes) {
      throw Error(ErrorKind::kInvalidData, path,
                  fmt::format("map too large: {} bytes of WKT, more than the {} tsd reads", size,
                              kMaxWktBytes));
    }
    return parse_map_wkt(read_file(path, kMaxWktBytes), path);
  }
  const MapYaml yaml = read_map_yaml(path);
  const OccupancyGrid grid = load_occupancy_grid(yaml, path);
  auto point = [](std::optional<Vec2> flag, std::optional<Vec2> file) -> std::optional<GridPoint> {
    if (flag) return GridPoint{*flag, true};
    if (file) return GridPoint{*file, false};
    return std::nullopt;
  };
  try {
    return vectorise_grid(grid, options.grid, point(options.start, yaml.start),
                          point(options.goal, yaml.goal));
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::kInvalidData && e.subject().empty()) {
      throw Error(e.kind(), path, e.what());
    }
    throw;
  }
}

namespace {

void append_ring(std::string& out, const Ring& r) {
  out += '(';
  for (std::size_t i = 0; i <= r.size(); ++i) {
    const Vec2 p = r[i % r.size()];
    out += fmt::format("{}{} {}", i == 0 ? "" : ", ", p.x, p.y);
  }
  out += ')';
}

void append_polygon(std::string& out, const PolygonData& poly) {
  out += '(';
  append_ring(out, poly.outer);
  for (const Ring& h : poly.holes) {
    out += ", ";
    append_ring(out, h);
  }
  out += ')';
}

}  // namespace

std::string to_wkt(const Map& map) {
  std::string body;
  if (map.parts.size() == 1) {
    body = "POLYGON ";
    append_polygon(body, map.parts[0]);
  } else {
    body = "MULTIPOLYGON (";
    for (std::size_t i = 0; i < map.parts.size(); ++i) {
      if (i > 0) body += ", ";
      append_polygon(body, map.parts[i]);
    }
    body += ')';
  }
  if (!map.start || !map.goal) return body;
  return fmt::format("GEOMETRYCOLLECTION ({}, POINT ({} {}), POINT ({} {}))", body, map.start->x,
                     map.start->y, map.goal->x, map.goal->y);
}

}  // namespace tsd::geometry
