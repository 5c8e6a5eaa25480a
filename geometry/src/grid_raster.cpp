// Grids drawn from polygons, and written as map_server files: for tests, the map generator
// and the benchmarks.

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tsd/geometry/occupancy_grid.hpp"

namespace tsd::geometry {

void fill_polygon(OccupancyGrid& grid, const PolygonData& poly, std::int8_t value) {
  // Even–odd scanlines through the cell centres of each row, in the grid frame.
  std::vector<Ring> rings;
  for (std::size_t r = 0; r < poly.ring_count(); ++r) {
    Ring ring;
    for (Vec2 p : poly.ring(r)) ring.push_back(grid.to_grid(p));
    rings.push_back(std::move(ring));
  }
  std::vector<double> xs;
  for (int row = 0; row < grid.height; ++row) {
    const double y = row + 0.5;
    xs.clear();
    for (const Ring& ring : rings) {
      for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const Vec2 a = ring[i];
        const Vec2 b = ring[(i + 1) % n];
        if ((a.y <= y) != (b.y <= y)) xs.push_back(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      const int c0 = std::max(0, static_cast<int>(std::ceil(xs[i] - 0.5)));
      const int c1 = std::min(grid.width - 1, static_cast<int>(std::floor(xs[i + 1] - 0.5)));
      for (int c = c0; c <= c1; ++c) {
        grid.at(c, row) = value;
      }
    }
  }
}

OccupancyGrid rasterise_map(const Map& map, double resolution_m, double margin_m) {
  const Box box = bounding_box(map);
  OccupancyGrid g;
  g.resolution_m = resolution_m;
  g.origin = {{box.min.x - margin_m, box.min.y - margin_m}, 0.0};
  g.width = static_cast<int>(std::ceil((box.max.x - box.min.x + 2 * margin_m) / resolution_m));
  g.height = static_cast<int>(std::ceil((box.max.y - box.min.y + 2 * margin_m) / resolution_m));
  g.cells.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height),
                 kCellOccupied);
  for (const PolygonData& part : map.parts) fill_polygon(g, part, kCellFree);
  return g;
}

std::vector<OutputFile> occupancy_grid_files(const OccupancyGrid& grid,
                                             const std::string& yaml_path,
                                             const std::string& image_name,
                                             std::optional<Vec2> start, std::optional<Vec2> goal) {
  cv::Mat img(grid.height, grid.width, CV_8U);
  for (int y = 0; y < grid.height; ++y) {
    auto* row = img.ptr<unsigned char>(grid.height - 1 - y);
    for (int x = 0; x < grid.width; ++x) {
      const std::int8_t v = grid.at(x, y);
      row[x] = v == kCellFree ? 254 : v == kCellUnknown ? 205 : 0;
    }
  }
  std::vector<unsigned char> bytes;
  cv::imencode(".pgm", img, bytes);
  std::string yaml = fmt::format(
      "image: {}\nmode: trinary\nresolution: {}\norigin: [{}, {}, {}]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
      image_name, grid.resolution_m, grid.origin.p.x, grid.origin.p.y, grid.origin.theta);
  if (start) yaml += fmt::format("start: [{}, {}]\n", start->x, start->y);
  if (goal) yaml += fmt::format("goal: [{}, {}]\n", goal->x, goal->y);
  const std::filesystem::path image_path =
      std::filesystem::path(yaml_path).parent_path() / image_name;
  return {{image_path.string(), std::string(bytes.begin(), bytes.end())}, {yaml_path, yaml}};
}

}  // namespace tsd::geometry
