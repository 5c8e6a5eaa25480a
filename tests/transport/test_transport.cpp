// Algorithm 5 over seeded trials: success on the corridor, independence of threads and shards,
// failure reasons in constructed stuck cases.

#include <gtest/gtest.h>

#include "tsd/core/rate.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "temp_dir.hpp"
#include "tsd/core/atomic_file.hpp"
#include "tsd/core/ending.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/clearance.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner.hpp"
#include "tsd/sim/scripted_pusher.hpp"
#include "tsd/training/sle_training.hpp"
#include "tsd/transport/report.hpp"
#include "tsd/transport/run_route.hpp"

namespace tsd::transport {
namespace {

TransportTask corridor_task(planning::PlannerConfig config = {}) {
  const geometry::Map map = geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/corridor.wkt");
  const planning::PlanResult plan = planning::plan_route(map, config);
  EXPECT_TRUE(plan.ok());
  TransportTask t;
  t.workspace = plan.route.workspace;
  t.start = plan.route.start;
  t.subgoals = plan.route.subgoals;
  return t;
}

/// The summary without its wall time (the only member that may differ between runs).
nlohmann::json without_wall(const std::string& json) {
  nlohmann::json j = nlohmann::json::parse(json);
  j.erase("wall_s");
  j["run"].erase("shard");
  return j;
}

RunInfo info_for(std::size_t trials, Shard shard = {}) {
  RunInfo i;
  i.map = "corridor.wkt";
  i.policy = "scripted";
  i.lmax_m = 4;
  i.method = "auto";
  i.trials_total = trials;
  i.shard = shard;
  return i;
}

TEST(Transport, ScriptedPusherCrossesTheCorridor) {
  const TransportTask task = corridor_task();
  const TransportSummary s =
      run_trials(task, sim::scripted_policy(), TransportConfig{}, 4, 7, 1, {}, {});
  EXPECT_EQ(s.trials, 4u);
  EXPECT_GE(s.successes, 3u);
  for (const TrialRecord& r : s.records) {
    if (!r.success) continue;
    EXPECT_EQ(r.legs_done, static_cast<int>(task.subgoals.size()));
    // The pallet went at least the straight distance from start to goal.
    EXPECT_GE(r.object_distance_m, distance(task.start, task.subgoals.back()) - 0.3);
  }
}

TEST(Transport, AShippedModelCrossesTheCorridor) {
  planning::PlannerConfig config;
  config.method = planning::Method::kPaper;
  config.turn_room_m = 0.5;
  const TransportTask task = corridor_task(config);
  const TransportSummary s =
      run_trials(task, training::model_policy(std::string(TSD_MODELS_DIR) + "/sle8"),
                 TransportConfig{}, 5, 11, 2, {}, {});
  EXPECT_GE(s.successes, 4u);
}

// A way-point is passed only within the radius, beyond it along the leg that led to it and on
// the next leg's side, and never the last one; radius 0 is the paper's rule (only ε_success).
TEST(Transport, SubgoalsArePassedOnlyBeyondThemWithinTheRadius) {
  // From (−2, 0) to (0, 0), then +x to (2, 0), then +y to (2, 2).
  const std::vector<Vec2> route{{0, 0}, {2, 0}, {2, 2}};
  const Vec2 start{-2, 0};
  EXPECT_TRUE(subgoal_passed(route, 0, start, {0.2, 0.5}, 0.6));     // beyond, 0.54 m off
  EXPECT_FALSE(subgoal_passed(route, 0, start, {-0.2, 0.5}, 0.6));   // not yet there
  EXPECT_FALSE(subgoal_passed(route, 0, start, {0.5, 0.5}, 0.6));    // 0.71 m off
  EXPECT_FALSE(subgoal_passed(route, 0, start, {0.2, 0.5}, 0.0));    // the paper
  EXPECT_TRUE(subgoal_passed(route, 1, route[0], {2.1, 0.1}, 0.6));  // past the turn
  EXPECT_FALSE(subgoal_passed(route, 1, route[0], {2.4, -0.1}, 0.6));
  EXPECT_FALSE(subgoal_passed(route, 1, route[0], {1.9, 0.1}, 0.6));  // short of the turn
  EXPECT_FALSE(subgoal_passed(route, 2, route[1], {2.0, 2.1}, 0.6));  // the goal: ε_success only
  // A hairpin: the next leg goes back the way it came, so a pallet still approaching the
  // way-point is on the next leg's side; it must not count.
  const std::vector<Vec2> hairpin{{2, 0}, {0, 0.5}};
  EXPECT_FALSE(subgoal_passed(hairpin, 0, {0, 0}, {1.7, 0.1}, 0.6));
}

// With the radius the scripted pusher still crosses the corridor, every sub-goal counted.
TEST(Transport, PassingWayPointsKeepsTheCorridorCrossed) {
  const TransportTask task = corridor_task();
  TransportConfig pass;
  pass.pass_radius_m = 0.6;
  const TransportSummary a =
      run_trials(task, sim::scripted_policy(), TransportConfig{}, 4, 7, 1, {}, {});
  const TransportSummary b = run_trials(task, sim::scripted_policy(), pass, 4, 7, 1, {}, {});
  EXPECT_GE(b.successes, a.successes);
  for (const TrialRecord& r : b.records) {
    if (r.success) {
      EXPECT_EQ(r.legs_done, static_cast<int>(task.subgoals.size()));
    }
  }
}

// The moving goal: lookahead metres beyond the pallet's foot along the route (round a turn
// when the leg runs out), pulled back across the route by gain × the pallet's offset, and the
// last sub-goal itself once the route is shorter than the lookahead.
TEST(Pursuit, TheGoalLeadsThePalletAlongTheRoute) {
  // From (−2, 0) to (0, 0), then +x to (2, 0), then +y to (2, 2).
  const std::vector<Vec2> route{{0, 0}, {2, 0}, {2, 2}};
  const Vec2 start{-2, 0};
  Pursuit p;
  p.lookahead_m = 1.5;
  p.gain = 0.0;
  auto near = [](Vec2 a, Vec2 b) { return distance(a, b) < 1e-12; };
  EXPECT_TRUE(near(pursuit_goal(route, 0, start, {-1.5, 0}, p), {0, 0}));
  EXPECT_TRUE(near(pursuit_goal(route, 0, start, {-1.5, 0.4}, p), {0, 0}));  // foot (−1.5, 0)
  EXPECT_TRUE(near(pursuit_goal(route, 0, start, {-0.5, 0}, p), {1, 0}));    // on the next leg
  EXPECT_TRUE(near(pursuit_goal(route, 1, route[0], {1.5, 0}, p), {2, 1}));  // round the turn
  EXPECT_TRUE(near(pursuit_goal(route, 2, route[1], {2, 1}, p), {2, 2}));    // the last itself
  EXPECT_TRUE(near(pursuit_goal(route, 0, start, {-9, 0}, p), {-0.5, 0}));   // behind the start
  p.gain = 1.0;
  EXPECT_TRUE(near(pursuit_goal(route, 0, start, {-1.5, 0.4}, p), {0, -0.4}));
  EXPECT_TRUE(near(pursuit_goal(route, 2, route[1], {2.3, 1}, p), {2, 2}));  // no pull at the end
  // A leg of no length (a re-planned route may start where the pallet is) is passed over.
  EXPECT_TRUE(near(pursuit_goal(route, 0, {0, 0}, {0, 0}, p), {1.5, 0}));
}

TEST(Pursuit, ASubgoalIsLeftForTheNextLegOnlyOnceThePalletIsOnIt) {
  const std::vector<Vec2> route{{0, 0}, {2, 0}, {2, 2}};
  const Vec2 start{-2, 0};
  EXPECT_FALSE(on_next_leg(route, 0, start, {-0.5, 0.1}));  // still coming
  EXPECT_TRUE(on_next_leg(route, 0, start, {0.3, 0.2}));    // beyond the way-point
  EXPECT_FALSE(on_next_leg(route, 1, route[0], {1.5, 0.2}));
  EXPECT_TRUE(on_next_leg(route, 1, route[0], {1.8, 0.5}));  // cut the corner, nearer the next
  EXPECT_FALSE(on_next_leg(route, 2, route[1], {2, 2.5}));   // the goal: ε_success only
  // A hairpin, its legs side by side: a pallet nearer the leg it is on stays on it; one on the
  // inside, nearer the leg back, already counts (the documented early hand-over).
  const std::vector<Vec2> hairpin{{2, 0}, {0, 0.5}};
  EXPECT_FALSE(on_next_leg(hairpin, 0, {0, 0}, {1.0, 0.1}));
  EXPECT_TRUE(on_next_leg(hairpin, 0, {0, 0}, {1.0, 0.3}));
}

TEST(Pursuit, BadSettingsAreRefusedByName) {
  auto refusal = [](const TransportConfig& c) -> std::string {
    try {
      c.validate();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage);
      return e.subject();
    }
    return "";
  };
  TransportConfig c;
  c.pursuit.lookahead_m = -1;
  EXPECT_EQ(refusal(c), "--lookahead");
  c.pursuit.lookahead_m = 1.5;
  c.pursuit.gain = std::nan("");
  EXPECT_EQ(refusal(c), "--lookahead-gain");
  c.pursuit.gain = 1;
  EXPECT_EQ(refusal(c), "");
  // Off, the goal shown is the sub-goal itself, whatever the pallet.
  const std::vector<Vec2> route{{0, 0}, {2, 0}};
  EXPECT_EQ(distance(pursuit_goal(route, 1, route[0], {1, 0.5}, Pursuit{}), route[1]), 0.0);
}

// After a recovery the re-planned route replaces the old one from the leg in force, and the
// goal shown, now pursued along it from where the pallet is, stays a point.
TEST(Pursuit, ARecoveryRePlansAndPursuesTheNewRoute) {
  TransportTask task = corridor_task();
  const Vec2 goal = task.subgoals.back();
  int replans = 0;
  task.replan = [&](Vec2) {
    ++replans;
    return std::optional<Subgoals>(Subgoals{{goal}, {}});
  };
  TransportConfig c;
  c.pursuit.lookahead_m = 1.5;
  c.stall_steps = 60;
  bool sane = true;
  auto watching = [&](std::size_t, std::uint64_t) -> sim::Policy {
    return [&](const sim::PushEnv& env, const std::vector<float>&) {
      sane = sane && std::isfinite(env.goal().x) && std::isfinite(env.goal().y);
      return sim::kLT;
    };
  };
  const TransportSummary s = run_trials(task, watching, c, 1, 1, 1, {}, {});
  EXPECT_EQ(s.records[0].ending, Ending::kNoProgress);
  EXPECT_EQ(replans, c.max_recoveries);
  ASSERT_EQ(s.records[0].subgoals.size(), 1u);  // the re-planned route, from the first leg
  EXPECT_EQ(distance(s.records[0].subgoals[0], goal), 0.0);
  EXPECT_TRUE(sane);
}

// In a trial the policy is shown the moving goal at every step, not the sub-goal, and every
// sub-goal is still counted on the way to the last.
TEST(Pursuit, ATrialShowsThePolicyTheMovingGoal) {
  const TransportTask task = corridor_task();
  TransportConfig c;
  c.pursuit.lookahead_m = 1.5;
  std::size_t shown = 0;
  std::size_t off_subgoals = 0;
  auto watching = [&](std::size_t i, std::uint64_t seed) -> sim::Policy {
    sim::Policy inner = sim::scripted_policy()(i, seed);
    return [&, inner](const sim::PushEnv& env, const std::vector<float>& obs) mutable {
      ++shown;
      bool at_subgoal = false;
      for (const Vec2 g : task.subgoals) at_subgoal = at_subgoal || distance(g, env.goal()) < 1e-9;
      if (!at_subgoal) ++off_subgoals;
      return inner(env, obs);
    };
  };
  const TransportSummary s = run_trials(task, watching, c, 2, 7, 1, {}, {});
  EXPECT_GE(s.successes, 1u);
  for (const TrialRecord& r : s.records) {
    if (r.success) {
      EXPECT_EQ(r.legs_done, static_cast<int>(task.subgoals.size()));
    }
  }
  EXPECT_GT(off_subgoals, shown / 2);
}

TEST(Transport, ThreadsAndShardsDoNotChangeTheResult) {
  const TransportTask task = corridor_task();
  const TransportConfig c;
  const auto one = run_trials(task, sim::scripted_policy(), c, 4, 3, 1, {}, {});
  const auto two = run_trials(task, sim::scripted_policy(), c, 4, 3, 2, {}, {});
  EXPECT_EQ(without_wall(summary_json(one, info_for(4))),
            without_wall(summary_json(two, info_for(4))));

  const test::TempDir dir("transport_shards");
  std::vector<std::string> files;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto part = run_trials(task, sim::scripted_policy(), c, 4, 3, 1, Shard{i, 2}, {});
    EXPECT_EQ(part.trials, 2u);
    files.push_back(dir.file("shard" + std::to_string(i) + ".json"));
    std::ofstream(files.back()) << summary_json(part, info_for(4, Shard{i, 2}));
  }
  const auto [merged, merged_info] = merge_summaries(files);
  EXPECT_EQ(without_wall(summary_json(merged, merged_info)),
            without_wall(summary_json(one, info_for(4))));

  // The same shard twice, or one missing, is refused.
  EXPECT_THROW(merge_summaries({files[0], files[0]}), Error);
  EXPECT_THROW(merge_summaries({files[0]}), Error);
  // A trial's reason is one of the endings, and agrees with its success.
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\"reason\":\"success\"", "\"reason\":\"succes\""},
        {"\"reason\":\"success\"", "\"reason\":\"step_limit\""}}) {
    std::string text = read_file(files[0]);
    ASSERT_NE(text.find(from), std::string::npos) << text.substr(0, 400);
    text.replace(text.find(from), from.size(), to);
    std::ofstream(files[0]) << text;
    try {
      merge_summaries(files);
      ADD_FAILURE() << "accepted " << to;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidData);
      EXPECT_NE(std::string(e.what()).find("reason"), std::string::npos) << e.what();
    }
    std::ofstream(files[0]) << summary_json(
        run_trials(task, sim::scripted_policy(), c, 4, 3, 1, Shard{0, 2}, {}),
        info_for(4, Shard{0, 2}));
  }
}

TEST(Ending, NamesRoundTrip) {
  for (const Ending e :
       {Ending::kCollision, Ending::kNoProgress, Ending::kStepLimit, Ending::kSuccess}) {
    EXPECT_EQ(ending_named(ending_name(e)), e);
  }
  EXPECT_EQ(ending_name(Ending::kNone), "");
  EXPECT_FALSE(ending_named("").has_value());
  EXPECT_FALSE(ending_named("Success").has_value());
}

sim::PolicyFactory constant(std::size_t action) {
  return [action](std::size_t, std::uint64_t) -> sim::Policy {
    return [action](const sim::PushEnv&, const std::vector<float>&) { return action; };
  };
}

TEST(Transport, StuckTrialsFailWithTheirReason) {
  const TransportTask task = corridor_task();
  // Turning in place never moves the pallet: no progress, after every recovery.
  TransportConfig c;
  c.stall_steps = 60;
  const auto turning = run_trials(task, constant(sim::kLT), c, 3, 1, 1, {}, {});
  EXPECT_EQ(turning.successes, 0u);
  ASSERT_EQ(turning.failures.size(), 1u);
  EXPECT_EQ(turning.failures.at(Ending::kNoProgress), 3u);
  EXPECT_EQ(turning.recoveries, 3u * static_cast<std::size_t>(c.max_recoveries));
  // The paper's behaviour: no recovery, and no stall rule either (the paper has none): a
  // stalled leg runs to its step limit, past the stall window.
  c.recovery = false;
  c.leg_step_limit = 100;
  const auto limited = run_trials(task, constant(sim::kLT), c, 2, 1, 1, {}, {});
  ASSERT_EQ(limited.failures.size(), 1u);
  EXPECT_EQ(limited.failures.at(Ending::kStepLimit), 2u);
  EXPECT_EQ(limited.recoveries, 0u);
  for (const auto& r : limited.records) EXPECT_EQ(r.steps, 100);
}

// A failed trial says whether it ended in a deadlock: driving straight on (the corridor's start
// corner: the robot, or the pallet it pushes, soon meets a wall and stops) ends every trial
// motionless; turning in place (the robot never still) ends none so, nor does a trial stuck for
// 300 steps that then turns.
TEST(Transport, AFailedTrialThatEndsMotionlessIsCounted) {
  const TransportTask task = corridor_task();
  TransportConfig c;
  c.recovery = false;
  c.leg_step_limit = 400;
  for (const std::size_t action : {sim::kF, sim::kB}) {
    const auto straight = run_trials(task, constant(action), c, 4, 1, 1, {}, {});
    EXPECT_EQ(straight.successes, 0u);
    EXPECT_EQ(straight.motionless_failures, 4u) << action;
    for (const auto& r : straight.records) {
      EXPECT_GE(r.motionless_end_steps, kMotionlessSteps) << action;
      EXPECT_LT(r.motionless_end_steps, r.steps) << action;  // it moved first
    }
  }
  const auto turning = run_trials(task, constant(sim::kLT), c, 2, 1, 1, {}, {});
  EXPECT_EQ(turning.successes, 0u);
  EXPECT_EQ(turning.motionless_failures, 0u);
  for (const auto& r : turning.records) EXPECT_EQ(r.motionless_end_steps, 0);
  // Stuck, then turning in place to the end: the count starts again when anything moves.
  const sim::PolicyFactory stuck_then_turning = [](std::size_t, std::uint64_t) -> sim::Policy {
    return [steps = 0](const sim::PushEnv&, const std::vector<float>&) mutable -> std::size_t {
      return ++steps <= 300 ? sim::kF : sim::kLT;
    };
  };
  const auto resumed = run_trials(task, stuck_then_turning, c, 2, 1, 1, {}, {});
  EXPECT_EQ(resumed.successes, 0u);
  EXPECT_EQ(resumed.motionless_failures, 0u);
  for (const auto& r : resumed.records) EXPECT_EQ(r.motionless_end_steps, 0);
  // In the summary JSON, and through a merge of shards.
  const auto one = run_trials(task, constant(sim::kF), c, 2, 1, 1, {}, {});
  const nlohmann::json j = nlohmann::json::parse(summary_json(one, info_for(2)));
  EXPECT_EQ(j.at("motionless_failures"), 2);
  EXPECT_GE(j.at("trial_results").at(0).at("motionless_end_steps").get<int>(), kMotionlessSteps);
  const test::TempDir dir("transport_motionless");
  std::vector<std::string> files;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto part = run_trials(task, constant(sim::kF), c, 2, 1, 1, Shard{i, 2}, {});
    files.push_back(dir.file("shard" + std::to_string(i) + ".json"));
    std::ofstream(files.back()) << summary_json(part, info_for(2, Shard{i, 2}));
  }
  const auto [merged, merged_info] = merge_summaries(files);
  EXPECT_EQ(merged.motionless_failures, 2u);
  EXPECT_EQ(without_wall(summary_json(merged, merged_info)),
            without_wall(summary_json(one, info_for(2))));
}

// A model of goal headings (its MDP observes them) counts a sub-goal with a heading reached only
// with the pallet's axis lined up with it, as it was trained to; other policies on position
// alone. Here a pusher blind to headings, with a heading along the corridor at every sub-goal,
// in both: in the first every leg ends lined up, in the second some do not.
TEST(Transport, AModelOfGoalHeadingsReachesAHeadedSubgoalOnlyLinedUp) {
  TransportTask task = corridor_task();
  task.subgoal_headings.assign(task.subgoals.size(), 0.0);
  auto misaligned_leg_ends = [&](bool observe) {
    TransportTask t = task;
    t.env.mdp.observe_heading = observe;
    const sim::PolicyFactory blind = [](std::size_t, std::uint64_t) -> sim::Policy {
      auto pusher = std::make_shared<sim::ScriptedPusher>(sim::SimConfig{});
      return [pusher](const sim::PushEnv& e, const std::vector<float>&) {
        return pusher->act(e.world().robot(), e.world().pallet(), e.goal());
      };
    };
    const TransportSummary s =
        run_trials(t, blind, TransportConfig{}, 4, 5, 1, {}, [](std::size_t) { return true; });
    int ends = 0;
    int misaligned = 0;
    for (const TrialRecord& r : s.records) {
      for (std::size_t i = 1; i < r.leg_of_step.size(); ++i) {
        if (r.leg_of_step[i] == r.leg_of_step[i - 1]) continue;
        const auto k = static_cast<std::size_t>(r.leg_of_step[i - 1]);
        // The pose kept at the step that reached it (the next one is the next leg's).
        const Pose& at = r.pallet_path[i - 1];
        if (distance(at.p, r.subgoals[k]) >= 0.3) {
          continue;  // a recovery's re-plan, not a sub-goal reached
        }
        ++ends;
        const double e = sim::axis_error(at.theta, r.subgoal_headings[k]);
        if (e >= t.env.mdp.eps_heading_rad) ++misaligned;
      }
    }
    EXPECT_GT(ends, 3) << (observe ? "observing" : "not observing") << ", successes "
                       << s.successes;
    return misaligned;
  };
  EXPECT_EQ(misaligned_leg_ends(true), 0);
  EXPECT_GT(misaligned_leg_ends(false), 0);
}

// Through doors of 1.2 and 1.0 m (maps/doors.wkt) planned for the pallet's rectangle: the
// scripted pusher, shown each sub-goal's heading, turns the pallet lengthwise and pushes it
// through end first; without the headings it mostly arrives broadside and jams at the first door.
TEST(Transport, TheScriptedPusherTakesThePalletThroughDoorsLinedUp) {
  const geometry::Map map = geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/doors.wkt");
  planning::PlannerConfig config;
  config.method = planning::Method::kFootprint;
  const planning::PlanResult plan = planning::plan_route(map, config);
  ASSERT_TRUE(plan.ok()) << plan.message;
  TransportTask task;
  task.workspace = plan.route.workspace;
  task.start = plan.route.start;
  task.subgoals = plan.route.subgoals;
  task.subgoal_headings =
      lengthwise(plan.route.subgoals, plan.route.subgoal_headings, plan.route.start);
  ASSERT_EQ(task.subgoal_headings.size(), task.subgoals.size());
  TransportConfig c;
  c.pursuit.lookahead_m = 1.5;  // as tsdtransport: not used for a route with headings
  const TransportSummary lined = run_trials(task, sim::scripted_policy(), c, 20, 1, 1, {}, {});
  EXPECT_GE(lined.successes, 16u);
  task.subgoal_headings.clear();
  const TransportSummary free = run_trials(task, sim::scripted_policy(), c, 10, 1, 1, {}, {});
  EXPECT_LE(free.successes, 5u);
  // Seldom past the first door (x 8–8.2 m). (Measured: 3 of 10, each to the goal: the route runs
  // straight on each door's axis for the pallet's length either side; lined up, 18 of 20.)
  std::size_t past = 0;
  while (past < task.subgoals.size() && task.subgoals[past].x < 8.2) ++past;
  std::size_t through = 0;
  for (const TrialRecord& r : free.records) through += r.legs_done > static_cast<int>(past) ? 1 : 0;
  EXPECT_LE(through, 5u);
}

// The shipped imitation model (models/sle6-imitate: a network that learned the scripted pusher's
// actions, reading the pallet's axis and the goals' headings) takes the pallet through both
// doors on the route's headings, as tsdtransport MAP --model models/sle6-imitate --method
// footprint runs it; the paper's observation (models/sle6, no heading) does not.
TEST(Transport, TheShippedImitationModelTakesThePalletThroughDoors) {
  const geometry::Map map = geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/doors.wkt");
  planning::PlannerConfig config;  // as tsdtransport --method footprint
  config.method = planning::Method::kFootprint;
  config.turn_room_m = 0.5;
  const RunRoute route = plan_run_route(map, config, {}, false);
  ASSERT_TRUE(route.plan.ok()) << route.plan.message;
  auto through = [&](const std::string& name) {
    const std::string dir = std::string(TSD_MODELS_DIR) + "/" + name;
    TransportTask task = task_along(map, route, sim::SimConfig{}, false);
    training::model_goal_headings(dir).apply(task.env, 0.0);
    return run_trials(task, training::model_policy(dir), TransportConfig{}, 10, 1, 1, {}, {});
  };
  const TransportSummary imitated = through("sle6-imitate");
  const TransportSummary paper = through("sle6");
  // (Measured: 10 and 0 of these 10; over 100 trials, docs/results.md.)
  EXPECT_GE(imitated.successes, 8u);
  EXPECT_LE(paper.successes, 2u);
}

// Round the 1.3 m L the pallet's turn is made on the way into the corner (the corner is too
// narrow to turn it in): the scripted pusher, told the route ahead (the sub-goal after the one
// in force, and the next turn), keeps the pallet along the inner wall, aims at the next
// sub-goal early and turns the pallet with pushes on its trailing corner (each started afresh
// while the pallet does not turn). Without being told it pushes the pallet into the corner and
// mostly wedges it there (on the friction joint, the floor until 2026-12-25, every time).
TEST(Transport, TheScriptedPusherTurnsThePalletRoundTheNarrowL) {
  const geometry::Map map = geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/l_corridor.wkt");
  planning::PlannerConfig config;  // as tsdtransport --method footprint
  config.method = planning::Method::kFootprint;
  config.turn_room_m = 0.5;
  const RunRoute route = plan_run_route(map, config, {}, false);
  ASSERT_TRUE(route.plan.ok()) << route.plan.message;
  const TransportTask task = task_along(map, route, sim::SimConfig{}, false);
  TransportConfig c;
  const TransportSummary told = run_trials(task, sim::scripted_policy(), c, 20, 1, 1, {}, {});
  // The same pusher not told the next sub-goal.
  const TransportSummary blind = run_trials(task, sim::scripted_policy(false), c, 20, 1, 1, {}, {});
  // (Measured: 19 of 20 told, 7 not; on the friction joint, before the grid was the default
  // floor, 18 and 0.)
  EXPECT_GE(told.successes, 15u);
  EXPECT_LE(blind.successes, 11u);
}

// To the generated warehouse's office (through its 1.1 m door) the scripted pusher is shown the
// legs' directions only for sub-goals within 8 m of the door: along the racks it is shown no
// heading and pushes as it does without. On the friction joint (friction_grid 1), shown them all
// the way, it turned the pallet in place at every turn of the aisles and wedged it on rack
// corners (28 of 40 against 39); on the default floor (a grid) it gets through either way: the
// rule, harmless there, stays, and this checks that it still gets through with or without it.
TEST(Transport, TheScriptedPusherTakesThePalletThroughTheOfficeDoorWithOrWithoutTheRule) {
  const geometry::Map map = geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/warehouse.yaml");
  planning::PlannerConfig config;  // as tsdtransport --method footprint --goal 27,45
  config.method = planning::Method::kFootprint;
  config.turn_room_m = 0.5;
  const RunRoute route =
      plan_run_route(map, config, planning::Endpoints{std::nullopt, Vec2{27, 45}}, false);
  ASSERT_TRUE(route.plan.ok()) << route.plan.message;
  TransportTask task = task_along(map, route, sim::SimConfig{}, false);
  TransportConfig c;
  const TransportSummary near = run_trials(task, sim::scripted_policy(), c, 40, 1, 1, {}, {});
  const planning::Route& r = route.plan.route;
  task.subgoal_headings = lengthwise(r.subgoals, r.subgoal_headings, r.start, INFINITY);
  const TransportSummary all = run_trials(task, sim::scripted_policy(), c, 40, 1, 1, {}, {});

  // (Measured: 40 of 40 either way.)
  EXPECT_GE(near.successes, 36u);
  EXPECT_GE(all.successes, 36u);
}

// Sub-goals with no heading get their leg's direction within 8 m of route before one the route
// plans a heading for, none further from one or after the last; the route's own headings stay.
TEST(RunRoute, LengthwiseFillsTheHeadingsARouteLeavesOpenBeforeADoor) {
  const std::vector<Vec2> subgoals{{2, 0}, {2, 3}, {5, 3}, {15, 3}, {25, 3}, {25, 4}, {25, 6}};
  const std::vector<double> filled =
      lengthwise(subgoals, {NAN, 0.25, NAN, NAN, NAN, 1.0, NAN}, Vec2{0, 0});
  ASSERT_EQ(filled.size(), 7u);
  EXPECT_DOUBLE_EQ(filled[0], 0.0);  // 3 m before the heading at (2, 3)
  EXPECT_DOUBLE_EQ(filled[1], 0.25);
  EXPECT_TRUE(std::isnan(filled[2]));  // 21 m before the next
  EXPECT_TRUE(std::isnan(filled[3]));  // 11 m
  EXPECT_DOUBLE_EQ(filled[4], 0.0);    // 1 m
  EXPECT_DOUBLE_EQ(filled[5], 1.0);
  EXPECT_TRUE(std::isnan(filled[6]));  // after the last
  EXPECT_DOUBLE_EQ(lengthwise(subgoals, {NAN, 0.25, NAN, NAN, NAN, 1.0, NAN}, Vec2{0, 0}, 30)[2],
                   0.0);
  EXPECT_TRUE(lengthwise(subgoals, {}, Vec2{0, 0}).empty());
}

// A re-planner whose route starts with a sub-goal at the pallet starts a fresh leg after every
// recovery (the sub-goal is reached at once): the trial still ends, after max_recoveries × the
// route's sub-goals recoveries in all (it once recovered for ever).
TEST(Transport, RecoveriesAreBoundedOverATrialToo) {
  TransportTask task = corridor_task();
  const Vec2 goal = task.subgoals.back();
  task.replan = [goal](Vec2 pallet) {
    return std::optional<Subgoals>(Subgoals{{pallet, goal}, {}});
  };
  TransportConfig c;
  c.stall_steps = 30;
  const auto s = run_trials(task, constant(sim::kLT), c, 1, 1, 1, {}, {});
  EXPECT_EQ(s.successes, 0u);
  EXPECT_EQ(s.recoveries, static_cast<std::size_t>(c.max_recoveries) * task.subgoals.size());
}

// The robot's travel is split: before the pallet first moves (all of it, for a robot turning
// in place beside a pallet it never touches — recovery reverses it, so it travels), and later
// while the pallet stands still; the rest is pushing.
TEST(Transport, RobotTravelIsSplitIntoApproachStillAndPushing) {
  const TransportTask task = corridor_task();
  TransportConfig c;
  c.stall_steps = 60;
  const auto turning = run_trials(task, constant(sim::kLT), c, 2, 1, 1, {}, {});
  for (const TrialRecord& r : turning.records) {
    EXPECT_GT(r.robot_distance_m, 0.0);
    EXPECT_NEAR(r.robot_approach_m, r.robot_distance_m, 1e-9);
    EXPECT_EQ(r.robot_still_m, 0.0);
  }
  for (const double lookahead : {0.0, 1.5}) {
    TransportConfig p;
    p.pursuit.lookahead_m = lookahead;
    const auto pushed = run_trials(task, sim::scripted_policy(), p, 4, 7, 1, {}, {});
    ASSERT_GE(pushed.successes, 1u);
    for (const TrialRecord& r : pushed.records) {
      EXPECT_GT(r.robot_approach_m, 0.0);  // these trials' robots start clear of the pallet
      EXPECT_GT(r.robot_still_m, 0.0);
      EXPECT_LT(r.robot_approach_m + r.robot_still_m, r.robot_distance_m - r.object_distance_m / 2);
    }
    EXPECT_GT(pushed.mean_robot_approach_m, 0.0);
    EXPECT_GT(pushed.mean_robot_still_m, 0.0);
  }
}

// A robot that reverses until its back is at a wall (or the pallet it shoves is) cannot be
// backed out of it: the recovery drives it forward out instead, so every recovery moves it.
TEST(Transport, ARecoveryDrivesForwardWhenReversingIsBlocked) {
  const TransportTask task = corridor_task();
  TransportConfig c;
  c.stall_steps = 60;
  const auto recovered = run_trials(task, constant(sim::kB), c, 3, 1, 1, {}, {});
  c.recovery = false;
  c.leg_step_limit = 60 + 4 * 300;  // as long as the recovered trials, or longer
  const auto left = run_trials(task, constant(sim::kB), c, 3, 1, 1, {}, {});
  for (std::size_t i = 0; i < 3; ++i) {
    const TrialRecord& a = recovered.records[i];
    const TrialRecord& b = left.records[i];
    EXPECT_EQ(a.recoveries, c.max_recoveries);
    EXPECT_LE(a.steps, b.steps);
    // Out (forward, about 0.6 m) and back to the wall after each of the three recoveries.
    EXPECT_GT(a.robot_distance_m, b.robot_distance_m + 3 * 2 * 0.4) << i;
  }
}

TEST(Transport, ShardSpecsAreChecked) {
  EXPECT_EQ(parse_shard("1/3").index, 1u);
  EXPECT_EQ(parse_shard("1/3").count, 3u);
  for (const char* bad : {"3/3", "1", "a/b", "-1/2", "1/0", "1/2x", ""}) {
    EXPECT_THROW(parse_shard(bad), Error) << bad;
  }
}

TEST(Transport, PathsAreKeptOnlyWhereAsked) {
  const TransportTask task = corridor_task();
  TransportConfig c;
  c.leg_step_limit = 20;
  c.recovery = false;
  const auto s =
      run_trials(task, constant(sim::kF), c, 3, 1, 2, {}, [](std::size_t t) { return t == 1; });
  EXPECT_TRUE(s.records[0].robot_path.empty());
  EXPECT_EQ(s.records[1].robot_path.size(), static_cast<std::size_t>(s.records[1].steps) + 1);
  const std::string csv = trajectories_csv(s, 0.2);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), s.records[1].steps + 2);
  EXPECT_NE(trajectories_svg(task, s, "t").find("<polyline"), std::string::npos);
}

}  // namespace
}  // namespace tsd::transport

TEST(Report, SuccessCountsKeepTheirThirdDecimal) {
  // 197/200 is 0.985: once printed as "(0.98)".
  EXPECT_EQ(tsd::format_successes(197, 200), "197/200 (0.985)");
  EXPECT_EQ(tsd::format_successes(200, 200), "200/200 (1.00)");
  EXPECT_EQ(tsd::format_successes(163, 200), "163/200 (0.815)");
  EXPECT_EQ(tsd::format_successes(9, 10), "9/10 (0.90)");
}

namespace tsd::transport {

// What tsdtransport calls to set a run up (transport/run_route.hpp).
TEST(RunRoute, TheDefaultFallsBackToAutoOnlyWhenThePaperGraphDoesNotConnect) {
  const geometry::Map grid_maze =
      geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/maze_grid.wkt");
  planning::PlannerConfig paper;
  paper.method = planning::Method::kPaper;
  const RunRoute strict = plan_run_route(grid_maze, paper, {}, false);
  EXPECT_EQ(strict.plan.failure, planning::PlanFailure::kMidpointGraphDisconnected);
  EXPECT_FALSE(strict.fell_back);
  const RunRoute by_default = plan_run_route(grid_maze, paper, {}, true);
  ASSERT_TRUE(by_default.plan.ok());
  EXPECT_EQ(by_default.config.method, planning::Method::kAuto);
  ASSERT_TRUE(by_default.fell_back);
  EXPECT_EQ(by_default.fell_back->find(';'), std::string::npos);
  EXPECT_NE(by_default.fell_back->find("midpoint graph"), std::string::npos);
  // The corridor's paper route exists: no fall-back. A start at a wall: no route either way.
  const geometry::Map corridor =
      geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/corridor.wkt");
  EXPECT_FALSE(plan_run_route(corridor, paper, {}, true).fell_back);
  const RunRoute near = plan_run_route(corridor, paper, {Vec2{0.2, 1.5}, std::nullopt}, true);
  EXPECT_EQ(near.plan.failure, planning::PlanFailure::kStartNearWall);
  EXPECT_FALSE(near.fell_back);
}

// With a turn room (tsdtransport's default 0.5 m) the route keeps that room from the walls along
// every leg where the map allows: the corridor's 3 m allow 2 × 1.32 m; the maze's paper
// midpoints do not connect with it, so the widened route is auto's, which its note says; a
// passage narrower than that (a corridor 2.2 m wide) keeps the asked clearance, as does no
// turn room (the paper) and footprint.
TEST(RunRoute, ATurnRoomWidensTheRouteWhereTheMapAllows) {
  const auto map = [](const std::string& name) {
    return geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/" + name);
  };
  planning::PlannerConfig paper;
  paper.method = planning::Method::kPaper;
  paper.turn_room_m = 0.5;
  const double base = paper.clearance_m;
  const RunRoute corridor = plan_run_route(map("corridor.wkt"), paper, {}, true);
  ASSERT_TRUE(corridor.plan.ok());
  EXPECT_TRUE(corridor.widened());
  EXPECT_DOUBLE_EQ(corridor.config.clearance_m, base + 0.5);
  EXPECT_EQ(corridor.config.method, planning::Method::kPaper);
  EXPECT_FALSE(corridor.fell_back);
  // The contract of the wider clearance: every leg keeps it.
  const geometry::ClearanceMap wide(corridor.plan.route.workspace, base + 0.5);
  const std::vector<Vec2>& s = corridor.plan.route.subgoals;
  EXPECT_TRUE(wide.segment_clear(corridor.plan.route.start, s.front()));
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_TRUE(wide.segment_clear(s[i - 1], s[i])) << i;

  const RunRoute maze = plan_run_route(map("maze.wkt"), paper, {}, true);
  ASSERT_TRUE(maze.plan.ok());
  EXPECT_TRUE(maze.widened());
  EXPECT_EQ(maze.config.method, planning::Method::kAuto);
  ASSERT_TRUE(maze.fell_back);
  EXPECT_NE(maze.fell_back->find("widened by the 0.5 m turn room"), std::string::npos);
  EXPECT_TRUE(maze.widened_off_paper);
  EXPECT_FALSE(corridor.widened_off_paper);
  // Without --method (paper_else_auto false) the paper's method is kept, so is its clearance.
  const RunRoute strict = plan_run_route(map("maze.wkt"), paper, {}, false);
  ASSERT_TRUE(strict.plan.ok());
  EXPECT_FALSE(strict.widened());
  EXPECT_EQ(strict.config.method, planning::Method::kPaper);
  EXPECT_DOUBLE_EQ(strict.config.clearance_m, base);

  geometry::Map narrow;  // two 6 m rooms joined by a passage 2.2 m wide and 8 m long
  narrow.parts.push_back({});
  narrow.parts.back().outer = {{0, 0},  {6, 0},  {6, 1.9},  {14, 1.9}, {14, 0}, {20, 0},
                               {20, 6}, {14, 6}, {14, 4.1}, {6, 4.1},  {6, 6},  {0, 6}};
  narrow.start = Vec2{3, 3};
  narrow.goal = Vec2{17, 3};
  const RunRoute kept = plan_run_route(narrow, paper, {}, true);
  ASSERT_TRUE(kept.plan.ok()) << kept.plan.message;
  EXPECT_FALSE(kept.widened());
  EXPECT_DOUBLE_EQ(kept.config.clearance_m, base);

  // A 2.2 m passage straight to the goal, and a 4 m one the long way round a block: the
  // widened route would be 1.8 times as long, so the narrow one is kept.
  geometry::Map detour;
  detour.parts.push_back({});
  detour.parts.back().outer = {{0, 0}, {24, 0}, {24, 12}, {0, 12}};
  detour.parts.back().holes = {{{4, 2.2}, {4, 8}, {20, 8}, {20, 2.2}}};
  detour.start = Vec2{2, 2};
  detour.goal = Vec2{22, 2};
  const RunRoute straight = plan_run_route(detour, paper, {}, true);
  ASSERT_TRUE(straight.plan.ok()) << straight.plan.message;
  EXPECT_FALSE(straight.widened());
  EXPECT_LT(straight.plan.route.length_m, 22.0);  // (21.3 m: along the narrow passage)
  planning::PlannerConfig asked_wide = paper;
  asked_wide.clearance_m = base + 0.5;
  asked_wide.turn_room_m = 0.0;
  const RunRoute round = plan_run_route(detour, asked_wide, {}, true);
  ASSERT_TRUE(round.plan.ok()) << round.plan.message;
  EXPECT_GT(round.plan.route.length_m, kWidenedLengthRatio * straight.plan.route.length_m);

  planning::PlannerConfig no_room = paper;
  no_room.turn_room_m = 0.0;
  EXPECT_FALSE(plan_run_route(map("corridor.wkt"), no_room, {}, true).widened());
  planning::PlannerConfig footprint = paper;
  footprint.method = planning::Method::kFootprint;
  EXPECT_FALSE(plan_run_route(map("corridor.wkt"), footprint, {}, true).widened());
}

TEST(RunRoute, AModelMustHaveSeenTheGoalsItIsShown) {
  TransportConfig c;
  c.pursuit.lookahead_m = 1.5;
  EXPECT_NO_THROW(check_model_reach("m", 3.0, c, 4.0));  // pursuing: the lookahead counts
  try {
    check_model_reach("m", 2.0, c, 4.0);
    ADD_FAILURE() << "a 2 m model shown goals 1.5 m ahead";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_EQ(e.subject(), "--lookahead");
  }
  c.pursuit.lookahead_m = 0.0;  // the paper: each sub-goal, a leg away
  EXPECT_NO_THROW(check_model_reach("m", 8.0, c, 4.0));
  try {
    check_model_reach("m", 6.0, c, 4.0);
    ADD_FAILURE() << "a 6 m model shown 4 m legs";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "--lmax");
  }
}

TEST(RunRoute, TheReplannerPlansFromThePalletOrKeepsTheSubgoals) {
  const geometry::Map corridor =
      geometry::read_map_file(std::string(TSD_MAPS_DIR) + "/corridor.wkt");
  const Replanner replan = replanner(corridor, planning::PlannerConfig{}, *corridor.goal);
  const auto from_start = replan(*corridor.start);
  ASSERT_TRUE(from_start.has_value());
  EXPECT_EQ(from_start->points.back(), *corridor.goal);
  EXPECT_TRUE(from_start->headings_rad.empty());       // a disc route has no headings
  EXPECT_FALSE(replan(Vec2{-100, -100}).has_value());  // off the map: the old sub-goals stay
  // A widened route's re-planner, from a pallet 1.0 m from the wall of an L-shaped corridor 4 m
  // wide (too near for the widened 1.32 m, not for the asked 0.82 m): with the asked clearance,
  // whose path keeps 0.82 m; without it, only the bare half-diagonal's, which rounds the inner
  // corner nearer.
  geometry::Map ell;
  ell.parts.push_back({});
  ell.parts.back().outer = {{0, 0}, {20, 0}, {20, 4}, {4, 4}, {4, 20}, {0, 20}};
  ell.goal = Vec2{2, 18};
  planning::PlannerConfig wide;  // auto: its path rounds the corner at the clearance
  wide.method = planning::Method::kAuto;
  wide.clearance_m += 0.5;
  const Vec2 pallet{10.0, 1.0};
  const double asked_m = planning::PlannerConfig{}.clearance_m;
  const geometry::ClearanceMap asked(ell.parts.front(), asked_m);
  const auto keeps = [&](const std::optional<Subgoals>& s) {
    if (!s) return false;
    Vec2 from = pallet;
    for (const Vec2& p : s->points) {
      if (!asked.segment_clear(from, p)) return false;
      from = p;
    }
    return true;
  };
  const auto with_asked = replanner(ell, wide, *ell.goal, asked_m)(pallet);
  ASSERT_TRUE(with_asked.has_value());
  EXPECT_TRUE(keeps(with_asked));
  const auto without = replanner(ell, wide, *ell.goal)(pallet);
  ASSERT_TRUE(without.has_value());
  EXPECT_FALSE(keeps(without));
}

}  // namespace tsd::transport
