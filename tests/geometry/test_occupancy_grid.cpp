#include <gtest/gtest.h>

#include <memory>

#include "temp_dir.hpp"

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
    dir_ = std::make_unique<tsd::test::TempDir>(
        std::string("grid_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { dir_.reset(); }

  std::string path(const std::string& name) const { return dir_->file(name); }
  /// Writes `yaml` as map.yaml beside `img` saved as `image` (skipped when img is empty).
  std::string write(const std::string& yaml, const cv::Mat& img = {},
                    const std::string& image = "map.pgm") const {
    if (!img.empty()) cv::imwrite(path(image), img);
    std::ofstream(path("map.yaml")) << yaml;
    return path("map.yaml");
  }
  static std::string yaml(const std::string& extra = "", const std::string& image = "map.pgm") {
    return "image: " + image +
           "\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
           "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
           extra;
  }

  std::unique_ptr<tsd::test::TempDir> dir_;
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

  const std::string neg =
      write(yaml("").replace(yaml("").find("negate: 0"), 9, "negate: true"), img);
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
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(y), y)),
            (std::vector<int>{0, 100, 67, 91, 90}));
  y = write(yaml("mode: raw\n"), img);
  // Raw: the grey value itself, unknown above 100.
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(y), y)),
            (std::vector<int>{-1, 0, -1, 100, -1}));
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

TEST_F(GridFiles, APnmsMaxvalIsWhiteAsGraphicsMagickReadsIt) {
  // P5 with maxval 100: 100 is white (free), 0 black (occupied), 50 mid grey (unknown).
  std::ofstream(path("map.pgm"), std::ios::binary) << "P5\n# maxval 100\n3 1\n100\n"
                                                   << std::string{100, 0, 50};
  const std::string y = write(yaml());
  EXPECT_EQ(cells(load_occupancy_grid(read_map_yaml(y), y)), (std::vector<int>{0, 100, -1}));
  // The same as ASCII (P2), which OpenCV scales itself: not scaled twice.
  std::ofstream(path("map.pgm"), std::ios::trunc) << "P2\n3 1\n100\n100 0 50\n";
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
  const Vec2 back = g.to_grid({1.0, 4.0});
  EXPECT_NEAR(back.x, 4.0, 1e-12);
  EXPECT_NEAR(back.y, 0.0, 1e-12);
  // Traced, the 2 × 2 m free square lies at x in [-1, 1], y in [2, 4] of the map frame.
  GridVectoriseConfig keep;
  keep.min_gap_m = 0;
  const Map m = vectorise_grid(g, keep, GridPoint{{0.0, 3.0}}, std::nullopt);
  ASSERT_EQ(m.parts.size(), 1u);
  const Box box = bounding_box(m);
  EXPECT_NEAR(box.min.x, -1.0, 1e-9);
  EXPECT_NEAR(box.max.x, 1.0, 1e-9);
  EXPECT_NEAR(box.min.y, 2.0, 1e-9);
  EXPECT_NEAR(box.max.y, 4.0, 1e-9);
}

TEST(GridVectorise, EveryShippedMapComesBackWithinOneAndAHalfCells) {
  constexpr double kCell = 0.05;
  const tsd::test::TempDir temp("grid_roundtrip");
  const fs::path& dir = temp.path();
  for (const char* name :
       {"corridor", "simple_polygon", "complex_polygon", "maze", "maze_grid", "sle6", "sle12"}) {
    const Map wkt = read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
    const OccupancyGrid grid = rasterise_map(wkt, kCell, 0.5);
    const std::string yaml = (dir / (std::string(name) + ".yaml")).string();
    write_files_atomic(
        occupancy_grid_files(grid, yaml, std::string(name) + ".pgm", wkt.start, wkt.goal));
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
    EXPECT_LE(back.parts[0].vertex_count(), wkt.parts[0].vertex_count() + 1) << name;
    EXPECT_LE(diff_area, 0.5 * kCell * perimeter) << name;
    std::printf(
        "%s: Hausdorff %.3f m, symmetric difference %.3f m² (perimeter %.1f m), %zu -> %zu "
        "vertices\n",
        name, hausdorff, diff_area, perimeter, wkt.parts[0].vertex_count(),
        back.parts[0].vertex_count());
  }
}

TEST_F(GridFiles, BadFilesAreOneErrorNamingTheFieldOrRule) {
  const cv::Mat img(8, 8, CV_8U, cv::Scalar(254));
  auto expect = [&](const std::string& text, ErrorKind kind, const std::string& needle,
                    const cv::Mat& image = {}) {
    const auto [k, message] = read_error(write(text, image));
    EXPECT_EQ(k, kind) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  };
  expect("image: [unclosed\n", ErrorKind::kInvalidData, "not YAML");
  expect("just words", ErrorKind::kInvalidData, "not a YAML mapping");
  std::string no_res = yaml();
  no_res.erase(no_res.find("resolution: 0.5\n"), 16);
  expect(no_res, ErrorKind::kInvalidData, "'resolution' is missing", img);
  auto with = [](const std::string& field, const std::string& value) {
    std::string t = yaml();
    const std::size_t at = t.find(field + ":");
    t.replace(at, t.find('\n', at) - at, field + ": " + value);
    return t;
  };
  expect(with("resolution", "0"), ErrorKind::kInvalidData, "'resolution' is 0, not > 0", img);
  expect(with("resolution", ".nan"), ErrorKind::kInvalidData, "'resolution' is nan", img);
  expect(with("resolution", "fine"), ErrorKind::kInvalidData, "'resolution' (line 2", img);
  expect(with("free_thresh", "1.5"), ErrorKind::kInvalidData, "outside [0, 1]", img);
  expect(with("free_thresh", "0.7"), ErrorKind::kInvalidData, "not below 'occupied_thresh'", img);
  expect(with("origin", "[1, 2]"), ErrorKind::kInvalidData, "'origin' has 2 elements", img);
  expect(yaml("mode: fuzzy\n"), ErrorKind::kInvalidData, "'mode' is 'fuzzy'", img);
  expect(with("negate", "maybe"), ErrorKind::kInvalidData, "'negate'", img);
  expect(yaml("start: [1]\n"), ErrorKind::kInvalidData, "'start' should be [x, y]", img);

  fs::remove(path("map.pgm"));
  expect(yaml(), ErrorKind::kNoInput, "no such file");
  std::ofstream(path("map.pgm")) << "not an image at all";
  expect(yaml(), ErrorKind::kInvalidData, "not a PGM/PPM/PBM, PNG or BMP image");
  std::ofstream(path("map.pgm"), std::ios::trunc).close();
  expect(yaml(), ErrorKind::kInvalidData, "not a PGM/PPM/PBM, PNG or BMP image");
  std::ofstream(path("map.pgm"), std::ios::trunc) << "P5\n4 4\n255\n";  // no pixels
  expect(yaml(), ErrorKind::kInvalidData, "a broken image");
  // 4294967296 × 4294967296 overflows a product of 64-bit integers; the limit holds.
  std::ofstream(path("map.pgm"), std::ios::trunc) << "P5\n4294967296 4294967296\n255\n";
  expect(yaml(), ErrorKind::kInvalidData, "map too large: 4294967296 × 4294967296");
  // A header claiming 50,000 × 50,000 cells is refused before anything is decoded.
  std::ofstream(path("map.pgm"), std::ios::trunc) << "P5\n# big\n50000 50000\n255\n";
  expect(yaml(), ErrorKind::kInvalidData, "map too large: 50000 × 50000 cells");
  std::vector<unsigned char> png;
  cv::imencode(".png", img, png);
  for (int i = 0; i < 2; ++i) {  // IHDR width and height, big-endian
    png[16 + 4 * i] = 0;
    png[17 + 4 * i] = 0;
    png[18 + 4 * i] = 0xC3;
    png[19 + 4 * i] = 0x50;
  }
  std::ofstream(path("big.png"), std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  expect(yaml("", "big.png"), ErrorKind::kInvalidData, "map too large: 50000 × 50000 cells");

  expect(yaml(), ErrorKind::kInvalidData, "no free cell", cv::Mat(8, 8, CV_8U, cv::Scalar(0)));
  // The YAML's own start in unknown space, and outside the image.
  cv::Mat half(8, 8, CV_8U, cv::Scalar(254));
  half.colRange(0, 4).setTo(205);
  expect(yaml("start: [1.5, 2.5]\ngoal: [4.5, 5]\n"), ErrorKind::kInvalidData,
         "start (1.50 2.50) is on an unknown cell (1, 1)", half);
  expect(yaml("start: [4.5, 2.5]\ngoal: [40, 5]\n"), ErrorKind::kInvalidData,
         "goal (40.00 5.00) is outside the grid", half);
  MapReadOptions flags;
  flags.start = Vec2{1.5, 2.5};
  const auto [k, message] = read_error(write(yaml(), half), flags);
  EXPECT_EQ(k, ErrorKind::kUsage) << message;
  EXPECT_EQ(message.rfind("--start: ", 0), 0u) << message;
}

TEST_F(GridFiles, SpecksGoGapsCloseTheStartsRegionStays) {
  // 0.05 m cells: two rooms of 3 × 3 m joined by a slot 0.2 m wide (narrower than the robot);
  // a one-cell speck and a 0.4 m pillar in the left room; a third, unreachable room.
  cv::Mat img(80, 200, CV_8U, cv::Scalar(0));
  img(cv::Rect(10, 10, 60, 60)).setTo(254);
  img(cv::Rect(80, 10, 60, 60)).setTo(254);
  img(cv::Rect(70, 38, 10, 4)).setTo(254);  // the slot
  img(cv::Rect(150, 10, 40, 40)).setTo(254);
  img.at<unsigned char>(40, 20) = 0;     // speck
  img(cv::Rect(40, 20, 8, 8)).setTo(0);  // pillar
  std::string text = yaml();
  text.replace(text.find("resolution: 0.5"), 15, "resolution: 0.05");
  text.replace(text.find("origin: [1.0, 2.0, 0.0]"), 23, "origin: [0, 0, 0]");
  const std::string y = write(text + "start: [1, 2]\ngoal: [5, 2]\n", img);
  const Map m = read_map_file(y);
  ASSERT_EQ(m.parts.size(), 2u);  // the start's room and the goal's, the slot closed
  EXPECT_EQ(m.parts[0].holes.size() + m.parts[1].holes.size(), 1u);  // the pillar, not the speck
  MapReadOptions keep;
  keep.grid.min_obstacle_m = 0;
  keep.grid.min_gap_m = 0;
  const Map raw = read_map_file(y, keep);
  ASSERT_EQ(raw.parts.size(), 1u);  // through the slot
  EXPECT_EQ(raw.parts[0].holes.size(), 2u);
  // A door 0.2 m wide (narrower than the robot) through a wall one cell thick stays closed.
  cv::Mat wall(80, 140, CV_8U, cv::Scalar(0));
  wall(cv::Rect(10, 10, 120, 60)).setTo(254);
  wall(cv::Rect(70, 10, 1, 60)).setTo(0);
  wall(cv::Rect(70, 38, 1, 4)).setTo(254);
  const Map two = read_map_file(write(text + "start: [1, 2]\ngoal: [5, 2]\n", wall));
  EXPECT_EQ(two.parts.size(), 2u);
  // No start: the largest region.
  const Map largest = read_map_file(write(yaml(), img));
  ASSERT_EQ(largest.parts.size(), 1u);
}
