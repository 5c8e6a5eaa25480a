#pragma once
// Reading and writing maps as WKT. Parsing and validation go through the GEOS C API, so the
// reasons users see are the ones shapely and PostGIS give ("Self-intersection at (5 5)").

#include <optional>
#include <string>
#include <string_view>

#include "tsd/geometry/grid_vectorise.hpp"
#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// Parses a map from WKT (CONTRACTS.md: POLYGON, MULTIPOLYGON, or GEOMETRYCOLLECTION of
/// polygons and two POINTs, start then goal). Rings are normalised (outer counter-clockwise,
/// holes clockwise) and repeated consecutive vertices dropped. `source` names the input in errors.
/// Throws Error(kInvalidData) with the GEOS reason and location for anything else: empty text,
/// bad or truncated WKT, unclosed or self-crossing rings, non-finite coordinates, other types.
/// Complexity: O(n log n) in the number of vertices (GEOS validity check).
Map parse_map_wkt(std::string_view wkt, const std::string& source);

/// How a map file is read: for occupancy grids, how they are cleaned and which region is kept.
struct MapReadOptions {
  GridVectoriseConfig grid;
  std::optional<Vec2> start;  ///< m, --start: a grid keeps the free region holding it
  std::optional<Vec2> goal;   ///< m, --goal
};

/// True when `path` names a ROS map_server map (ends in .yaml or .yml); WKT otherwise.
bool is_grid_map(const std::string& path);

/// Reads a map file: WKT, or a map_server map.yaml whose grid is vectorised (vectorise_grid,
/// with options.start/goal, else the YAML's own start/goal). Throws Error(kNoInput) when a file
/// cannot be read, Error(kInvalidData) naming the file for malformed content.
Map read_map_file(const std::string& path, const MapReadOptions& options = {});

/// Writes a map as WKT: a GEOMETRYCOLLECTION when it has start and goal, else a POLYGON or
/// MULTIPOLYGON. Coordinates round-trip exactly through parse_map_wkt.
std::string to_wkt(const Map& map);

}  // namespace tsd::geometry
