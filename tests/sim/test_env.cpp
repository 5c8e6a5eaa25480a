// The paper's MDP in the environment: observation eq. (2)–(3), actions eq. (4), reward eq. (5),
// episodes and determinism, and the scripted pusher's success in the 6 m SLE.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tsd/core/error.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/sim/scripted_pusher.hpp"

using namespace tsd;
using namespace tsd::sim;

TEST(Mdp, ObservationOfAConstructedState) {
  // Robot at (1 0) facing +y; object at (1 2): 2 m straight ahead; goal at (0 0): 1 m to the
  // west, which is on the robot's left (bearing +90°).
  const auto f = frame_observation(Pose{{1, 0}, M_PI / 2}, {1, 2}, {0, 0});
  EXPECT_FLOAT_EQ(f[0], 2.0f);
  EXPECT_FLOAT_EQ(f[1], 1.0f);
  EXPECT_NEAR(f[2], 1.0, 1e-6);  // cos 0
  EXPECT_NEAR(f[3], 0.0, 1e-6);  // sin 0
  EXPECT_NEAR(f[4], 0.0, 1e-6);  // cos(+90°)
  EXPECT_NEAR(f[5], 1.0, 1e-6);
}

TEST(Mdp, ActionsAreEquationFourWithLeftTurningLeft) {
  const MdpConfig m;
  EXPECT_EQ(command_of(kB, m).v, -0.3);
  EXPECT_EQ(command_of(kF, m).v, 0.3);
  EXPECT_EQ(command_of(kLT, m).omega, 0.5);  // counter-clockwise: left
  EXPECT_EQ(command_of(kRT, m).omega, -0.5);
  EXPECT_EQ(command_of(kFL, m).omega, 1.0);
  EXPECT_EQ(command_of(kFR, m).omega, -1.0);
  EXPECT_EQ(command_of(kBL, m).v, -0.3);
  EXPECT_EQ(command_of(kBR, m).omega, -1.0);
  EXPECT_STREQ(action_name(kFL), "FL");
}

TEST(Env, ResetStacksIdenticalFramesAndStepShiftsThem) {
  auto env = PushEnv::sle(6, EnvConfig{});
  const auto obs = env->reset(3);
  ASSERT_EQ(obs.size(), 18u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(obs[k], obs[6 + k]);
    EXPECT_EQ(obs[k], obs[12 + k]);
  }
  const auto out = env->step(kF);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(out.observation[k], obs[12 + k]);  // oldest dropped
}

TEST(Env, RewardIsProgressAwayFromWalls) {
  // Robot 0.8 m behind the pallet's face, pushing towards the goal: w1·Δd(g,o) + w2·Δd(r,o).
  auto env = PushEnv::sle(8, EnvConfig{});
  env->reset_to({Pose{{-1.0, 0}, 0}, Pose{{1.5, 0}, M_PI / 2}});
  env->set_goal({3.0, 0.0});
  const Pose r0 = env->world().robot();
  const Pose o0 = env->world().pallet();
  const auto out = env->step(kF);
  const double dd_og = distance(o0.p, {3, 0}) - distance(env->world().pallet().p, {3, 0});
  const double dd_ro =
      distance(r0.p, o0.p) - distance(env->world().robot().p, env->world().pallet().p);
  EXPECT_NEAR(out.reward, 1.0 * dd_og + 0.1 * dd_ro, 1e-9);
  EXPECT_GT(dd_ro, 0.0);
  EXPECT_FALSE(out.terminated);
}

TEST(Env, WallAndSuccessTermsOfEquationFive) {
  auto env = PushEnv::sle(6, EnvConfig{});
  // Robot against the wall (gap < ε_margin): r_collision.
  env->reset_to({Pose{{-2.8, 0}, M_PI / 2}, Pose{{1.0, 1.0}, 0}});
  EXPECT_DOUBLE_EQ(env->step(kLT).reward, -0.05);
  // Pallet against the wall: 2·r_collision, whatever the robot does.
  env->reset_to({Pose{{0, 0}, 0}, Pose{{2.35, 0}, 0}});
  EXPECT_DOUBLE_EQ(env->step(kLT).reward, -0.1);
  // Pallet within ε_success of the goal: r_success and the episode ends.
  env->reset_to({Pose{{-1.0, 0}, 0}, Pose{{0.2, 0}, 0}});
  const auto out = env->step(kLT);
  EXPECT_DOUBLE_EQ(out.reward, 1.0);
  EXPECT_TRUE(out.terminated);
  EXPECT_EQ(out.ending, Ending::kSuccess);
}

TEST(Env, EpisodesTruncateAtTheStepLimit) {
  EnvConfig c;
  c.mdp.max_steps = 5;
  auto env = PushEnv::sle(6, c);
  env->reset(1);
  StepOutcome out;
  for (int i = 0; i < 5; ++i) out = env->step(kLT);
  EXPECT_TRUE(out.truncated);
  EXPECT_EQ(out.ending, Ending::kStepLimit);
}

TEST(Env, SameSeedSameEpisodeDifferentSeedsDiffer) {
  auto hash = [](std::uint64_t seed) {
    auto env = PushEnv::sle(6, EnvConfig{});
    env->reset(seed);
    double h = 0;
    for (int i = 0; i < 300; ++i) {
      const auto out = env->step(static_cast<std::size_t>((i * 7 + i / 13) % 8));
      for (float v : out.observation) h = h * 1.0000001 + v;
    }
    return h;
  };
  EXPECT_EQ(hash(11), hash(11));
  EXPECT_NE(hash(11), hash(12));
}

TEST(Env, PlacementKeepsBodiesApartAndInside) {
  auto env = PushEnv::sle(6, EnvConfig{});
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    env->reset(seed);
    EXPECT_GE(env->world().robot_wall_gap(0.5), 0.05) << seed;
    EXPECT_GE(env->world().pallet_wall_gap(0.5), 0.05) << seed;
    EXPECT_FALSE(env->world().robot_touches_pallet()) << seed;
    EXPECT_GT(distance(env->world().pallet().p, env->goal()), 0.6) << seed;
  }
}

// A start in a corridor 1.3 m wide (maps/l_corridor.wkt's), where the pallet cannot keep
// pallet_wall_gap_m from the walls: it is placed place_gap_m from them, lengthwise, and the robot
// behind it (away from the goal), for it could not get round it.
TEST(Env, ANarrowStartPutsTheRobotBehindThePallet) {
  geometry::PolygonData l_corridor;
  l_corridor.outer = {{0, 0}, {12, 0}, {12, 1.3}, {1.3, 1.3}, {1.3, 12}, {0, 12}};
  const Vec2 goal{7.3, 0.65};
  auto env = PushEnv::on_map(l_corridor, Vec2{10.5, 0.65}, goal, EnvConfig{});
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    env->reset(seed);
    const Pose pallet = env->world().pallet();
    const Pose robot = env->world().robot();
    EXPECT_GE(env->world().pallet_wall_gap(0.5), 0.05) << seed;
    EXPECT_GE(env->world().robot_wall_gap(0.5), 0.05) << seed;
    EXPECT_LT(std::abs(std::sin(pallet.theta)), 0.4) << seed;  // lengthwise: it fits no other way
    EXPECT_GT(robot.p.x, pallet.p.x + 0.6) << seed;            // behind it, away from the goal
  }
}

// maps/corridor.wkt's start, in a corner 1.5 m from two walls, the first sub-goal 4 m east:
// by default the robot starts on any side of the pallet (some starts put it between the pallet
// and the goal); with robot_behind only on the side away from the goal, clear of the pallet's
// back face along the line to the goal, and as apart from walls and pallet as ever.
TEST(Env, RobotBehindStartsTheRobotOnThePalletsSideAwayFromTheGoal) {
  geometry::PolygonData corridor;
  corridor.outer = {{0, 0}, {11, 0}, {11, 3}, {0, 3}};
  const Vec2 goal{5.5, 1.7};
  auto ahead = [&](bool behind) {
    EnvConfig ec;
    ec.robot_behind = behind;
    auto env = PushEnv::on_map(corridor, Vec2{1.5, 1.5}, goal, ec);
    int in_front = 0;
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
      env->reset(seed);
      const Pose pallet = env->world().pallet();
      const Vec2 u = (1.0 / distance(goal, pallet.p)) * (goal - pallet.p);
      EXPECT_GE(env->world().robot_wall_gap(0.5), 0.05) << seed;
      EXPECT_FALSE(env->world().robot_touches_pallet()) << seed;
      in_front += dot(env->world().robot().p - pallet.p, u) > 0 ? 1 : 0;
      if (behind) {
        // (The pallet's half extent along u, at least its half width 0.4 m, the robot's half
        // length 0.14 m and room_behind_m 0.2 m, less 0.1 m.)
        EXPECT_LT(dot(env->world().robot().p - pallet.p, u), -0.64) << seed;
      }
    }
    return in_front;
  };
  EXPECT_GT(ahead(false), 30);  // (measured: 61 of 100)
  EXPECT_EQ(ahead(true), 0);
}

TEST(ScriptedPusher, SolvesTheSixMetreSle) {
  auto env = PushEnv::sle(6, EnvConfig{});
  const RolloutSummary scripted = run_episodes(*env, scripted_policy(), 100, 1, false);
  EXPECT_GE(scripted.successes, 90u);
  const RolloutSummary random = run_episodes(*env, random_policy(), 100, 1, false);
  EXPECT_LE(random.successes, 10u);
}

// Given a heading for the pallet at the goal, the scripted pusher turns it and pushes it end
// first: it arrives with its long axis along that heading (modulo π), which without one it
// rarely does. (In the SLE, starts near the goal leave little room to line up.)
TEST(ScriptedPusher, BringsThePalletInAtTheGoalsHeading) {
  auto env = PushEnv::sle(8, EnvConfig{});
  // rad: the band within which its pushes along the axis steer it (align_start_rad)
  const double kWithin = ScriptedPusherConfig{}.align_start_rad;
  auto lined_up = [&](double heading) {
    env->set_goal_heading(heading);
    const RolloutSummary s = run_episodes(*env, scripted_policy(), 40, 3, true);
    std::size_t within = 0;
    for (const EpisodeRecord& e : s.episodes) {
      const double off = wrap_angle(2 * (e.pallet_path.back().theta - 0.5)) / 2;
      within += e.success && std::abs(off) < kWithin ? 1 : 0;
    }
    return std::pair{s.successes, within};
  };
  // (Measured: 34 reached, all 34 within 0.2 rad; with no heading 40 and 5.)
  const auto [reached, aligned] = lined_up(0.5);
  EXPECT_GE(reached, 30u);
  EXPECT_GE(aligned, 30u);
  const auto [reached_free, aligned_free] = lined_up(NAN);
  EXPECT_GE(reached_free, 36u);
  EXPECT_LE(aligned_free, 12u);
}

// In a corridor about as wide as the pallet there is no room beside it, so the scripted pusher
// turns it by pushes on its trailing corner. On the friction joint (friction_grid 1) those turn
// a sliding pallet only as they set it moving
// (Physics.APushNearTheCornerTurnsASlidingPalletOnlyAsItSetsItMoving), so it breaks off one
// that does not turn the pallet and pushes again; held on, a pallet that starts pointing at a
// wall slides on at a slant, its corner along the wall (as in the 1.3 m L, where it then wedges
// in the corner). (There with the pusher's tuning of then: lined up within 0.02 rad, pushes
// along the axis steering only within 0.06 rad, straight within 0.08 rad.) On the default floor
// (a grid) the push turns it while it slides: held on or not, it straightens.
TEST(ScriptedPusher, StraightensAPalletSlantedInANarrowCorridor) {
  geometry::PolygonData corridor;
  corridor.outer = {{0, 0}, {12, 0}, {12, 1.3}, {0, 1.3}};
  // How far the pallet is off the corridor's axis 4 m on, on average over starts with its
  // leading end turned by `tilt` rad (towards the wall at y = 0 for tilt > 0).
  auto mean_slant = [&](const SimConfig& sim, const ScriptedPusherConfig& config) {
    EnvConfig ec;
    ec.sim = sim;
    auto env = PushEnv::on_map(corridor, Vec2{10.5, 0.65}, Vec2{3.0, 0.65}, ec);
    env->set_goal_heading(0.0);
    const std::vector<double> tilts{-0.35, -0.32, -0.3, -0.25, -0.2, -0.1,
                                    0.1,   0.2,   0.25, 0.3,   0.32, 0.35};
    double sum = 0.0;
    for (const double tilt : tilts) {
      ScriptedPusher pusher(env->config().sim, config);
      pusher.set_walls(env->walls());
      // (The robot as in a trial of the L that failed: behind the pallet, facing away.)
      env->reset_to({Pose{{11.48, 0.55}, -0.42}, Pose{{10.5, 0.65}, 3.1416 + tilt}});
      for (int step = 0; step < 500 && env->world().pallet().p.x > 6.5; ++step) {
        env->step(pusher.act(env->world().robot(), env->world().pallet(), env->goal(),
                             env->goal_heading()));
      }
      EXPECT_LT(env->world().pallet().p.x, 6.5) << tilt;
      sum += std::abs(wrap_angle(2 * env->world().pallet().theta) / 2);
    }
    return sum / static_cast<double>(tilts.size());
  };
  ScriptedPusherConfig then;
  then.align_start_rad = 0.06;
  then.align_done_rad = 0.02;
  then.straight_rad = 0.08;
  ScriptedPusherConfig then_held = then;
  then_held.align_restart_steps = 1'000'000;
  ScriptedPusherConfig held;
  held.align_restart_steps = 1'000'000;
  SimConfig joint;
  joint.pallet_friction_grid = 1;
  const double restarted = mean_slant(joint, then);
  const double slid = mean_slant(joint, then_held);
  const double grid = mean_slant(SimConfig{}, {});
  const double grid_held = mean_slant(SimConfig{}, held);
  // (Measured: 0.033 rad; held on, 0.069, over 0.1 rad in five of the twelve starts; on the
  // grid 0.018 either way.)
  EXPECT_LT(restarted, 0.045);
  EXPECT_GT(slid, 0.055);
  EXPECT_LT(grid, 0.045);
  EXPECT_LT(grid_held, 0.045);
}

TEST(Rollout, RandomActionsAtTheGivenRateSeededByTheEpisode) {
  auto env = PushEnv::sle(6, EnvConfig{});
  const PolicyFactory always_forward = [](std::size_t, std::uint64_t) -> Policy {
    return [](const PushEnv&, const std::vector<float>&) { return std::size_t{kF}; };
  };
  auto count_other = [&](const PolicyFactory& f, std::uint64_t seed) {
    Policy p = f(0, seed);
    const std::vector<float> obs = env->reset(1);
    int other = 0;
    for (int i = 0; i < 8000; ++i) other += p(*env, obs) != kF ? 1 : 0;
    return other;
  };
  EXPECT_EQ(count_other(with_random_actions(always_forward, 0.0), 3), 0);
  const PolicyFactory noisy = with_random_actions(always_forward, 0.2);
  const int other = count_other(noisy, 3);
  EXPECT_NEAR(other / 8000.0, 0.2 * 7 / 8, 0.02);  // a random action is F one time in eight
  EXPECT_EQ(count_other(noisy, 3), other);         // the episode's seed fixes the draws
  EXPECT_NE(count_other(noisy, 4), other);
}

TEST(Rollout, SummaryJsonHasTheContractFields) {
  auto env = PushEnv::sle(6, EnvConfig{});
  const std::string j = summary_json(run_episodes(*env, scripted_policy(), 3, 5, false));
  for (const char* key : {"\"trials\":3", "\"successes\":", "\"success_rate\":",
                          "\"mean_object_distance_m\":", "\"mean_robot_distance_m\":",
                          "\"mean_time_s\":", "\"failures\":{", "\"seed\":5", "\"wall_s\":"}) {
    EXPECT_NE(j.find(key), std::string::npos) << key << " in " << j;
  }
}

// Hindsight relabelling with the episode's own goal gives back, bit for bit, what every step
// gave: the observation, the reward and the end; with another goal, eq. (5) for that goal.
TEST(Env, RelabellingWithTheOwnGoalReproducesEveryStep) {
  auto env = PushEnv::sle(6, EnvConfig{});
  std::mt19937_64 rng(11);
  for (std::uint64_t seed : {3, 4}) {
    std::vector<std::vector<double>> states;
    const std::vector<float> first = env->reset(seed);
    states.push_back(env->state());
    const std::vector<double> goal{env->goal().x, env->goal().y};
    EXPECT_EQ(env->observe_start(states, goal), first);
    bool any_wall = false;
    for (std::size_t t = 1; t <= 600; ++t) {
      // Mostly forward, so the pallet is pushed and walls are met.
      const std::size_t a = rng() % 4 == 0 ? rng() % kActionCount : kF;
      const StepOutcome out = env->step(a);
      states.push_back(env->state());
      any_wall = any_wall || states.back()[5] != 0.0 || states.back()[6] != 0.0;
      const Relabelled r = env->relabel(states, t, goal);
      ASSERT_EQ(r.observation, out.observation) << "seed " << seed << " step " << t;
      ASSERT_EQ(r.reward, out.reward) << "seed " << seed << " step " << t;
      ASSERT_EQ(r.terminated, out.terminated) << "seed " << seed << " step " << t;
      if (out.terminated || out.truncated) break;
    }
    EXPECT_TRUE(any_wall) << "seed " << seed << ": the walls' terms were never exercised";
  }
  // Another goal: where the pallet is now is reached, and the observation points at it.
  const std::vector<double> here = env->achieved_goal(env->state());
  EXPECT_TRUE(env->reached(env->state(), here));
  const std::vector<double> beside{here[0] + 0.31, here[1]};
  EXPECT_FALSE(env->reached(env->state(), beside));
}

// A chain of goals: each reached goal pays r_success without ending the episode, the next one
// lies 1–2 m on and inside the walls, and the episode succeeds at the last.
TEST(Env, AGoalChainGoesOnUntilItsLastGoal) {
  EnvConfig c;
  c.goal_chain = 3;
  auto env = PushEnv::sle(12, c);
  ScriptedPusher pusher(c.sim);
  int chains_done = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    env->reset(seed);
    pusher.reset();
    std::vector<Vec2> goals{env->goal()};
    for (;;) {
      const StepOutcome out =
          env->step(pusher.act(env->world().robot(), env->world().pallet(), env->goal()));
      if (distance(env->goal(), goals.back()) > 0) {
        EXPECT_EQ(out.reward, c.mdp.r_success);
        EXPECT_FALSE(out.terminated);
        const double leg = distance(goals.back(), env->goal());
        EXPECT_GE(leg, c.chain_leg_min_m);
        EXPECT_LE(leg, c.chain_leg_max_m);
        EXPECT_LT(std::max(std::abs(env->goal().x), std::abs(env->goal().y)), 6.0 - 0.506);
        goals.push_back(env->goal());
      }
      if (out.terminated || out.truncated) {
        if (out.ending == Ending::kSuccess) {
          EXPECT_EQ(goals.size(), 3u) << seed;
          ++chains_done;
        }
        break;
      }
    }
    // Another thread's environment, made mid-chain, starts at the first goal too; and so does
    // the next episode.
    EXPECT_EQ(distance(env->fresh()->goal(), goals.front()), 0.0);
    env->reset(seed + 100);
    EXPECT_EQ(distance(env->goal(), goals.front()), 0.0);
  }
  EXPECT_GE(chains_done, 3);
}

// An arena with no room for a chain's legs is refused, naming the setting.
TEST(Env, AGoalChainNeedsRoomForItsLegs) {
  EnvConfig c;
  c.goal_chain = 3;
  try {
    PushEnv::sle(4, c);
    ADD_FAILURE() << "a 4 m SLE leaves 0.77 m round the goal, less than a 1 m leg";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "goal_chain");
  }
  EXPECT_NO_THROW(PushEnv::sle(6, c));
}

namespace {

/// An L-shaped corridor 3 m wide: along x from (0, 0) to (8, 0), then up to (8, 8).
std::shared_ptr<const std::vector<Course>> l_course() {
  Course c;
  c.walls = {{{-1.5, -1.5}, {9.5, -1.5}, {9.5, 9.5}, {6.5, 9.5}, {6.5, 1.5}, {-1.5, 1.5}}};
  c.route = {{0, 0}, {2, 0}, {4, 0}, {6, 0}, {8, 0}, {8, 2}, {8, 4}, {8, 6}, {8, 8}};
  return std::make_shared<const std::vector<Course>>(std::vector<Course>{c});
}

bool is_route_point(const Course& c, Vec2 p, double tol) {
  for (Vec2 q : c.route) {
    if (distance(p, q) <= tol) return true;
  }
  return false;
}

}  // namespace

// A course episode: the pallet at a point of the route, the goal the route's next point, the
// course's walls; a reached goal gives way to the route's next point (never a random one), and
// the episode succeeds after goal_chain of them.
TEST(Env, ACourseEpisodeFollowsItsRoute) {
  EnvConfig c;
  c.goal_chain = 3;
  c.course_fraction = 1.0;
  const auto courses = l_course();
  const Course& course = courses->front();
  auto env = PushEnv::sle(12, c);
  env->set_courses(courses);
  ScriptedPusher pusher(c.sim);
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    env->reset(seed);
    ASSERT_TRUE(env->on_course());
    EXPECT_EQ(env->walls().front().size(), course.walls.front().size());
    EXPECT_TRUE(is_route_point(course, env->world().pallet().p, 1e-9));
    EXPECT_TRUE(is_route_point(course, env->goal(), 1e-9));
    EXPECT_NEAR(distance(env->world().pallet().p, env->goal()), 2.0, 1e-9);
    pusher.reset();
    int goals = 1;
    Vec2 goal = env->goal();
    for (;;) {
      const StepOutcome out =
          env->step(pusher.act(env->world().robot(), env->world().pallet(), env->goal()));
      if (distance(env->goal(), goal) > 0) {
        EXPECT_TRUE(is_route_point(course, env->goal(), 1e-9));
        EXPECT_NEAR(distance(env->goal(), goal), 2.0, 1e-9);  // the route's next point
        goal = env->goal();
        ++goals;
      }
      if (out.terminated || out.truncated) {
        if (out.ending == Ending::kSuccess) {
          ++successes;
          // Three goals, or fewer when the leg drawn was near the route's end.
          EXPECT_LE(goals, 3);
          EXPECT_TRUE(goals == 3 || distance(goal, course.route.back()) < 1e-9) << seed;
        }
        break;
      }
    }
  }
  EXPECT_GE(successes, 4);
}

// Courses change nothing when there are none: the SLE's episodes are bit for bit the paper's.
// With half the episodes on courses both kinds come, and an SLE episode after a course one has
// the SLE's walls and goal again.
TEST(Env, CoursesLeaveTheSleAsItWas) {
  EnvConfig c;
  auto plain = PushEnv::sle(12, c);
  auto with_none = PushEnv::sle(12, c);
  with_none->set_courses(std::make_shared<const std::vector<Course>>());
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    EXPECT_EQ(plain->reset(seed), with_none->reset(seed));
    EXPECT_FALSE(with_none->on_course());
  }
  c.course_fraction = 0.5;
  auto mixed = PushEnv::sle(12, c);
  mixed->set_courses(l_course());
  int on = 0;
  int off = 0;
  bool sle_after_course = false;
  bool last_on = false;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    mixed->reset(seed);
    if (mixed->on_course()) {
      ++on;
    } else {
      ++off;
      EXPECT_EQ(mixed->walls().front().size(), 4u);
      const Vec2 p = mixed->world().pallet().p;
      EXPECT_LT(std::max(std::abs(p.x), std::abs(p.y)), 6.0);
      EXPECT_EQ(distance(mixed->goal(), {0, 0}), 0.0);
      sle_after_course = sle_after_course || last_on;
    }
    last_on = mixed->on_course();
  }
  EXPECT_GT(on, 10);
  EXPECT_GT(off, 10);
  EXPECT_TRUE(sle_after_course);
  // Another thread's environment has the courses too.
  auto other = mixed->fresh();
  int other_on = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    other->reset(seed);
    other_on += other->on_course() ? 1 : 0;
  }
  EXPECT_EQ(other_on, on);
}

TEST(Env, ABadCourseIsRefused) {
  EnvConfig c;
  auto env = PushEnv::sle(12, c);
  Course one_point;
  one_point.walls = l_course()->front().walls;
  one_point.route = {{0, 0}};
  try {
    env->set_courses(std::make_shared<const std::vector<Course>>(std::vector<Course>{one_point}));
    ADD_FAILURE() << "a route of one point has no leg";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "course 0");
  }
  c.course_fraction = 1.5;
  EXPECT_THROW(PushEnv::sle(12, c), Error);
}

// The one tally every summary is made of (tsdsim, tsdtrain --eval, tsdtransport).
TEST(RunTally, MeansAreOverTheSuccessesAndFailuresByEnding) {
  RunTally t;
  t.add(true, Ending::kSuccess, 10, 2.0, 4.0, 20.0);
  t.add(false, Ending::kStepLimit, 100, 9.0, 9.0, 99.0);
  t.add(true, Ending::kSuccess, 30, 4.0, 8.0, 40.0);
  t.add(false, Ending::kCollision, 5, 0.0, 0.0, 1.0);
  t.finish();
  EXPECT_EQ(t.trials, 4u);
  EXPECT_EQ(t.successes, 2u);
  EXPECT_EQ(t.success_rate, 0.5);
  EXPECT_EQ(t.mean_object_distance_m, 3.0);
  EXPECT_EQ(t.mean_robot_distance_m, 6.0);
  EXPECT_EQ(t.mean_time_s, 30.0);
  EXPECT_EQ(t.control_steps, 145u);
  EXPECT_EQ(t.failures.at(Ending::kStepLimit), 1u);
  EXPECT_EQ(t.failures.at(Ending::kCollision), 1u);
  RolloutSummary none;
  none.add(false, Ending::kStepLimit, 7, 1.0, 1.0, 1.0);
  none.finish();
  const std::string j = summary_json(none);
  EXPECT_NE(j.find("\"mean_object_distance_m\":null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"failures\":{\"step_limit\":1}"), std::string::npos) << j;
}
