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

// The scripted pusher's question before it turns the pallet where it stands (maps/l_corridor:
// two 1.3 m arms meeting at the corner square [0, 1.3]²).
TEST(FootprintSpace, APalletFitsLengthwiseInTheArmNotTurnedOrGrown) {
  const PolygonData l{{{0, 0}, {12, 0}, {12, 1.3}, {1.3, 1.3}, {1.3, 12}, {0, 12}}, {}};
  const FootprintSpace space(l, 1.2, 0.8, 0.0);
  EXPECT_TRUE(space.pose_free({{6, 0.65}, 0}, 0.02));
  EXPECT_TRUE(space.pose_free({{6, 0.65}, std::numbers::pi}, 0.02));
  // Turned by 45° it needs 1.41 m across.
  EXPECT_FALSE(space.pose_free({{6, 0.65}, std::numbers::pi / 4}, 0.02));
  // Grown by 0.3 m on every side it is 1.4 m wide.
  EXPECT_FALSE(space.pose_free({{6, 0.65}, 0}, 0.3));
  // Out of the map altogether.
  EXPECT_FALSE(space.pose_free({{6, 5}, 0}));
  // Every corner in free space is not enough: a bar across the inner corner has the wall's
  // corner poking through its long side; moved back off the corner it fits.
  const FootprintSpace bar(l, 1.2, 0.1, 0.0);
  EXPECT_FALSE(bar.pose_free({{1.28, 1.28}, -std::numbers::pi / 4}));
  EXPECT_TRUE(bar.pose_free({{1.2, 1.2}, -std::numbers::pi / 4}));
}

// A pillar smaller than the pallet, wholly under it, crosses none of its edges.
TEST(FootprintSpace, APillarUnderThePalletDoesNotFit) {
  const PolygonData room{{{0, 0}, {6, 0}, {6, 6}, {0, 6}},
                         {{{2.9, 2.9}, {2.9, 3.1}, {3.1, 3.1}, {3.1, 2.9}}}};
  const FootprintSpace space(room, 1.2, 0.8, 0.0);
  EXPECT_FALSE(space.pose_free({{3, 3}, 0.3}));
  EXPECT_TRUE(space.pose_free({{4.5, 3}, 0.3}));
}
