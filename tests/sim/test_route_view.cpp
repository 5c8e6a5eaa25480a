// Ours: what a model that observes the route (MdpConfig::observe_route) sees beside the goal's
// heading: the route ahead (route_ahead, route_features), range readings to the walls
// (wall_ranges), and a course with headings telling them as transport does.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tsd/core/error.hpp"
#include "tsd/sim/mdp.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/sim/turn_ahead.hpp"
#include "tsd/sim/wall_rays.hpp"

using namespace tsd;
using namespace tsd::sim;

namespace {

/// A 4 × 2 m room from the origin.
const std::vector<Ring> kRoom{{{0, 0}, {4, 0}, {4, 2}, {0, 2}}};

}  // namespace

TEST(WallRanges, ReadTheNearestWallAlongEachRayCappedAtTheRange) {
  const auto r = wall_ranges(kRoom, {1, 0.5}, 0.0, 4, 10.0);
  ASSERT_EQ(r.size(), 4U);
  EXPECT_NEAR(r[0], 3.0, 1e-12);  // +x
  EXPECT_NEAR(r[1], 1.5, 1e-12);  // +y
  EXPECT_NEAR(r[2], 1.0, 1e-12);  // −x
  EXPECT_NEAR(r[3], 0.5, 1e-12);  // −y
  // The first ray turned to +y, and the cap.
  const auto t = wall_ranges(kRoom, {1, 0.5}, M_PI / 2, 4, 1.2);
  EXPECT_NEAR(t[0], 1.2, 1e-12);
  EXPECT_NEAR(t[1], 1.0, 1e-12);
  EXPECT_NEAR(t[2], 0.5, 1e-12);
  EXPECT_NEAR(t[3], 1.2, 1e-12);
  // A diagonal ray into the corner, and a hole in front.
  const auto d = wall_ranges(kRoom, {1, 1}, M_PI / 4, 1, 10.0);
  EXPECT_NEAR(d[0], std::sqrt(2.0), 1e-12);
  std::vector<Ring> holed = kRoom;
  holed.push_back({{2, 0.8}, {2.4, 0.8}, {2.4, 1.2}, {2, 1.2}});
  EXPECT_NEAR(wall_ranges(holed, {1, 1}, 0.0, 1, 10.0)[0], 1.0, 1e-12);
}

TEST(RouteAhead, TellsTheHeadingThePointAfterAndTheFirstTurn) {
  const std::vector<Vec2> pts{{0, 0}, {2, 0}, {4, 0}, {4, 2}, {4, 4}};
  const std::vector<double> h{0.0, 0.0, 0.05, M_PI / 2, M_PI / 2};
  const RouteAhead a = route_ahead(pts, h, 1);
  EXPECT_EQ(a.heading, 0.0);
  ASSERT_TRUE(a.after.has_value());
  EXPECT_EQ(a.after->p, (Vec2{4, 0}));
  ASSERT_TRUE(a.turn.has_value());  // 0.05 rad is no turn; π/2 is
  EXPECT_EQ(a.turn->at.p, (Vec2{4, 0}));
  EXPECT_EQ(a.turn->towards, (Vec2{4, 2}));
  EXPECT_NEAR(a.turn->to_rad, M_PI / 2, 1e-12);
  // At the last point: no point after and no turn; no headings: nothing.
  const RouteAhead last = route_ahead(pts, h, 4);
  EXPECT_FALSE(last.after.has_value());
  EXPECT_FALSE(last.turn.has_value());
  const RouteAhead none = route_ahead(pts, {}, 1);
  EXPECT_TRUE(std::isnan(none.heading));
  EXPECT_FALSE(none.after.has_value());
  // A point without a heading stops the search for a turn.
  const RouteAhead cut = route_ahead(pts, {0.0, 0.0, NAN, M_PI / 2, M_PI / 2}, 1);
  EXPECT_FALSE(cut.turn.has_value());
}

TEST(RouteFeatures, HoldTheNextPointAndTheTurnInTheRobotsFrame) {
  // Robot at the origin facing +y; the point after 2 m to its left (bearing +90°... along −x).
  const Pose robot{{0, 0}, M_PI / 2};
  const auto f = route_features(robot, 0.0, Pose{{-2, 0}, M_PI / 4}, std::nullopt);
  EXPECT_EQ(f[0], 1.0F);
  EXPECT_NEAR(f[1], 2.0, 1e-6);
  EXPECT_NEAR(f[2], 0.0, 1e-6);  // cos of +90°
  EXPECT_NEAR(f[3], 1.0, 1e-6);
  EXPECT_NEAR(f[4], 0.0, 1e-6);  // 2(π/4 − 0): cos 0, sin 1
  EXPECT_NEAR(f[5], 1.0, 1e-6);
  for (int i = 6; i < 12; ++i) EXPECT_EQ(f[i], 0.0F) << i;  // no turn
  const auto t =
      route_features(robot, 0.0, std::nullopt, TurnAhead{{{0, 3}, 0.0}, M_PI / 2, {1, 3}});
  for (int i = 0; i < 6; ++i) EXPECT_EQ(t[i], 0.0F) << i;
  EXPECT_EQ(t[6], 1.0F);
  EXPECT_NEAR(t[7], 3.0, 1e-6);
  EXPECT_NEAR(t[8], 1.0, 1e-6);    // straight ahead
  EXPECT_NEAR(t[10], -1.0, 1e-6);  // cos 2(π/2 − 0)
  // Distances capped: a turn farther on looks the same.
  EXPECT_NEAR(route_features(robot, 0.0, Pose{{-2, 0}, M_PI / 4}, std::nullopt, 1.5)[1], 1.5, 1e-6);
  // A point after without a heading: its position only.
  const auto p = route_features(robot, 0.0, Pose{{0, 1}, NAN}, std::nullopt);
  EXPECT_EQ(p[0], 1.0F);
  EXPECT_EQ(p[4], 0.0F);
  EXPECT_EQ(p[5], 0.0F);
}

TEST(RouteView, TheObservationGrowsByTheRouteAndTheReadingsAndNeedsHeadings) {
  MdpConfig m;
  m.observe_heading = true;
  EXPECT_EQ(frame_size(m), 11U);
  m.observe_route = true;
  EXPECT_EQ(frame_size(m), 11U + 12U + 8U);
  m.wall_rays = 0;
  EXPECT_THROW(m.validate(), Error);
  m.wall_rays = 8;
  m.observe_heading = false;
  EXPECT_THROW(m.validate(), Error);
}

TEST(RouteView, ACourseWithHeadingsTellsItsRouteAndJudgesWaypointsByPosition) {
  EnvConfig c;
  c.mdp.observe_heading = true;
  c.mdp.observe_axis_always = true;
  c.mdp.observe_route = true;
  c.course_fraction = 1.0;
  c.course_chain = 3;
  auto env = PushEnv::sle(6.0, c);
  auto courses = std::make_shared<std::vector<Course>>();
  Course course;
  course.walls = {{{-1, -1.5}, {12, -1.5}, {12, 1.5}, {-1, 1.5}}};
  course.route = {{0, 0}, {3, 0}, {6, 0}, {9, 0}, {11, 0}};
  course.headings = {NAN, 0.0, 0.0, M_PI / 2, M_PI / 2};
  courses->push_back(course);
  env->set_courses(courses);
  const std::vector<float> obs = env->reset(7);
  ASSERT_TRUE(env->on_course());
  ASSERT_EQ(obs.size(), 3U * 31U);
  // The goal in force is one of the route's, with its heading, the point after and the turn.
  const Vec2 g = env->goal();
  std::size_t k = 1;
  while (k < course.route.size() && !(course.route[k] == g)) ++k;
  ASSERT_LT(k, course.route.size());
  EXPECT_EQ(env->goal_heading(), course.headings[k]);
  if (k + 1 < course.route.size()) {
    ASSERT_TRUE(env->goal_after().has_value());
    EXPECT_EQ(env->goal_after()->p, course.route[k + 1]);
    EXPECT_TRUE(std::isnan(env->heading_to_reach()));  // a waypoint: its position alone
    EXPECT_EQ(obs[11], 1.0F);                          // the point after, observed
  } else {
    EXPECT_EQ(env->heading_to_reach(), course.headings[k]);
  }
  // The readings: the walls 1.5 m either side of the route, 8 rays from the pallet's centre.
  const Pose pallet = env->world().pallet();
  const auto rays = wall_ranges(env->walls(), pallet.p, env->world().robot().theta, 8, 3.0);
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(obs[2 * 31 + 23 + i], static_cast<float>(rays[i]));
  // An arena episode after a course's forgets the course's route ahead.
  c.course_fraction = 0.5;
  auto mixed = PushEnv::sle(6.0, c);
  mixed->set_courses(courses);
  bool was_on_course = false;
  bool checked = false;
  for (std::uint64_t seed = 1; seed < 100 && !checked; ++seed) {
    mixed->reset(seed);
    if (!mixed->on_course() && was_on_course) {
      EXPECT_FALSE(mixed->goal_after().has_value());
      EXPECT_FALSE(mixed->turn_ahead().has_value());
      checked = true;
    }
    was_on_course = mixed->on_course();
  }
  EXPECT_TRUE(checked);
  // A course without headings after one with them: told nothing, the heading forgotten too.
  auto two = std::make_shared<std::vector<Course>>(*courses);
  Course bare = course;
  bare.headings.clear();
  bare.walls = {{{-1, -2}, {12, -2}, {12, 2}, {-1, 2}}};  // (told apart by its walls)
  two->push_back(bare);
  EnvConfig e = c;
  e.course_fraction = 1.0;
  auto either = PushEnv::sle(6.0, e);
  either->set_courses(two);
  bool after_headed = false;
  bool seen = false;
  for (std::uint64_t seed = 1; seed < 200 && !seen; ++seed) {
    either->reset(seed);
    const bool on_bare = either->walls() == bare.walls;
    if (on_bare && after_headed) {
      EXPECT_TRUE(std::isnan(either->goal_heading()));
      EXPECT_FALSE(either->goal_after().has_value());
      EXPECT_FALSE(either->turn_ahead().has_value());
      seen = true;
    }
    after_headed = !on_bare;
  }
  EXPECT_TRUE(seen);
  // Headings must be one per route point.
  auto wrong = std::make_shared<std::vector<Course>>(*courses);
  wrong->front().headings.pop_back();
  EXPECT_THROW(mixed->set_courses(wrong), Error);
}
