// Physics properties of the pushing world (issue 3): the drive can really push, pushing
// straight goes straight, off-centre turns, the pallet stops, nothing passes through walls.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "tsd/core/sha256.hpp"
#include "tsd/sim/push_world.hpp"

using namespace tsd;
using namespace tsd::sim;

namespace {
const std::vector<Ring> kRoom{{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}};
}  // namespace

TEST(Physics, PushingTheLongFaceStraightMovesThePalletForwardWithLittleTurn) {
  // Robot behind the pallet's 1.2 m face (pallet's local y axis points at the robot's heading).
  PushWorld w(SimConfig{}, kRoom, Pose{{0, -1.0}, 1.5707963}, Pose{{0, 0}, 0});
  for (int i = 0; i < 25; ++i) w.step(0.3, 0);  // 5 s
  EXPECT_GT(w.pallet().p.y, 0.6);
  EXPECT_NEAR(w.pallet().p.x, 0.0, 0.05);
  EXPECT_LT(std::abs(wrap_angle(w.pallet().theta)), 0.05);
}

TEST(Physics, PushingNearACornerTurnsThePallet) {
  PushWorld w(SimConfig{}, kRoom, Pose{{0.45, -1.0}, 1.5707963}, Pose{{0, 0}, 0});
  for (int i = 0; i < 15; ++i) w.step(0.3, 0);
  EXPECT_GT(std::abs(wrap_angle(w.pallet().theta)), 0.15);
}

TEST(Physics, PalletStopsWithinCentimetresOnceTheRobotStops) {
  PushWorld w(SimConfig{}, kRoom, Pose{{-1.0, 0}, 0}, Pose{{0, 0}, 0});
  for (int i = 0; i < 15; ++i) w.step(0.3, 0);
  ASSERT_GT(w.pallet_speed(), 0.2);
  const Vec2 before = w.pallet().p;
  for (int i = 0; i < 10; ++i) w.step(-0.3, 0);  // back away
  EXPECT_LT(distance(before, w.pallet().p), 0.03);
  EXPECT_LT(w.pallet_speed(), 1e-3);
}

// Regression: Box2D 2.4 chains collide on one side only; wound the wrong way, the robot drove
// out of the arena.
TEST(Physics, NeitherBodyPassesThroughAWallAtFullSpeed) {
  // Push the pallet into the +x wall, then keep driving for thousands of steps.
  PushWorld w(SimConfig{}, kRoom, Pose{{-1.0, 0.1}, 0}, Pose{{0, 0}, 0});
  for (int i = 0; i < 3000; ++i) {
    w.step(0.3, i % 200 < 100 ? 0.0 : 0.5);
    ASSERT_LT(w.pallet().p.x, 5.0 - 0.39) << "step " << i;
    ASSERT_LT(std::abs(w.robot().p.x), 5.0 - 0.13) << "step " << i;
    ASSERT_LT(std::abs(w.robot().p.y), 5.0 - 0.13) << "step " << i;
  }
}

TEST(Physics, TheRobotCannotDriveThroughThePallet) {
  PushWorld w(SimConfig{}, kRoom, Pose{{-1.0, 0}, 0}, Pose{{0, 0}, 0});
  for (int i = 0; i < 50; ++i) {
    w.step(0.3, 0);
    const double gap = (w.pallet().p.x - 0.6) - (w.robot().p.x + 0.1405);
    ASSERT_GT(gap, -0.02) << "step " << i;
  }
}

TEST(Physics, TheDriveOvercomesPalletFriction) {
  // The pitfall: a velocity-reset controller caps near m·v/dt ≈ 27 N, under the
  // 44 N of a 15 kg pallet at μ 0.3, and nothing moves. Ours pushes at close to full speed.
  PushWorld w(SimConfig{}, kRoom, Pose{{-0.74, 0}, 0}, Pose{{0, 0}, 0});
  for (int i = 0; i < 10; ++i) w.step(0.3, 0);
  EXPECT_GT(w.pallet_speed(), 0.25);
}

TEST(Physics, SameInputsSameTrajectory) {
  auto run = [] {
    PushWorld w(SimConfig{}, kRoom, Pose{{-1.0, 0.2}, 0.1}, Pose{{0, 0}, 0.3});
    double h = 0;
    for (int i = 0; i < 200; ++i) {
      w.step(i % 3 ? 0.3 : -0.3, i % 5 ? 0.5 : -1.0);
      h = h * 1.000001 + w.pallet().p.x * 3 + w.pallet().p.y * 7 + w.robot().theta;
    }
    return h;
  };
  EXPECT_EQ(run(), run());
}

// A golden digest of one trajectory (every pose, in hex floats) pins the physics across
// versions: a Box2D update, a change of compiler flags or of the world's constants that moves
// any pose by one bit fails here (as Box2D's own determinism test pins one). The digest was
// printed by this test on Debian 12 (Box2D 2.4.1, GCC 12, x86-64, -ffp-contract=off); when a
// change is meant, pin the new one and say why in its commit. Both floors are pinned: the
// default (friction over a 3 × 3 grid since 2026-12-25) and the friction joint before it.
TEST(Physics, GoldenTrajectoryDigest) {
  auto digest = [](const SimConfig& c) {
    PushWorld w(c, kRoom, Pose{{-1.0, 0.2}, 0.1}, Pose{{0, 0}, 0.3});
    std::string trace;
    for (int i = 0; i < 400; ++i) {
      w.step(i % 3 ? 0.3 : -0.3, i % 5 ? 0.5 : -1.0);
      trace += fmt::format("{:a} {:a} {:a} {:a} {:a} {:a}\n", w.robot().p.x, w.robot().p.y,
                           w.robot().theta, w.pallet().p.x, w.pallet().p.y, w.pallet().theta);
    }
    return sha256_hex(trace);
  };
  SimConfig joint;
  joint.pallet_friction_grid = 1;
  EXPECT_EQ(digest(SimConfig{}),
            "64be6bac3a35d3987f42980aadb0ddaa1713d1c1d1c307e5d90462f87931ab43");
  EXPECT_EQ(digest(joint), "408799cff92dbef4b98587fea284c572e93542cbf8a0bed9b3377f74be6b1e49");
}

// On the friction joint (friction_grid 1, the default until 2026-12-25) the floor limits the
// pallet's sliding and its turning each on its own: the robot 0.35 m off the pallet's axis, its
// face on the outer 0.2 m of the pallet's (nearer the axis than the footprint's mean radius, 0.39
// m), turns it while it sets the pallet moving, pushing harder than the floor holds it back, and
// not while it slides. So the scripted pusher breaks off such a push that does not turn the pallet
// and pushes again.
TEST(Physics, APushNearTheCornerTurnsASlidingPalletOnlyAsItSetsItMoving) {
  SimConfig joint;
  joint.pallet_friction_grid = 1;
  PushWorld w(joint, kRoom, Pose{{-0.75, 0.35}, 0}, Pose{{0, 0}, 0});
  auto push = [&](int steps) {
    const double from = w.pallet().theta;
    for (int i = 0; i < steps; ++i) w.step(0.3, 0);
    return wrap_angle(w.pallet().theta - from);
  };
  const double setting_off = push(4);
  const double sliding = push(4);
  for (int i = 0; i < 2; ++i) w.step(-0.3, 0);  // back off: the pallet stops
  ASSERT_LT(w.pallet_speed(), 1e-3);
  const double again = push(8);
  // (Measured: −0.040, −0.001, −0.040 rad: clockwise, pushed left of its centre; 0.63 m on.)
  EXPECT_LT(setting_off, -0.03);
  EXPECT_GT(sliding, -0.003);
  EXPECT_LT(again, -0.03);
  EXPECT_GT(w.pallet().p.x, 0.3);  // it slid on all the while
}

// With friction over a grid of points (SimConfig::pallet_friction_grid, the default) the floor's
// force and moment share one limit, as friction over a patch does: the same push near the corner
// turns the pallet while it slides as well.
TEST(Physics, WithFrictionOverAGridAPushNearTheCornerTurnsASlidingPallet) {
  SimConfig c;
  c.pallet_friction_grid = 3;
  PushWorld w(c, kRoom, Pose{{-0.75, 0.35}, 0}, Pose{{0, 0}, 0});
  auto push = [&](int steps) {
    const double from = w.pallet().theta;
    for (int i = 0; i < steps; ++i) w.step(0.3, 0);
    return wrap_angle(w.pallet().theta - from);
  };
  push(4);
  const double sliding = push(4);
  EXPECT_LT(sliding, -0.03);
  // At rest it stays put: the points hold it as the one joint does.
  for (int i = 0; i < 3; ++i) w.step(-0.3, 0);
  const Pose stopped = w.pallet();
  for (int i = 0; i < 10; ++i) w.step(0, 0);
  EXPECT_LT(distance(w.pallet().p, stopped.p), 0.01);
}
