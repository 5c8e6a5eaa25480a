// make_warehouse: writes maps/warehouse.yaml and maps/warehouse.pgm, a warehouse floor as a SLAM
// run would leave it in ROS map_server format: 0.05 m cells, the building turned 2° against
// the grid (so every wall is a pixel staircase), walls, back-to-back rack rows seen only from
// their aisles (occupied faces, unknown inside), pillars, a loading bay, an office with a door
// too narrow for the pallet and one it passes only lengthwise, sensor specks, and unknown space
// outside the walls.
// Usage: make_warehouse OUT.yaml   (deterministic: the same bytes every run)

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "tsd/core/atomic_file.hpp"
#include "tsd/geometry/occupancy_grid.hpp"

using namespace tsd;
using namespace tsd::geometry;

namespace {

constexpr double kCell = 0.05;                          // m
constexpr double kTurn = 2.0 * 3.14159265358979 / 180;  // rad, the building against the grid
constexpr double kWall = 0.25;                          // m, wall thickness

/// The layout is drawn in the building's frame (x east along the 30 m front, y north); the map
/// frame is that turned by kTurn about the origin.
Vec2 turned(Vec2 p) {
  return {std::cos(kTurn) * p.x - std::sin(kTurn) * p.y,
          std::sin(kTurn) * p.x + std::cos(kTurn) * p.y};
}

PolygonData box(double x0, double y0, double x1, double y1) {
  PolygonData p;
  p.outer = {turned({x0, y0}), turned({x1, y0}), turned({x1, y1}), turned({x0, y1})};
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_warehouse OUT.yaml\n");
    return 64;
  }
  OccupancyGrid g;
  g.resolution_m = kCell;
  g.origin = {{-3.0, -7.0}, 0.0};
  g.width = 740;    // 37 m
  g.height = 1160;  // 58 m
  g.cells.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height),
                 kCellUnknown);

  // The hall 30 × 48 m and the loading bay 10 × 4 m on its south side, inside walls.
  fill_polygon(g, box(-kWall, -kWall, 30 + kWall, 48 + kWall), kCellOccupied);
  fill_polygon(g, box(10 - kWall, -4 - kWall, 20 + kWall, 0), kCellOccupied);
  fill_polygon(g, box(0, 0, 30, 48), kCellFree);
  fill_polygon(g, box(10, -4, 20, 0.01), kCellFree);
  // Four double rack rows along y, 2.4 m deep with 3.2 m aisles, cut by a cross aisle; the
  // scanner sees their faces, never their inside.
  for (double x0 : {3.5, 9.1, 14.7, 20.3}) {
    for (auto [y0, y1] : {std::pair{8.0, 23.0}, std::pair{26.0, 40.0}}) {
      fill_polygon(g, box(x0, y0, x0 + 2.4, y1), kCellOccupied);
      fill_polygon(g, box(x0 + 0.1, y0 + 0.1, x0 + 2.3, y1 - 0.1), kCellUnknown);
    }
  }
  // Pillars, 0.4 m square.
  for (Vec2 p : {Vec2{7.5, 4.0}, Vec2{22.5, 4.0}, Vec2{7.5, 44.0}, Vec2{15.0, 44.0},
                 Vec2{22.5, 44.0}, Vec2{28.0, 24.5}}) {
    fill_polygon(g, box(p.x - 0.2, p.y - 0.2, p.x + 0.2, p.y + 0.2), kCellOccupied);
  }
  // An office in the north-east corner, 5 × 6 m. Its west door is 0.9 m wide: the robot fits,
  // the pallet does not. Its south door is 1.1 m wide: the pallet goes through it lengthwise
  // (--method footprint), not as a disc.
  fill_polygon(g, box(25.0, 42.0, 30.0, 42.15), kCellOccupied);
  fill_polygon(g, box(25.0, 42.0, 25.15, 48.0), kCellOccupied);
  fill_polygon(g, box(25.0, 44.0, 25.15, 44.9), kCellFree);
  fill_polygon(g, box(27.2, 42.0, 28.3, 42.15), kCellFree);
  // Sensor specks: single cells and 2 × 2 blobs scattered over the free floor.
  std::mt19937 rng(2023);
  std::uniform_int_distribution<int> cx(0, g.width - 2);
  std::uniform_int_distribution<int> cy(0, g.height - 2);
  for (int placed = 0; placed < 300;) {
    const int x = cx(rng);
    const int y = cy(rng);
    if (g.at(x, y) != kCellFree) continue;
    const int size = placed % 3 == 0 ? 2 : 1;
    for (int dy = 0; dy < size; ++dy) {
      for (int dx = 0; dx < size; ++dx) {
        g.at(x + dx, y + dy) = kCellOccupied;
      }
    }
    ++placed;
  }

  const std::string yaml = argv[1];
  const std::string image = std::filesystem::path(yaml).stem().string() + ".pgm";
  // Start in the loading bay, goal in the north-west corner, behind the racks.
  auto mm = [](Vec2 p) {
    return Vec2{std::round(p.x * 1000) / 1000, std::round(p.y * 1000) / 1000};
  };
  write_files_atomic(
      occupancy_grid_files(g, yaml, image, mm(turned({15.0, -2.0})), mm(turned({1.75, 44.0}))));
  return 0;
}
