// Rectangles against walls in plain geometry (sim/src/footprint): what the scripted pusher
// checks before it turns the pallet where it stands.

#include <gtest/gtest.h>

#include <cmath>

#include "footprint.hpp"

using namespace tsd;
using namespace tsd::sim;

namespace {

// maps/l_corridor.wkt: two 1.3 m arms meeting at the corner square [0, 1.3]².
const std::vector<Ring> kL{{{0, 0}, {12, 0}, {12, 1.3}, {1.3, 1.3}, {1.3, 12}, {0, 12}}};

}  // namespace

TEST(Footprint, APalletFitsLengthwiseInTheArmNotTurnedOrGrown) {
  EXPECT_TRUE(detail::fits(kL, Pose{{6, 0.65}, 0}, 1.2, 0.8, 0.02));
  EXPECT_TRUE(detail::fits(kL, Pose{{6, 0.65}, M_PI}, 1.2, 0.8, 0.02));
  // Turned by 45° it needs 1.41 m across.
  EXPECT_FALSE(detail::fits(kL, Pose{{6, 0.65}, M_PI / 4}, 1.2, 0.8, 0.02));
  // Grown by 0.3 m on every side it is 1.4 m wide.
  EXPECT_FALSE(detail::fits(kL, Pose{{6, 0.65}, 0}, 1.2, 0.8, 0.3));
  // Out of the map altogether.
  EXPECT_FALSE(detail::fits(kL, Pose{{6, 5}, 0}, 1.2, 0.8, 0.0));
}

// Every corner in free space is not enough: a bar across the inner corner has the wall's corner
// poking through its long side.
TEST(Footprint, AnEdgeThroughTheInnerCornerDoesNotFit) {
  const Pose across{{1.28, 1.28}, -M_PI / 4};
  for (const Vec2 c : detail::corners(across, 1.2, 0.1)) EXPECT_TRUE(detail::inside(kL, c));
  EXPECT_FALSE(detail::fits(kL, across, 1.2, 0.1, 0.0));
  // Moved back off the corner it fits.
  EXPECT_TRUE(detail::fits(kL, Pose{{1.2, 1.2}, -M_PI / 4}, 1.2, 0.1, 0.0));
}

// A pillar smaller than the pallet, wholly under it, crosses none of its edges.
TEST(Footprint, APillarUnderThePalletDoesNotFit) {
  const std::vector<Ring> room{{{0, 0}, {6, 0}, {6, 6}, {0, 6}},
                               {{2.9, 2.9}, {2.9, 3.1}, {3.1, 3.1}, {3.1, 2.9}}};
  EXPECT_FALSE(detail::fits(room, Pose{{3, 3}, 0.3}, 1.2, 0.8, 0.0));
  EXPECT_TRUE(detail::fits(room, Pose{{4.5, 3}, 0.3}, 1.2, 0.8, 0.0));
}
