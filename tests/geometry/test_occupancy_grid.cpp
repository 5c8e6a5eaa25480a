#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "geos_context.hpp"
#include "geos_convert.hpp"
#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/grid_vectorise.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/geometry/occupancy_grid.hpp"

using namespace tsd;
using namespace tsd::geometry;

namespace {

namespace fs = std::filesystem;

/// A fresh folder per test, removed at the end.
class GridFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tsd_grid_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// Writes `yaml` as map.yaml beside `img` saved as `image` (skipped when img is empty).
  std::string write(const std::string& yaml, const cv::Mat& img = {},
                    const std::string& image = "map.pgm") const {
    if (!img.empty()) cv::imwrite(path(image), img);
    std::ofstream(path("map.yaml")) << yaml;
    return path("map.yaml");
  }
  static std::string yaml(const std::string& extra = "", const std::string& image = "map.pgm") {
    return "image: " + image + "\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
           "occupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
  }

  fs::path dir_;
};

std::vector<int> cells(const OccupancyGrid& g) {
  return {g.cells.begin(), g.cells.end()};
}

/// The Error reading `yaml_path` throws: its kind and message.
std::pair<ErrorKind, std::string> read_error(const std::string& yaml_path,
                                             const MapReadOptions& options = {}) {
  try {
    read_map_file(yaml_path, options);
  } catch (const Error& e) {
    return {e.kind(), std::string(e.subject()) + ": " + e.what()};
  }
  ADD_FAILURE() << "accepted " << yaml_path;
  return {ErrorKind::kInternal, ""};
}

}  // namespace

TEST_F(GridFiles, TrinaryThresholdsNegateAndRowOrderAsNav2) {
  // Row 0 of the image is the grid's top row; values: free 254, occupied 0, unknown 205, and a
  // mid grey 128 (occupancy 0.498).
  cv::Mat img = (cv::Mat_<unsigned char>(2, 4) << 254, 0, 205, 128, 254, 254, 254, 254);
  const std::string y = write(yaml(), img);
  const OccupancyGrid g = load_occupancy_grid(read_map_yaml(y), y);
  ASSERT_EQ(g.width, 4);
  ASSERT_EQ(g.height, 2);
  EXPECT_EQ(cells(g), (std::vector<int>{0, 0, 0, 0, 0, 100, -1, -1}));
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.5);
  EXPECT_EQ(g.to_map({0, 0}), (Vec2{1.0, 2.0}));

  const std::string neg = write(yaml("").replace(yaml("").find("negate: 0"), 9, "negate: true"), img);
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(neg), neg)),
            (std::vector<int>{100, 100, 100, 100, 100, 0, 100, -1}));

  std::string loose = yaml();
  loose.replace(loose.find("free_thresh: 0.196"), 18, "free_thresh: 0.6");
  const std::string l = write(loose, img);
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(l), l))[7], 0);  // 0.498 < 0.6: free
}

TEST_F(GridFiles, ScaleAndRawModesAsNav2) {
  cv::Mat img = (cv::Mat_<unsigned char>(1, 5) << 254, 0, 128, 100, 101);
  std::string y = write(yaml("mode: scale\n"), img);
  // 128: occupancy 1 - 128/255 = 0.498, scaled (0.498 - 0.196) / (0.65 - 0.196) * 100 = 67;
  // 100 and 101: occupancy 0.608 and 0.604, below 0.65: 91 and 90.
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(y), y)), (std::vector<int>{0, 100, 67, 91, 90}));
  y = write(yaml("mode: raw\n"), img);
  // Raw: the grey value itself, unknown above 100.
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(y), y)), (std::vector<int>{-1, 0, -1, 100, -1}));
}

TEST_F(GridFiles, AlphaAndSixteenBitAsNav2) {
  // White with alpha 0: trinary averages the alpha in (3 · 1 + 0) / 4 = 0.75, occupancy 0.25:
  // unknown; scale mode calls any pixel that is not opaque unknown.
  cv::Mat rgba(1, 2, CV_8UC4);
  rgba.at<cv::Vec4b>(0, 0) = {255, 255, 255, 0};
  rgba.at<cv::Vec4b>(0, 1) = {255, 255, 255, 255};
  std::string y = write(yaml("", "map.png"), rgba, "map.png");
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(y), y)), (std::vector<int>{-1, 0}));
  y = write(yaml("mode: scale\n", "map.png"), rgba, "map.png");
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(y), y)), (std::vector<int>{-1, 0}));

  cv::Mat deep = (cv::Mat_<unsigned short>(1, 3) << 65535, 0, 52685);
  y = write(yaml("", "deep.png"), deep, "deep.png");
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(y), y)), (std::vector<int>{0, 100, -1}));
}

TEST_F(GridFiles, OriginYawRotatesTheGrid) {
  cv::Mat img(4, 4, CV_8U, cv::Scalar(254));
  std::string text = yaml();
  text.replace(text.find("origin: [1.0, 2.0, 0.0]"), 23, "origin: [1.0, 2.0, 1.5707963267948966]");
  const std::string y = write(text, img);
  const OccupancyGrid g = load_occupancy_grid(read_map_yaml(y), y);
  const Vec2 far = g.to_map({4, 0});  // 2 m along the grid's x: the map's +y
  EXPECT_NEAR(far.x, 1.0, 1e-12);
  EXPECT_NEAR(far.y, 4.0, 1e-12);
}

TEST(GridVectorise, EveryShippedMapComesBackWithinOneAndAHalfCells) {
  constexpr double kCell = 0.05;
  const fs::path dir = fs::temp_directory_path() / "tsd_grid_roundtrip";
  fs::create_directories(dir);
  for (const char* name : {"corridor", "simple_polygon", "complex_polygon", "maze", "maze_grid",
                           "sle6", "sle12"}) {
    const Map wkt = read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
    const OccupancyGrid grid = rasterise_map(wkt, kCell, 0.5);
    const std::string yaml = (dir / (std::string(name) + ".yaml")).string();
    write_files_atomic(occupancy_grid_files(grid, yaml, std::string(name) + ".pgm", wkt.start, wkt.goal));
    const Map back = read_map_file(yaml);
    ASSERT_EQ(back.parts.size(), 1u) << name;
    ASSERT_TRUE(back.start && back.goal) << name;
    EXPECT_EQ(*back.start, *wkt.start) << name;

    detail::GeosContext ctx;
    const auto a = detail::make_geos_polygon(ctx.get(), wkt.parts[0]);
    const auto b = detail::make_geos_polygon(ctx.get(), back.parts[0]);
    EXPECT_EQ(GEOSisValid_r(ctx.get(), b.get()), 1) << name;
    double hausdorff = 0;
    GEOSHausdorffDistanceDensify_r(ctx.get(), a.get(), b.get(), 0.05, &hausdorff);
    const detail::GeomPtr diff(GEOSSymDifference_r(ctx.get(), a.get(), b.get()), {ctx.get()});
    double diff_area = 0;
    GEOSArea_r(ctx.get(), diff.get(), &diff_area);
    double perimeter = 0;
    GEOSLength_r(ctx.get(), a.get(), &perimeter);
    EXPECT_LE(hausdorff, 1.5 * kCell) << name;
    EXPECT_LE(diff_area, 0.5 * kCell * perimeter) << name;
    std::printf("%s: Hausdorff %.3f m, symmetric difference %.3f m² (perimeter %.1f m), %zu -> %zu vertices\n",
                name, hausdorff, diff_area, perimeter, wkt.parts[0].vertex_count(),
                back.parts[0].vertex_count());
  }
  fs::remove_all(dir);
}
