#pragma once
// An occupancy grid made into the polygon map tsd plans and simulates in: the free region the
// start is in, its walls and obstacles as rings in the map frame, metres.

#include <optional>
#include <string>

#include "tsd/geometry/map.hpp"
#include "tsd/geometry/occupancy_grid.hpp"

namespace tsd::geometry {

/// How a grid is cleaned before it is traced (the defaults are in docs/maps.md).
struct GridVectoriseConfig {
  /// m: obstacles (blobs of occupied and unknown cells) whose bounding box fits in a square this
  /// wide are dropped as sensor specks (≥ 0; 0 keeps every obstacle).
  double min_obstacle_m = 0.1;
  /// m: free space narrower than this is closed (regions are where a disc this wide can move;
  /// docs/maps.md): the robot, 0.306 m wide, cannot pass it (≥ 0; 0 closes nothing; at most
  /// 255 cells of the map).
  double min_gap_m = 0.31;
  /// m: the traced walls are simplified (topology kept) and move by at most this; pixel
  /// staircases within it become straight walls (≥ 0; 0 keeps the staircases).
  double tolerance_m = 0.075;

  /// Throws Error(kUsage) naming the field, its value and the rule.
  void validate() const;
};

/// Where a start or goal point came from, for the error kind and the message.
struct GridPoint {
  Vec2 p;                  ///< m, map frame
  bool from_flag = false;  ///< given on the command line (kUsage) rather than in the file
};

/// Traces `grid`'s free cells (value 0; occupied and unknown are walls) into a map. Cells are
/// cleaned by `config` (specks dropped, then narrow gaps closed); the free region holding
/// `start` is kept (the map's first part), or the largest when no start is given; when `goal`
/// lies in another free region that region is kept too, as a second part, so planning answers
/// "no route" naming both. Rings follow the cells' edges exactly, then are simplified within
/// config.tolerance_m. The map's start and goal are the given points.
/// Throws Error (kUsage for flag points, kInvalidData otherwise) when start or goal lies
/// outside the grid, on a cell that is not free, or on free space the cleaning closed; and
/// kInvalidData when the grid has no free cell or traces into more than kMaxMapVertices;
/// kUsage for a min_gap_m of more than 255 cells. Complexity: O(cells × the disc's width) for
/// the cleaning, then O(n log n) in the runs of cells traced.
Map vectorise_grid(const OccupancyGrid& grid, const GridVectoriseConfig& config,
                   std::optional<GridPoint> start, std::optional<GridPoint> goal);

}  // namespace tsd::geometry
