#include "tsd/geometry/grid_vectorise.hpp"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "geos_context.hpp"
#include "geos_convert.hpp"
#include "tsd/core/error.hpp"

namespace tsd::geometry {
namespace {

using detail::GeomPtr;
using detail::GeosContext;

/// Border of wall cells around the mask, so no free region touches the image's edge.
constexpr int kPad = 1;

std::string where(Vec2 p) {
  return fmt::format("({:.2f} {:.2f})", p.x, p.y);
}

/// The cell of the padded mask holding `pt`, or throws saying why it is not free.
cv::Point free_cell(const OccupancyGrid& grid, const cv::Mat& labels, const GridPoint& pt,
                    const char* name) {
  const Vec2 g = grid.to_grid(pt.p);
  const double cx = std::floor(g.x);
  const double cy = std::floor(g.y);
  auto error = [&](const std::string& why) {
    return Error(pt.from_flag ? ErrorKind::kUsage : ErrorKind::kInvalidData,
                 pt.from_flag ? std::string("--") + name : "",
                 fmt::format("{} {} is {}", name, where(pt.p), why));
  };
  if (!(cx >= 0 && cy >= 0 && cx < grid.width && cy < grid.height)) {
    const Vec2 lo = grid.to_map({0, 0});
    const Vec2 hi =
        grid.to_map({static_cast<double>(grid.width), static_cast<double>(grid.height)});
    throw error(fmt::format("outside the grid, whose corners are {} and {}", where(lo), where(hi)));
  }
  const int x = static_cast<int>(cx);
  const int y = static_cast<int>(cy);
  const std::int8_t v = grid.at(x, y);
  if (v != kCellFree) {
    const std::string kind = v == kCellUnknown    ? "an unknown cell"
                             : v == kCellOccupied ? "an occupied cell"
                                                  : fmt::format("a cell of occupancy {}", v);
    throw error(fmt::format("on {} ({}, {}), not a free one", kind, x, y));
  }
  const cv::Point cell(x + kPad, y + kPad);
  if (labels.at<int>(cell) == 0) {
    throw error(
        fmt::format("at cell ({}, {}), where a disc as wide as --min-gap does not fit "
                    "(a gap narrower than the robot, or too near a wall)",
                    x, y));
  }
  return cell;
}

/// The union of the mask's 255 cells, exactly, in cells of the unpadded grid: runs of cells in
/// a row, stacked while the rows above repeat them, as rectangles, then one GEOS union.
GeomPtr trace(GeosContext& ctx, const cv::Mat& mask) {
  struct Run {
    int c0, c1;  // cells [c0, c1) of the padded mask
    int r0;      // first row
  };
  std::vector<GEOSGeometry*> rects;
  auto emit = [&](const Run& run, int r1) {
    const double x0 = run.c0 - kPad;
    const double x1 = run.c1 - kPad;
    const double y0 = run.r0 - kPad;
    const double y1 = r1 - kPad;
    GEOSCoordSequence* seq = GEOSCoordSeq_create_r(ctx.get(), 5, 2);
    const double xs[5] = {x0, x1, x1, x0, x0};
    const double ys[5] = {y0, y0, y1, y1, y0};
    for (unsigned i = 0; i < 5; ++i) GEOSCoordSeq_setXY_r(ctx.get(), seq, i, xs[i], ys[i]);
    rects.push_back(GEOSGeom_createPolygon_r(ctx.get(), GEOSGeom_createLinearRing_r(ctx.get(), seq),
                                             nullptr, 0));
  };
  std::vector<Run> open;
  std::vector<Run> next;
  for (int r = 0; r <= mask.rows; ++r) {
    next.clear();
    std::size_t k = 0;  // runs of `open` are sorted by c0, as are this row's
    if (r < mask.rows) {
      const unsigned char* row = mask.ptr<unsigned char>(r);
      for (int c = 0; c < mask.cols;) {
        if (row[c] == 0) {
          ++c;
          continue;
        }
        const int c0 = c;
        while (c < mask.cols && row[c] != 0) ++c;
        while (k < open.size() && open[k].c0 < c0) emit(open[k++], r);
        if (k < open.size() && open[k].c0 == c0 && open[k].c1 == c) {
          next.push_back(open[k++]);
        } else {
          next.push_back({c0, c, r});
        }
      }
    }
    while (k < open.size()) emit(open[k++], r);
    std::swap(open, next);
  }
  GeomPtr all(GEOSGeom_createCollection_r(ctx.get(), GEOS_GEOMETRYCOLLECTION, rects.data(),
                                          static_cast<unsigned>(rects.size())),
              {ctx.get()});
  return GeomPtr(GEOSUnaryUnion_r(ctx.get(), all.get()), {ctx.get()});
}

}  // namespace

void GridVectoriseConfig::validate() const {
  for (const auto& [name, v] :
       {std::pair{"min_obstacle_m", min_obstacle_m}, std::pair{"min_gap_m", min_gap_m},
        std::pair{"tolerance_m", tolerance_m}}) {
    if (!std::isfinite(v) || v < 0) {
      throw Error(ErrorKind::kUsage, name, fmt::format("is {}; it must be finite and ≥ 0", v));
    }
  }
}

namespace {

/// Widest structuring element, cells: an opening costs O(cells × its width).
constexpr int kMaxKernel = 255;

/// The cells of `mask` 4-connected to `cell` (which is one of them), as a mask.
cv::Mat region_at(const cv::Mat& mask, cv::Point cell) {
  cv::Mat labels;
  cv::connectedComponents(mask, labels, 4, CV_32S);
  return labels == labels.at<int>(cell);
}

Map vectorise(const OccupancyGrid& grid, const GridVectoriseConfig& config,
              const std::optional<GridPoint>& start, const std::optional<GridPoint>& goal) {
  const double res = grid.resolution_m;
  cv::Mat free(grid.height + 2 * kPad, grid.width + 2 * kPad, CV_8U, cv::Scalar(0));
  for (int y = 0; y < grid.height; ++y) {
    auto* row = free.ptr<unsigned char>(y + kPad) + kPad;
    for (int x = 0; x < grid.width; ++x) row[x] = grid.at(x, y) == kCellFree ? 255 : 0;
  }
  if (cv::countNonZero(free) == 0) {
    throw Error(ErrorKind::kInvalidData, "",
                "invalid map: the grid has no free cell (check free_thresh and negate)");
  }

  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  // Sensor specks: obstacle blobs (8-connected) that fit in a min_obstacle_m square.
  const double speck_cells = std::min(config.min_obstacle_m / res + 1e-9, 1e9);
  if (const int s = static_cast<int>(std::floor(speck_cells)); s >= 1) {
    const cv::Mat obstacles = free == 0;
    const int n = cv::connectedComponentsWithStats(obstacles, labels, stats, centroids, 8, CV_32S);
    std::vector<unsigned char> speck(static_cast<std::size_t>(n), 0);
    for (int i = 1; i < n; ++i) {
      speck[static_cast<std::size_t>(i)] =
          stats.at<int>(i, cv::CC_STAT_WIDTH) <= s && stats.at<int>(i, cv::CC_STAT_HEIGHT) <= s;
    }
    for (int r = 0; r < free.rows; ++r) {
      const int* lab = labels.ptr<int>(r);
      unsigned char* f = free.ptr<unsigned char>(r);
      for (int c = 0; c < free.cols; ++c) {
        if (speck[static_cast<std::size_t>(lab[c])] != 0) f[c] = 255;
      }
    }
  }

  // Gaps narrower than min_gap_m: a disc that wide (an odd number of cells, centred on its
  // anchor) passes between two places when its centre can move from one to the other, so the
  // regions are the pieces of the free space eroded by it (8-connected), and a region's cells
  // are those its discs cover — an opening, piece by piece. Cells that discs of two regions
  // cover (a door narrower than the disc in a thin wall) belong to neither.
  const double gap_cells = config.min_gap_m / res;
  if (gap_cells > kMaxKernel) {
    throw Error(ErrorKind::kUsage, "--min-gap",
                fmt::format("{:g} m is {:.0f} cells at this map's {:g} m resolution, more than {}",
                            config.min_gap_m, gap_cells, res, kMaxKernel));
  }
  int k = static_cast<int>(std::ceil(gap_cells - 1e-9));
  if (k % 2 == 0) ++k;
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
  auto grow = [](const cv::Mat& m, const cv::Mat& by) {
    cv::Mat out;
    cv::dilate(m, out, by, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    return out;
  };
  cv::Mat centres;
  cv::erode(free, centres, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  const int n = cv::connectedComponentsWithStats(centres, labels, stats, centroids, 8, CV_32S);
  cv::Point start_cell;
  if (start) {
    start_cell = free_cell(grid, labels, *start, "start");
  } else {
    int largest = 0;
    for (int i = 1; i < n; ++i) {
      if (largest == 0 ||
          stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) {
        largest = i;
      }
    }
    if (largest == 0) {
      throw Error(ErrorKind::kInvalidData, "",
                  fmt::format("invalid map: no free space is wider than the robot ({:g} m)",
                              config.min_gap_m));
    }
    start_cell = {stats.at<int>(largest, cv::CC_STAT_LEFT),
                  stats.at<int>(largest, cv::CC_STAT_TOP)};
    while (labels.at<int>(start_cell) != largest) ++start_cell.x;  // the region's first cell
  }
  const std::optional<cv::Point> goal_cell =
      goal ? std::optional(free_cell(grid, labels, *goal, "goal")) : std::nullopt;
  // Covering the corners: a disc cannot reach into a convex corner of the free space, so its
  // region loses a rounded tip there. Free cells within (√2 − 1)·radius + 1 cell of a region,
  // and not that near another one, are given back: corners of 90° and more stay sharp.
  const int back = static_cast<int>(std::ceil(0.5 * k * (std::sqrt(2.0) - 1))) + 1;
  const cv::Mat reach =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * back + 1, 2 * back + 1));
  auto region_of = [&](cv::Point cell) {
    const cv::Mat mine = labels == labels.at<int>(cell);
    const cv::Mat theirs = grow(centres & ~mine, disc);
    const cv::Mat covered = grow(mine, disc) & ~theirs;
    return region_at(covered | (free & grow(covered, reach) & ~grow(theirs, reach)), cell);
  };
  cv::Mat keep = region_of(start_cell);
  if (goal_cell && labels.at<int>(*goal_cell) != labels.at<int>(start_cell))
    keep |= region_of(*goal_cell);

  GeosContext ctx;
  const GeomPtr traced = trace(ctx, keep);
  if (!traced)
    throw Error(ErrorKind::kInternal, "", "tracing the grid failed: " + ctx.take_error());
  const GeomPtr simple(
      GEOSTopologyPreserveSimplify_r(ctx.get(), traced.get(), config.tolerance_m / res),
      {ctx.get()});
  if (!simple)
    throw Error(ErrorKind::kInternal, "", "tracing the grid failed: " + ctx.take_error());

  Map map;
  map.parts = detail::read_geos_polygons(ctx.get(), simple.get());
  std::size_t vertices = 0;
  for (const PolygonData& part : map.parts) vertices += part.vertex_count();
  if (vertices > kMaxMapVertices) {
    throw Error(ErrorKind::kInvalidData, "",
                fmt::format("map too large: the grid traces into {} vertices, more than the {} "
                            "tsd plans in (raise --min-obstacle, --min-gap or --grid-tolerance)",
                            vertices, kMaxMapVertices));
  }
  // The start's part first (tsdsim and tsdtrain take the first part as the arena).
  const Vec2 s{start_cell.x - kPad + 0.5, start_cell.y - kPad + 0.5};
  std::stable_partition(map.parts.begin(), map.parts.end(), [&ctx, s](const PolygonData& part) {
    const GeomPtr poly = detail::make_geos_polygon(ctx.get(), part);
    const GeomPtr point = detail::make_geos_point(ctx.get(), s);
    return GEOSContains_r(ctx.get(), poly.get(), point.get()) == 1;
  });
  for (PolygonData& part : map.parts) {
    for (std::size_t r = 0; r < part.ring_count(); ++r) {
      Ring& ring = r == 0 ? part.outer : part.holes[r - 1];
      for (Vec2& p : ring) p = grid.to_map(p);
    }
  }
  if (start) map.start = start->p;
  if (goal) map.goal = goal->p;
  return map;
}

}  // namespace

Map vectorise_grid(const OccupancyGrid& grid, const GridVectoriseConfig& config,
                   std::optional<GridPoint> start, std::optional<GridPoint> goal) {
  config.validate();
  try {
    return vectorise(grid, config, start, goal);
  } catch (const cv::Exception& e) {
    throw Error(ErrorKind::kInternal, "", "OpenCV failed while tracing the grid: " + e.err);
  }
}

}  // namespace tsd::geometry
