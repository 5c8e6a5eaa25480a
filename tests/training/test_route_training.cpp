// Ours: training for routes through narrow places — courses planned for the pallet's rectangle
// (right-angled corridors, rooms joined by doors), a model that observes the route ahead and the
// walls, and imitation on whole transport runs through the courses.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/generators.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/learning/presets.hpp"
#include "tsd/modelio/model_dir.hpp"
#include "tsd/training/courses.hpp"
#include "tsd/training/sle_training.hpp"
#include "tsd/training/transport_imitation.hpp"

using namespace tsd;

TEST(Generators, RightAngledCorridorsTurnOnlyByRightAngles) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const geometry::Map m = geometry::make_random_right_angled_corridor(seed, 5, 1.3);
    ASSERT_EQ(m.parts.size(), 1U);
    const Ring& ring = m.parts.front().outer;
    // A corridor of width w turned only by right angles has only right-angled corners.
    int corners = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[(i + ring.size() - 1) % ring.size()];
      const Vec2 b = ring[i];
      const Vec2 c = ring[(i + 1) % ring.size()];
      const double turn = std::atan2(cross(b - a, c - b), dot(b - a, c - b));
      if (std::abs(turn) > 1e-6) {
        ++corners;
        EXPECT_NEAR(std::abs(turn), M_PI / 2, 1e-6) << seed << " at " << i;
      }
    }
    EXPECT_GE(corners, 4 + 2 * 4) << seed;  // the ends and both sides of each of 4 turns
  }
}

TEST(Generators, RoomsAreJoinedByDoorsAndHoldStartAndGoal) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const geometry::Map m = geometry::make_random_rooms(seed, 3);
    // Valid by the map reader's rules (GEOS), start and goal inside.
    const geometry::Map read = geometry::parse_map_wkt(geometry::to_wkt(m), "rooms");
    ASSERT_EQ(read.parts.size(), 1U);
    ASSERT_TRUE(m.start && m.goal);
    EXPECT_LT(m.start->x, m.goal->x);
    // Two doors: the vertical edges 0.2 m apart facing each other, 1.0–1.3 m high.
    const Ring& ring = m.parts.front().outer;
    EXPECT_EQ(ring.size(), 4U + 2U * 8U);
  }
  EXPECT_THROW(geometry::make_random_rooms(1, 1), Error);
}

TEST(Courses, FootprintCoursesCarryHeadingsAndRoomsWhenAsked) {
  training::CourseSpec spec;
  spec.count = 6;
  spec.seed = 5;
  spec.footprint = true;
  spec.lmax_m = 4.0;
  spec.min_width_m = 1.2;
  spec.max_width_m = 1.5;
  spec.right_angles = true;
  spec.rooms_fraction = 0.5;
  const std::vector<sim::Course> courses = training::make_courses(spec);
  ASSERT_EQ(courses.size(), 6U);
  int narrow = 0;
  for (const sim::Course& c : courses) {
    ASSERT_EQ(c.headings.size(), c.route.size());
    EXPECT_TRUE(std::isnan(c.headings.front()));
    int headed = 0;
    for (std::size_t k = 1; k < c.headings.size(); ++k) headed += std::isfinite(c.headings[k]);
    narrow += headed > 0;
  }
  EXPECT_GT(narrow, 0) << "passages narrower than the disc have headings";
  spec.rooms_fraction = 1.5;
  EXPECT_THROW(training::make_courses(spec), Error);
}

TEST(TransportImitation, RunsThroughCoursesAreLabelledAndTheSameOnAnyThreadCount) {
  training::CourseSpec spec;
  spec.count = 4;
  spec.seed = 2;
  spec.footprint = true;
  spec.lmax_m = 4.0;
  spec.min_width_m = 1.3;
  spec.max_width_m = 1.5;
  spec.right_angles = true;
  spec.min_legs = 2;
  spec.max_legs = 2;
  const std::vector<sim::Course> courses = training::make_courses(spec);
  sim::EnvConfig env;
  env.mdp.observe_heading = true;
  env.mdp.observe_axis_always = true;
  env.mdp.observe_route = true;
  learning::TrainConfig c = learning::imitate_preset();
  c.dqn.network.inputs = static_cast<int>(sim::frame_size(env.mdp)) * env.mdp.frames;
  c.unit_episodes = 4;
  c.test_episodes = 4;
  c.confirm_episodes = 4;
  c.iterations_per_episode = 5;
  c.batch = 32;
  c.max_units = 1;
  c.min_units = 1;
  const learning::TrainResult one = training::imitate_in_transport(courses, env, 4.0, c, 3, 1);
  const learning::TrainResult two = training::imitate_in_transport(courses, env, 4.0, c, 3, 2);
  ASSERT_EQ(one.units.size(), 1U);
  EXPECT_GT(one.demo_transitions, 0);
  EXPECT_GE(one.expert_success, 0.0);
  EXPECT_EQ(one.demo_transitions, two.demo_transitions);
  EXPECT_EQ(one.units[0].success_rate, two.units[0].success_rate);
  ASSERT_EQ(one.best_params.weights.size(), two.best_params.weights.size());
  for (std::size_t l = 0; l < one.best_params.weights.size(); ++l) {
    EXPECT_TRUE(one.best_params.weights[l] == two.best_params.weights[l]) << l;
    EXPECT_TRUE(one.best_params.biases[l] == two.best_params.biases[l]) << l;
  }
  // No course with a route for the pallet: refused.
  EXPECT_THROW(training::imitate_in_transport({}, env, 4.0, c, 3, 1), Error);
}

TEST(TransportImitation, AModelOfTheRouteRecordsItAndIsRefusedWithoutImitation) {
  training::SleTrainingRequest req;
  req.sle_m = 6;
  req.preset = "rl";
  req.goal_heading = 0.5;
  req.axis_always = true;
  req.observe_route = true;
  req.out_dir = ::testing::TempDir() + "/tsd_route_refused";
  try {
    training::train_in_sle(req);
    ADD_FAILURE() << "a route observation trained by reward";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_EQ(e.subject(), "--observe-route");
  }
  req.preset = "imitate";
  req.observe_route = false;
  req.in_transport = true;
  try {
    training::train_in_sle(req);
    ADD_FAILURE() << "runs through no courses";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "--in-transport");
  }
}
