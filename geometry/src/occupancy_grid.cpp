#include "tsd/geometry/occupancy_grid.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tsd/core/error.hpp"

namespace tsd::geometry {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& why) {
  throw Error(ErrorKind::kInvalidData, source, "invalid map.yaml: " + why);
}

[[noreturn]] void fail_image(const std::string& image, const std::string& why) {
  throw Error(ErrorKind::kInvalidData, image, "invalid map image: " + why);
}

/// Sends stderr to /dev/null while it lives: libpng prints its own errors ("libpng error: …")
/// before OpenCV reports a broken image, and a program's error is one line. Decoding runs
/// before any worker thread starts.
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

std::string mark_of(const YAML::Mark& m) {
  return m.is_null() ? std::string()
                     : fmt::format(" (line {}, column {})", m.line + 1, m.column + 1);
}

/// `key` of `doc` as T, or throws naming the field, its place and what it should be.
template <typename T>
T field(const YAML::Node& doc, const char* key, const std::string& source, const char* expected) {
  const YAML::Node node = doc[key];
  if (!node.IsDefined() || node.IsNull()) fail(source, fmt::format("'{}' is missing", key));
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(source, fmt::format("'{}'{} is not {}", key, mark_of(node.Mark()), expected));
  }
}

double finite_field(const YAML::Node& doc, const char* key, const std::string& source) {
  const double v = field<double>(doc, key, source, "a number");
  if (!std::isfinite(v)) fail(source, fmt::format("'{}' is {}, not a finite number", key, v));
  return v;
}

std::optional<Vec2> optional_point(const YAML::Node& doc, const char* key,
                                   const std::string& source) {
  if (!doc[key].IsDefined()) return std::nullopt;
  const auto v = field<std::vector<double>>(doc, key, source, "a list [x, y] of numbers");
  if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1])) {
    fail(source, fmt::format("'{}' should be [x, y] in metres, finite", key));
  }
  return Vec2{v[0], v[1]};
}

/// What an image's header says, read before anything is decoded.
struct Header {
  std::int64_t width = 0;
  std::int64_t height = 0;
  int maxval = 0;  ///< a binary PNM's white (P5, P6), which OpenCV does not scale; else 0
};

/// The header of a PNG, PNM or BMP image (the formats map_saver writes); none for anything else.
std::optional<Header> read_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  auto byte = [&head](std::size_t at) {
    return static_cast<std::int64_t>(static_cast<unsigned char>(head[at]));
  };
  if (head.size() >= 24 && head.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) {
    auto be32 = [&](std::size_t at) {
      return ((byte(at) * 256 + byte(at + 1)) * 256 + byte(at + 2)) * 256 + byte(at + 3);
    };
    return Header{be32(16), be32(20), 0};
  }
  if (head.size() >= 26 && head.compare(0, 2, "BM") == 0) {
    auto le32 = [&](std::size_t at) {
      const std::int64_t u =
          ((byte(at + 3) * 256 + byte(at + 2)) * 256 + byte(at + 1)) * 256 + byte(at);
      return u >= (std::int64_t{1} << 31) ? u - (std::int64_t{1} << 32) : u;
    };
    return Header{le32(18), std::abs(le32(22)), 0};  // a negative height is a top-down image
  }
  if (head.size() >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6') {
    const bool bitmap = head[1] == '1' || head[1] == '4';
    const bool binary = head[1] == '5' || head[1] == '6';
    in.clear();
    in.seekg(2);
    std::int64_t fields[3] = {0, 0, 0};
    for (int i = 0; i < (bitmap ? 2 : 3); ++i) {
      // Whitespace and comment lines (# … to the end of the line) may precede each number.
      for (int c = in.peek(); in && (std::isspace(c) || c == '#'); c = in.peek()) {
        if (c == '#') {
          in.ignore(1 << 20, '\n');
        } else {
          in.get();
        }
      }
      if (!(in >> fields[i])) return Header{0, 0, 0};  // an empty or broken header
    }
    return Header{fields[0], fields[1],
                  binary ? static_cast<int>(std::clamp<std::int64_t>(fields[2], 0, 65535)) : 0};
  }
  return std::nullopt;
}

void check_cells(std::int64_t w, std::int64_t h, const std::string& image) {
  if (w <= 0 || h <= 0) fail_image(image, fmt::format("the image is empty ({} × {} cells)", w, h));
  if (w > kMaxGridCells / h) {
    throw Error(ErrorKind::kInvalidData, image,
                fmt::format("map too large: {} × {} cells, more than the {} tsd reads", w, h,
                            kMaxGridCells));
  }
}

/// One pixel's occupancy as nav2's loadMapFromFile computes it.
std::int8_t cell_value(const MapYaml& y, double shade, bool opaque) {
  const double occ = y.negate ? shade : 1.0 - shade;
  switch (y.mode) {
    case GridMode::kTrinary:
      if (y.occupied_thresh < occ) return kCellOccupied;
      if (occ < y.free_thresh) return kCellFree;
      return kCellUnknown;
    case GridMode::kScale:
      if (!opaque) return kCellUnknown;
      if (y.occupied_thresh < occ) return kCellOccupied;
      if (occ < y.free_thresh) return kCellFree;
      return static_cast<std::int8_t>(
          std::rint((occ - y.free_thresh) / (y.occupied_thresh - y.free_thresh) * 100.0));
    case GridMode::kRaw: {
      const double v = std::round(shade * 255);
      return v >= 0 && v <= 100 ? static_cast<std::int8_t>(v) : kCellUnknown;
    }
  }
  return kCellUnknown;
}

/// Every pixel of `img` (T per channel, `full` its white) thresholded into `grid`; image row 0
/// is the grid's top row.
template <typename T>
void threshold_rows(const cv::Mat& img, double full, const MapYaml& yaml, OccupancyGrid& grid) {
  const int ch = img.channels();
  const bool alpha = ch == 2 || ch == 4;
  for (int r = 0; r < img.rows; ++r) {
    const T* row = img.ptr<T>(r);
    std::int8_t* out = grid.cells.data() + static_cast<std::size_t>(img.rows - 1 - r) *
                                               static_cast<std::size_t>(grid.width);
    for (int c = 0; c < img.cols; ++c) {
      const T* px = row + static_cast<std::ptrdiff_t>(c) * ch;
      // Grey images have R = G = B; OpenCV's channel order (BGR) does not change the mean.
      const double colour = (ch >= 3 ? (double(px[0]) + px[1] + px[2]) / 3 : double(px[0])) / full;
      const double a = alpha ? px[ch - 1] / full : 1.0;
      const double shade = alpha && yaml.mode == GridMode::kTrinary ? (3 * colour + a) / 4 : colour;
      out[c] = cell_value(yaml, shade, a >= 1.0);
    }
  }
}

}  // namespace

Vec2 OccupancyGrid::to_map(Vec2 g) const {
  const double c = std::cos(origin.theta);
  const double s = std::sin(origin.theta);
  const Vec2 m{g.x * resolution_m, g.y * resolution_m};
  return {origin.p.x + c * m.x - s * m.y, origin.p.y + s * m.x + c * m.y};
}

Vec2 OccupancyGrid::to_grid(Vec2 p) const {
  const Vec2 local = to_local(p - origin.p, origin.theta);
  return {local.x / resolution_m, local.y / resolution_m};
}

MapYaml read_map_yaml(const std::string& path) {
  const std::string text = read_file(path, std::uint64_t{1} << 20);  // a map.yaml is a few lines
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(path, fmt::format("not YAML{}: {}", mark_of(e.mark), e.msg));
  }
  if (!doc.IsMap()) fail(path, "not a YAML mapping of map_server fields (image, resolution, ...)");

  MapYaml y;
  const auto image = field<std::string>(doc, "image", path, "a file name");
  if (image.empty()) fail(path, "'image' is empty");
  const std::filesystem::path image_path(image);
  y.image =
      image_path.is_absolute()
          ? image
          : (std::filesystem::path(path).parent_path() / image_path).lexically_normal().string();
  if (y.image.empty()) y.image = image;

  y.resolution_m = finite_field(doc, "resolution", path);
  if (y.resolution_m <= 0) fail(path, fmt::format("'resolution' is {}, not > 0 m", y.resolution_m));
  const auto origin = field<std::vector<double>>(doc, "origin", path, "a list [x, y, yaw]");
  if (origin.size() != 3) {
    fail(path, fmt::format("'origin' has {} elements, not 3 ([x, y, yaw])", origin.size()));
  }
  for (double v : origin) {
    if (!std::isfinite(v)) fail(path, "'origin' has a value that is not a finite number");
  }
  if (std::abs(origin[0]) > 1e6 || std::abs(origin[1]) > 1e6) {
    fail(path, fmt::format("'origin' ({:.6g}, {:.6g}) is beyond 1e6 m", origin[0], origin[1]));
  }
  y.origin = {{origin[0], origin[1]}, origin[2]};

  y.free_thresh = finite_field(doc, "free_thresh", path);
  y.occupied_thresh = finite_field(doc, "occupied_thresh", path);
  for (const auto& [name, v] :
       {std::pair{"free_thresh", y.free_thresh}, std::pair{"occupied_thresh", y.occupied_thresh}}) {
    if (v < 0 || v > 1) fail(path, fmt::format("'{}' is {}, outside [0, 1]", name, v));
  }
  if (y.free_thresh >= y.occupied_thresh) {
    fail(path, fmt::format("'free_thresh' {} is not below 'occupied_thresh' {}", y.free_thresh,
                           y.occupied_thresh));
  }

  if (doc["mode"].IsDefined()) {
    const auto mode = field<std::string>(doc, "mode", path, "a word");
    if (mode == "trinary") {
      y.mode = GridMode::kTrinary;
    } else if (mode == "scale") {
      y.mode = GridMode::kScale;
    } else if (mode == "raw") {
      y.mode = GridMode::kRaw;
    } else {
      fail(path, fmt::format("'mode' is '{}', not trinary, scale or raw", mode));
    }
  }
  // nav2 reads negate as an int, then as a bool.
  const YAML::Node negate = doc["negate"];
  if (!negate.IsDefined() || negate.IsNull()) fail(path, "'negate' is missing");
  try {
    y.negate = negate.as<int>() != 0;
  } catch (const YAML::Exception&) {
    y.negate = field<bool>(doc, "negate", path, "0, 1, true or false");
  }
  y.start = optional_point(doc, "start", path);
  y.goal = optional_point(doc, "goal", path);
  return y;
}

std::optional<std::string> unknown_grey_warning(const MapYaml& yaml) {
  const double grey = yaml.negate ? 205.0 / 255 : 1.0 - 205.0 / 255;
  if (yaml.mode != GridMode::kTrinary || !(grey < yaml.free_thresh)) return std::nullopt;
  return fmt::format(
      "free_thresh {:g} reads grey 205, which map_saver writes for unknown cells, as free (as nav2 "
      "does): unexplored space counts as floor; free_thresh 0.196 keeps it unknown",
      yaml.free_thresh);
}

OccupancyGrid load_occupancy_grid(const MapYaml& yaml, const std::string& yaml_path) {
  const std::string& image = yaml.image;
  if (std::error_code ec; !std::filesystem::is_regular_file(image, ec)) {
    throw Error(ErrorKind::kNoInput, image,
                fmt::format("cannot read the image {} names: {}", yaml_path,
                            std::filesystem::exists(image, ec) ? "not a file" : "no such file"));
  }
  const std::optional<Header> header = read_header(image);
  if (!header) {
    fail_image(image, "not a PGM/PPM/PBM, PNG or BMP image (the formats map_server maps come in)");
  }
  check_cells(header->width, header->height, image);

  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  cv::Mat img;
  try {
    const QuietStderr quiet;
    img = cv::imread(image, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    fail_image(image, "not an image OpenCV can read: " + e.err);
  }
  if (img.empty()) fail_image(image, "a broken image: OpenCV cannot decode it");
  check_cells(img.cols, img.rows, image);
  if (std::max(img.cols, img.rows) * yaml.resolution_m > 1e6) {
    fail(yaml_path,
         fmt::format("'resolution' {:g} m makes the grid span more than 1e6 m", yaml.resolution_m));
  }
  if (img.depth() != CV_8U && img.depth() != CV_16U) {
    fail_image(image, "the image is neither 8- nor 16-bit per channel");
  }
  OccupancyGrid grid;
  grid.width = img.cols;
  grid.height = img.rows;
  grid.resolution_m = yaml.resolution_m;
  grid.origin = yaml.origin;
  grid.cells.resize(static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height));
  // OpenCV keeps a binary PNM's values as they are; its maxval is white, as GraphicsMagick
  // (nav2's reader) scales it.
  const int maxval = header->maxval;
  if (img.depth() == CV_8U) {
    threshold_rows<unsigned char>(img, maxval > 0 && maxval < 256 ? maxval : 255.0, yaml, grid);
  } else {
    threshold_rows<unsigned short>(img, maxval > 255 ? maxval : 65535.0, yaml, grid);
  }
  return grid;
}

}  // namespace tsd::geometry
