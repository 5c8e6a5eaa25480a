#pragma once
// Reading and writing maps as WKT. Parsing and validation go through the GEOS C API, so the
// reasons users see are the ones shapely and PostGIS give ("Self-intersection at (5 5)").

#include <string>
#include <string_view>

#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// Parses a map from WKT (CONTRACTS.md: POLYGON, MULTIPOLYGON, or GEOMETRYCOLLECTION of
/// polygons and two POINTs, start then goal). Rings are normalised (outer counter-clockwise,
/// holes clockwise) and repeated consecutive vertices dropped. `source` names the input in errors.
/// Throws Error(kInvalidData) with the GEOS reason and location for anything else: empty text,
/// bad or truncated WKT, unclosed or self-crossing rings, non-finite coordinates, other types.
/// Complexity: O(n log n) in the number of vertices (GEOS validity check).
Map parse_map_wkt(std::string_view wkt, const std::string& source);

/// Reads and parses a map file. Throws Error(kNoInput) when it cannot be read.
Map read_map_file(const std::string& path);

/// Writes a map as WKT: a GEOMETRYCOLLECTION when it has start and goal, else a POLYGON or
/// MULTIPOLYGON. Coordinates round-trip exactly through parse_map_wkt.
std::string to_wkt(const Map& map);

}  // namespace tsd::geometry
