#pragma once
// An occupancy grid as ROS's nav_msgs/OccupancyGrid holds it, and the ROS map_server files it
// comes from: a map.yaml naming an image (PGM or PNG), read exactly as nav2's map_server reads
// them (nav2_map_server/src/map_io.cpp: loadMapYaml, loadMapFromFile).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/pose.hpp"
#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// How pixel values become occupancy (map_server's `mode`).
enum class GridMode {
  kTrinary,  ///< occupied (100), free (0) or unknown (−1) by the two thresholds
  kScale,    ///< as trinary, but values between the thresholds scale to 1..99; alpha < 1 unknown
  kRaw,      ///< the grey value itself (0..100; above 100 unknown)
};

/// Cell values of nav_msgs/OccupancyGrid.
inline constexpr std::int8_t kCellFree = 0;
inline constexpr std::int8_t kCellOccupied = 100;
inline constexpr std::int8_t kCellUnknown = -1;

/// Grids larger than this are refused before their image is decoded (tracing holds about 13
/// bytes per cell: the grid, masks and OpenCV's 4-byte labels): e.g. 10,000 × 10,000 cells,
/// 500 m × 500 m at 5 cm.
inline constexpr std::int64_t kMaxGridCells = 100'000'000;

/// The fields of a map.yaml (nav2's LoadParameters), validated.
struct MapYaml {
  std::string image;              ///< the image's path, resolved against the YAML's folder
  double resolution_m = 0.05;     ///< m per cell (> 0)
  Pose origin;                    ///< map-frame pose of the lower-left corner of cell (0, 0)
  bool negate = false;            ///< white is occupied and black free
  double occupied_thresh = 0.65;  ///< occupancy above this is occupied ([0, 1])
  double free_thresh = 0.196;     ///< occupancy below this is free ([0, 1], < occupied_thresh)
  GridMode mode = GridMode::kTrinary;
  std::optional<Vec2> start;  ///< m, tsd's own optional `start: [x, y]` (nav2 ignores it)
  std::optional<Vec2> goal;   ///< m, tsd's own optional `goal: [x, y]`
};

/// A grid: `cells` row by row from the bottom row (y up), as nav_msgs/OccupancyGrid, so cell
/// (x, y) covers [x, x + 1) × [y, y + 1) cells from the origin.
struct OccupancyGrid {
  int width = 0;   ///< cells
  int height = 0;  ///< cells
  double resolution_m = 0.05;
  Pose origin;  ///< map-frame pose of the lower-left corner of cell (0, 0)
  std::vector<std::int8_t> cells;

  std::int8_t at(int x, int y) const { return cells[index(x, y)]; }
  std::int8_t& at(int x, int y) { return cells[index(x, y)]; }
  /// Row-major index of cell (x, y).
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
  /// A point of the grid frame (cells, from the origin's corner) in the map frame, m.
  Vec2 to_map(Vec2 grid) const;
  /// A map-frame point in the grid frame (cells).
  Vec2 to_grid(Vec2 map) const;
};

/// Reads and checks a map.yaml as nav2's loadMapYaml does (image, resolution, origin,
/// free_thresh, occupied_thresh, negate as 0/1 or true/false, mode optional, default trinary),
/// plus tsd's optional start and goal. Throws Error: kNoInput when the file cannot be read,
/// kInvalidData naming the file and the field for text that is not YAML, a missing or
/// malformed field, a resolution ≤ 0 or not finite, thresholds outside [0, 1] or free ≥
/// occupied, an unknown mode.
MapYaml read_map_yaml(const std::string& path);

/// map_saver writes unknown cells as grey 205 (occupancy 50/255 ≈ 0.196). With a trinary
/// free_thresh above that (nav2's map_saver writes 0.25), nav2, and so tsd, read them as free
/// and plan through unexplored space: a warning saying so, or none.
std::optional<std::string> unknown_grey_warning(const MapYaml& yaml);

/// Loads the image a map.yaml names and thresholds it as nav2's loadMapFromFile does (the mean
/// of the colour channels, in trinary mode with the alpha channel averaged in; 8- or 16-bit; a
/// binary PNM's maxval is its white). Throws Error: kNoInput for a missing image; kInvalidData
/// for one that is not a PGM/PPM/PBM, PNG or BMP image, is broken or empty, has more than
/// kMaxGridCells cells (checked from the header, before decoding), or spans more than 1e6 m.
OccupancyGrid load_occupancy_grid(const MapYaml& yaml, const std::string& yaml_path);

/// Sets every cell of `grid` whose centre lies in `poly` (map frame, even–odd over its rings) to
/// `value`. For tests and the map generator.
void fill_polygon(OccupancyGrid& grid, const PolygonData& poly, std::int8_t value);

/// A grid of `map`: a cell is free when its centre is in the free space, occupied otherwise;
/// `margin_m` of occupied cells around the map's bounding box. Origin yaw 0. For tests and
/// the map generator.
OccupancyGrid rasterise_map(const Map& map, double resolution_m, double margin_m);

/// The map_server files of `grid`: `yaml_path` and, beside it, `image_name` (a trinary PGM as
/// nav2's map_saver writes it: free 254, occupied 0, unknown 205; thresholds 0.65 / 0.196),
/// with `start` and `goal` when given.
std::vector<OutputFile> occupancy_grid_files(const OccupancyGrid& grid,
                                             const std::string& yaml_path,
                                             const std::string& image_name,
                                             std::optional<Vec2> start, std::optional<Vec2> goal);

}  // namespace tsd::geometry
