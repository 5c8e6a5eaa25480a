#include <gtest/gtest.h>

#include <numbers>

#include "tsd/core/error.hpp"
#include "tsd/geometry/footprint_space.hpp"
#include "tsd/geometry/map_io.hpp"

using namespace tsd;
using namespace tsd::geometry;

namespace {
// Three 8 m rooms; the door at x 8–8.2 is 1.2 m (y 3.4–4.6), the one at x 16.2–16.4 1.0 m
// (y 3.5–4.5).
PolygonData doors() {
  return read_map_file(std::string(TSD_MAPS_DIR) + "/doors.wkt").parts[0];
}
constexpr double kHalfPi = std::numbers::pi / 2;
}  // namespace

TEST(FootprintSpace, ThePalletFitsTheDoorLengthwiseOnly) {
  const FootprintSpace space(doors(), 1.2, 0.8, 0.05);
  EXPECT_TRUE(space.pose_free({{16.3, 4.0}, 0.0}));
  EXPECT_TRUE(space.pose_free({{16.3, 4.0}, std::numbers::pi}));
  EXPECT_FALSE(space.pose_free({{16.3, 4.0}, kHalfPi}));  // 1.3 m across a 1.0 m door
  EXPECT_FALSE(space.pose_free({{16.3, 4.3}, 0.0}));      // 0.2 m off its axis
  EXPECT_TRUE(space.pose_free({{12.2, 4.0}, kHalfPi}));   // a room: any heading
  EXPECT_FALSE(space.pose_free({{0.5, 4.0}, 0.0}));       // through the west wall
  // 0.8 + 2 × 0.1 = 1.0: touching both door posts is not free.
  EXPECT_FALSE(FootprintSpace(doors(), 1.2, 0.8, 0.1).pose_free({{16.3, 4.0}, 0.0}));
}

TEST(FootprintSpace, CornersAreTheGrownRectangle) {
  const FootprintSpace space(doors(), 1.2, 0.8, 0.05);
  const auto c = space.corners({{10, 4}, kHalfPi}, 0.05);
  // Heading +y: 1.4 m along y, 1.0 m across x; counter-clockwise from the back right.
  EXPECT_NEAR(c[0].x, 10.5, 1e-12);
  EXPECT_NEAR(c[0].y, 3.3, 1e-12);
  EXPECT_NEAR(c[2].x, 9.5, 1e-12);
  EXPECT_NEAR(c[2].y, 4.7, 1e-12);
  EXPECT_NEAR(space.radius_m(), 0.5 * std::hypot(1.3, 0.9), 1e-12);
}

TEST(FootprintSpace, MotionsThroughTheDoor) {
  const FootprintSpace space(doors(), 1.2, 0.8, 0.05);
  EXPECT_TRUE(space.motion_free({{14, 4}, 0.0}, {{18.5, 4}, 0.0}));
  // Turning 0.2 rad on the way: half-way it is 0.1 rad askew, 1.03 m across the 1.0 m door.
  EXPECT_FALSE(space.motion_free({{14, 4}, 0.0}, {{18.5, 4}, 0.2}));
  // Both ends free, the middle not: sideways through the door.
  EXPECT_FALSE(space.motion_free({{14, 4}, kHalfPi}, {{18.5, 4}, kHalfPi}));
  // Turning in place in a room is free; the shorter way round from 3 to -3 rad.
  EXPECT_TRUE(space.motion_free({{12.2, 4}, 3.0}, {{12.2, 4}, -3.0}));
  EXPECT_THROW(space.motion_free({{12, 4}, 0}, {{13, 4}, 0}, 0.0), Error);
  EXPECT_THROW(FootprintSpace(doors(), 0.0, 0.8, 0.05), Error);
}
