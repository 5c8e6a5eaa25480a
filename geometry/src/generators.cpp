#include "tsd/geometry/generators.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "geos_context.hpp"
#include "geos_convert.hpp"
#include "tsd/core/error.hpp"

namespace tsd::geometry {
namespace {

using detail::GeomPtr;
using detail::GeosContext;

GEOSGeometry* rectangle(GEOSContextHandle_t ctx, double x0, double y0, double x1, double y1) {
  PolygonData r{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
  return detail::make_geos_polygon(ctx, r).release();
}

/// The largest polygon of `g` (unions of touching pieces are one polygon; this is defensive).
PolygonData largest(GEOSContextHandle_t ctx, const GEOSGeometry* g) {
  auto polys = detail::read_geos_polygons(ctx, g);
  if (polys.empty()) throw Error(ErrorKind::kInternal, "", "generator produced an empty map");
  std::size_t best = 0;
  for (std::size_t i = 1; i < polys.size(); ++i) {
    if (signed_area(polys[i].outer) > signed_area(polys[best].outer)) best = i;
  }
  return polys[best];
}

/// Uniform integer in [0, n) from the generator's raw output, the same on every platform.
std::size_t pick(std::mt19937_64& rng, std::size_t n) {
  return static_cast<std::size_t>(rng() % n);
}

}  // namespace

Map make_maze(const MazeSpec& spec) {
  const int rows = spec.rows;
  const int cols = spec.cols;
  std::mt19937_64 rng(spec.seed);
  std::vector<char> seen(static_cast<std::size_t>(rows * cols), 0);
  std::vector<std::pair<int, int>> links;  // (cell, neighbour) pairs with the wall removed
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    const int r = c / cols;
    const int k = c % cols;
    std::vector<int> next;
    auto consider = [&](bool exists, int n) {
      if (exists && !seen[static_cast<std::size_t>(n)]) next.push_back(n);
    };
    consider(r > 0, c - cols);
    consider(r + 1 < rows, c + cols);
    consider(k > 0, c - 1);
    consider(k + 1 < cols, c + 1);
    if (next.empty()) {
      stack.pop_back();
      continue;
    }
    const int n = next[pick(rng, next.size())];
    seen[static_cast<std::size_t>(n)] = 1;
    links.emplace_back(c, n);
    stack.push_back(n);
  }

  GeosContext ctx;
  const double h = spec.wall_m / 2;
  const double s = spec.cell_m;
  std::vector<GEOSGeometry*> pieces;
  for (int c = 0; c < rows * cols; ++c) {
    const int row = c / cols;
    const double x = (c % cols) * s;
    const double y = row * s;
    pieces.push_back(rectangle(ctx.get(), x + h, y + h, x + s - h, y + s - h));
  }
  for (auto [a, b] : links) {
    const int row = std::min(a, b) / cols;
    const double x = (std::min(a, b) % cols) * s;
    const double y = row * s;
    const bool horizontal = std::abs(a - b) == 1;
    pieces.push_back(horizontal ? rectangle(ctx.get(), x + h, y + h, x + 2 * s - h, y + s - h)
                                : rectangle(ctx.get(), x + h, y + h, x + s - h, y + 2 * s - h));
  }
  GeomPtr all(GEOSGeom_createCollection_r(ctx.get(), GEOS_MULTIPOLYGON, pieces.data(),
                                          static_cast<unsigned>(pieces.size())),
              {ctx.get()});
  GeomPtr merged(GEOSUnaryUnion_r(ctx.get(), all.get()), {ctx.get()});
  Map map;
  map.parts.push_back(largest(ctx.get(), merged.get()));
  map.start = Vec2{s / 2, s / 2};
  map.goal = Vec2{(cols - 0.5) * s, (rows - 0.5) * s};
  return map;
}

Map make_corridor(const std::vector<Vec2>& centreline, double width_m) {
  GeosContext ctx;
  GEOSCoordSequence* seq =
      GEOSCoordSeq_create_r(ctx.get(), static_cast<unsigned>(centreline.size()), 2);
  for (std::size_t i = 0; i < centreline.size(); ++i) {
    GEOSCoordSeq_setXY_r(ctx.get(), seq, static_cast<unsigned>(i), centreline[i].x,
                         centreline[i].y);
  }
  GeomPtr line(GEOSGeom_createLineString_r(ctx.get(), seq), {ctx.get()});
  GEOSBufferParams* params = GEOSBufferParams_create_r(ctx.get());
  GEOSBufferParams_setEndCapStyle_r(ctx.get(), params, GEOSBUF_CAP_SQUARE);
  GEOSBufferParams_setJoinStyle_r(ctx.get(), params, GEOSBUF_JOIN_MITRE);
  GEOSBufferParams_setMitreLimit_r(ctx.get(), params, 2.0);
  GeomPtr corridor(GEOSBufferWithParams_r(ctx.get(), line.get(), params, width_m / 2), {ctx.get()});
  GEOSBufferParams_destroy_r(ctx.get(), params);
  Map map;
  map.parts.push_back(largest(ctx.get(), corridor.get()));
  map.start = centreline.front();
  map.goal = centreline.back();
  return map;
}

Map make_spiral(int turns, double pitch_m, double width_m) {
  std::vector<Vec2> pts{{0, 0}};
  const Vec2 dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int i = 0; i < turns; ++i) {
    const int growth = 1 + i / 2;  // legs grow every second turn
    const double len = pitch_m * growth;
    pts.push_back(pts.back() + len * dirs[i % 4]);
  }
  return make_corridor(pts, width_m);
}

Map make_zigzag(int legs, double leg_m, double bend_deg, double width_m) {
  std::vector<Vec2> pts{{0, 0}};
  const double half = bend_deg * std::numbers::pi / 360.0;
  for (int i = 0; i < legs; ++i) {
    // Legs alternate ±(180° − bend)/2 from the x axis, so consecutive legs meet at `bend`.
    const double a = (i % 2 == 0 ? 1 : -1) * (std::numbers::pi / 2 - half);
    pts.push_back(pts.back() + leg_m * Vec2{std::cos(a), std::sin(a)});
  }
  return make_corridor(pts, width_m);
}

Map make_pillared_room(double w_m, double h_m, double pillar_m, double spacing_m) {
  Map map;
  PolygonData room{{{0, 0}, {w_m, 0}, {w_m, h_m}, {0, h_m}}, {}};
  for (double y = spacing_m; y + pillar_m / 2 < h_m - spacing_m / 2; y += spacing_m) {
    for (double x = spacing_m; x + pillar_m / 2 < w_m - spacing_m / 2; x += spacing_m) {
      const double p = pillar_m / 2;
      room.holes.push_back({{x - p, y - p}, {x - p, y + p}, {x + p, y + p}, {x + p, y - p}});
    }
  }
  map.parts.push_back(std::move(room));
  map.start = Vec2{1.5, 1.5};
  map.goal = Vec2{w_m - 1.5, h_m - 1.5};
  return map;
}

Map make_random_corridor(std::uint64_t seed, int legs, double width_m, double max_turn_deg) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  std::vector<Vec2> pts{{0, 0}};
  double heading = uniform(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < legs; ++i) {
    if (i > 0) heading += uniform(-max_turn_deg, max_turn_deg) * std::numbers::pi / 180.0;
    pts.push_back(pts.back() + uniform(3.0, 7.0) * Vec2{std::cos(heading), std::sin(heading)});
  }
  return make_corridor(pts, width_m);
}

Map make_random_right_angled_corridor(std::uint64_t seed, int legs, double width_m) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  std::vector<Vec2> pts{{0, 0}};
  double heading = uniform(-std::numbers::pi, std::numbers::pi);
  int last = 0;  // the last turn (+1 left, −1 right) and how many ran that way
  int run = 0;
  for (int i = 0; i < legs; ++i) {
    if (i > 0) {
      int turn = (rng() & 1U) != 0 ? 1 : -1;
      if (turn == last && run >= 2) turn = -turn;  // never three the same way running
      run = turn == last ? run + 1 : 1;
      last = turn;
      heading += turn * std::numbers::pi / 2;
    }
    pts.push_back(pts.back() + uniform(3.0, 7.0) * Vec2{std::cos(heading), std::sin(heading)});
  }
  return make_corridor(pts, width_m);
}

Map make_random_rooms(std::uint64_t seed, int rooms) {
  if (rooms < 2) {
    throw Error(ErrorKind::kUsage, "rooms", "a row of rooms needs at least 2");
  }
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  constexpr double kWall = 0.2;
  constexpr double kCorner = 0.5;
  const auto n = static_cast<std::size_t>(rooms);
  std::vector<double> x0(n), x1(n), h(n), lo(n - 1), hi(n - 1);
  double x = 0;
  for (std::size_t i = 0; i < n; ++i) {
    x0[i] = x;
    x1[i] = x + uniform(4.0, 8.0);
    h[i] = uniform(4.0, 8.0);
    x = x1[i] + kWall;
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double door = uniform(1.0, 1.3);
    const double top = std::min(h[i], h[i + 1]) - kCorner - door;
    lo[i] = uniform(kCorner, top);
    hi[i] = lo[i] + door;
  }
  // Counter-clockwise: along the floor (each wall's lower jamb a notch), up the last room's
  // far wall, back along the ceilings (each upper jamb), down the first room's wall.
  Ring ring{{x0[0], 0}};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    ring.push_back({x1[i], 0});
    ring.push_back({x1[i], lo[i]});
    ring.push_back({x0[i + 1], lo[i]});
    ring.push_back({x0[i + 1], 0});
  }
  ring.push_back({x1[n - 1], 0});
  ring.push_back({x1[n - 1], h[n - 1]});
  for (std::size_t i = n - 1; i > 0; --i) {
    ring.push_back({x0[i], h[i]});
    ring.push_back({x0[i], hi[i - 1]});
    ring.push_back({x1[i - 1], hi[i - 1]});
    ring.push_back({x1[i - 1], h[i - 1]});
  }
  ring.push_back({x0[0], h[0]});
  Map map;
  map.parts.push_back({ring, {}});
  const double m = 1.5;
  map.start = Vec2{uniform(x0[0] + m, x1[0] - m), uniform(m, h[0] - m)};
  map.goal = Vec2{uniform(x0[n - 1] + m, x1[n - 1] - m), uniform(m, h[n - 1] - m)};
  return map;
}

}  // namespace tsd::geometry
