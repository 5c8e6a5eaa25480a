// Ours: goals with a heading for the pallet's long axis (MdpConfig::observe_heading), beside the
// paper's MDP: the axis error, the observation's extra values, the reward and the success term,
// the environment drawing headed goals, and hindsight relabelling with them.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tsd/sim/push_env.hpp"
#include "tsd/sim/scripted_pusher.hpp"

using namespace tsd;
using namespace tsd::sim;

TEST(GoalHeading, TheAxisErrorIsModuloAHalfTurn) {
  EXPECT_NEAR(axis_error(0.1, 0.1 + M_PI), 0.0, 1e-12);  // the pallet turned half round
  EXPECT_NEAR(axis_error(0.0, M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(axis_error(0.2, -0.1), 0.3, 1e-12);
  EXPECT_NEAR(axis_error(3.0, -3.0), 2 * M_PI - 6.0, 1e-12);
  EXPECT_TRUE(std::isnan(axis_error(0.0, NAN)));
}

TEST(GoalHeading, FeaturesHoldTheAxisInTheRobotsFrameAndTheHeadingLeftOrNothing) {
  // Robot facing +y, pallet's axis along +x: the axis is 90° off the robot's heading, i.e.
  // cos 2φ = −1. The goal's heading 45° from the axis: cos 2ψ = 0, sin 2ψ = 1.
  const auto f = heading_features(Pose{{0, 0}, M_PI / 2}, 0.0, M_PI / 4);
  EXPECT_NEAR(f[0], -1.0, 1e-6);
  EXPECT_NEAR(f[1], 0.0, 1e-6);
  EXPECT_EQ(f[2], 1.0F);
  EXPECT_NEAR(f[3], 0.0, 1e-6);
  EXPECT_NEAR(f[4], 1.0, 1e-6);
  // The same pallet turned half round reads the same; no heading: all 0.
  const auto g = heading_features(Pose{{0, 0}, M_PI / 2}, M_PI, M_PI / 4);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(f[i], g[i], 1e-6) << i;
  const auto none = heading_features(Pose{{0, 0}, M_PI / 2}, 0.0, NAN);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(none[i], 0.0F) << i;
  // With the axis always shown (observe_axis_always): the axis, a 0 flag, no heading.
  const auto axis = heading_features(Pose{{0, 0}, M_PI / 2}, 0.0, NAN, true);
  EXPECT_NEAR(axis[0], -1.0, 1e-6);
  EXPECT_NEAR(axis[1], 0.0, 1e-6);
  for (int i = 2; i < 5; ++i) EXPECT_EQ(axis[i], 0.0F) << i;
  const auto headed = heading_features(Pose{{0, 0}, M_PI / 2}, 0.0, M_PI / 4, true);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(headed[i], f[i]) << i;  // a heading: as without
}

TEST(GoalHeading, AHeadedGoalIsReachedOnlyLinedUpAndPaysForTurningTowardsIt) {
  MdpConfig m;
  m.observe_heading = true;
  const Vec2 goal{0, 0};
  // At the goal but 0.3 rad off: no success; the progress term counts the turn towards it.
  const StepReward off =
      step_reward({-1, 0}, {0.1, 0}, {-1, 0}, {0.1, 0}, goal, false, false, m, 0.5, 0.3);
  EXPECT_FALSE(off.reached);
  EXPECT_NEAR(off.reward, m.w_heading * 0.2, 1e-12);
  const StepReward on =
      step_reward({-1, 0}, {0.1, 0}, {-1, 0}, {0.1, 0}, goal, false, false, m, 0.2, 0.1);
  EXPECT_TRUE(on.reached);
  EXPECT_EQ(on.reward, m.r_success);
  // No heading: the paper's reward.
  const StepReward paper = step_reward({-1, 0}, {0.5, 0}, {-1, 0}, {0.4, 0}, goal, false, false, m);
  EXPECT_NEAR(paper.reward, m.w1 * 0.1 + m.w2 * 0.1, 1e-12);  // the pallet nearer both
}

TEST(GoalHeading, TheEnvironmentDrawsHeadedGoalsAndObservesThem) {
  EnvConfig c;
  c.mdp.observe_heading = true;
  c.goal_heading_fraction = 0.5;
  auto env = PushEnv::sle(6, c);
  EXPECT_EQ(env->observation_size(), 33u);
  int headed = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const std::vector<float> obs = env->reset(seed);
    ASSERT_EQ(obs.size(), 33u);
    const bool h = std::isfinite(env->goal_heading());
    headed += h ? 1 : 0;
    EXPECT_EQ(obs[8], h ? 1.0F : 0.0F) << seed;  // the flag of the first frame
    if (h) {
      EXPECT_LE(std::abs(env->goal_heading()), M_PI / 2);
    }
  }
  EXPECT_GT(headed, 10);
  EXPECT_LT(headed, 30);
  // The placements are the paper's: the same seed starts the robot where it does without
  // headings.
  auto paper = PushEnv::sle(6, EnvConfig{});
  env->reset(7);
  paper->reset(7);
  EXPECT_EQ(env->world().robot().p.x, paper->world().robot().p.x);
  EXPECT_EQ(env->world().pallet().theta, paper->world().pallet().theta);
  // Without a share of headed goals the environment keeps the heading it is given.
  EnvConfig t;
  t.mdp.observe_heading = true;
  auto transport = PushEnv::sle(6, t);
  transport->set_goal_heading(0.4);
  const std::vector<float> obs = transport->reset(3);
  EXPECT_EQ(transport->goal_heading(), 0.4);
  EXPECT_EQ(obs[8], 1.0F);
  const std::vector<float> cleared = transport->set_goal_heading(NAN);
  EXPECT_EQ(cleared[8], 0.0F);
  EXPECT_EQ(cleared[19], 0.0F);  // every stacked frame
}

// Relabelling with the episode's own headed goal gives back every step bit for bit; the pallet's
// achieved pose is a goal it has reached, and the same place turned 0.2 rad is not.
TEST(GoalHeading, RelabellingWithTheOwnHeadedGoalReproducesEveryStep) {
  EnvConfig c;
  c.mdp.observe_heading = true;
  c.goal_heading_fraction = 1.0;
  auto env = PushEnv::sle(6, c);
  std::mt19937_64 rng(5);
  bool turned = false;  // the axis terms exercised
  for (std::uint64_t seed : {3, 4, 5}) {
    std::vector<std::vector<double>> states;
    const std::vector<float> first = env->reset(seed);
    states.push_back(env->state());
    const std::vector<double> goal{env->goal().x, env->goal().y, env->goal_heading()};
    ASSERT_TRUE(std::isfinite(goal[2]));
    EXPECT_EQ(env->observe_start(states, goal), first);
    ScriptedPusher pusher(c.sim);  // it goes for the pallet, so the pallet moves and turns
    for (std::size_t t = 1; t <= 600; ++t) {
      const std::size_t a =
          rng() % 4 == 0 ? rng() % kActionCount
                         : pusher.act(env->world().robot(), env->world().pallet(), env->goal());
      const StepOutcome out = env->step(a);
      states.push_back(env->state());
      turned = turned || states.back()[7] != states.front()[7];
      const Relabelled r = env->relabel(states, t, goal);
      ASSERT_EQ(r.observation, out.observation) << "seed " << seed << " step " << t;
      ASSERT_EQ(r.reward, out.reward) << "seed " << seed << " step " << t;
      ASSERT_EQ(r.terminated, out.terminated) << "seed " << seed << " step " << t;
      if (out.terminated || out.truncated) break;
    }
  }
  EXPECT_TRUE(turned) << "the pallet never turned";
  const std::vector<double> here = env->achieved_goal(env->state());
  ASSERT_EQ(here.size(), 3u);
  EXPECT_TRUE(env->reached(env->state(), here));
  EXPECT_FALSE(env->reached(env->state(), std::vector<double>{here[0], here[1], here[2] + 0.2}));
  EXPECT_TRUE(env->reached(env->state(), std::vector<double>{here[0], here[1], here[2] + M_PI}));
  EXPECT_TRUE(env->reached(env->state(), std::vector<double>{here[0], here[1]}));
}
