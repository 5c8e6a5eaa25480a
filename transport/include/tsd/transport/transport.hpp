#pragma once
// Algorithm 5 of Eoh (2023): the robot pushes the pallet from sub-goal to sub-goal with one
// policy, over many independent seeded trials. Sub-goals are plain points: this module knows no
// planner (a re-planner, when recovery wants one, is handed in as a function).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsd/geometry/map.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/transport/pursuit.hpp"

namespace tsd::transport {

/// Sub-goals in visiting order and, for a route planned for the pallet's rectangle, the heading
/// of its long axis at each (rad, modulo π; empty: none).
struct Subgoals {
  std::vector<Vec2> points;
  std::vector<double> headings_rad;
};

/// Sub-goals from the pallet's current position to the final goal, or nullopt when none.
using Replanner = std::function<std::optional<Subgoals>(Vec2 pallet)>;

/// What is transported where.
struct TransportTask {
  geometry::PolygonData workspace;  ///< walls: the map part holding the start
  Vec2 start;                       ///< m, the pallet's start
  std::vector<Vec2> subgoals;       ///< visiting order; the last is the goal (non-empty)
  /// rad, the pallet's heading at each sub-goal (PushEnv::set_goal_heading), or empty for none
  std::vector<double> subgoal_headings;
  Replanner replan;    ///< may be empty: recovery then only backs off
  sim::EnvConfig env;  ///< physics and MDP (its max_steps is not used)
};

/// Limits and recovery of a trial.
struct TransportConfig {
  /// Control steps one leg (sub-goal) may take, T_step of the paper's Table 2.
  int leg_step_limit = 1000;
  /// Control steps without the pallet getting progress_m closer to its sub-goal after which a
  /// leg is recovered (ours: only with `recovery`; without it a leg runs to leg_step_limit).
  int stall_steps = 400;
  double progress_m = 0.1;  ///< m
  /// Going past the paper: when a leg fails, back off, turn a random amount (so a
  /// deterministic policy does not meet the same state again), re-plan from where the pallet
  /// is and go on, at most max_recoveries times per leg. False: the paper's behaviour.
  bool recovery = true;
  /// per leg, and max_recoveries × the task's sub-goals over a whole trial
  int max_recoveries = 3;
  int backoff_steps = 10;  ///< control steps of reversing (0.06 m each) when recovering
  int max_turn_steps = 8;  ///< then up to this many steps of turning in place, either way
  /// Going past the paper: a sub-goal before the last also counts as reached once the pallet
  /// is within this distance of it and already beyond it, on the next leg's side of the line
  /// through it square to that leg (a pallet that drifts past a way-point by 0.4 m goes on
  /// instead of being brought back to it). 0: only ε_success, as the paper.
  double pass_radius_m = 0.0;  ///< m
  /// Going past the paper: show the policy a goal moving along the route ahead of the pallet
  /// instead of the sub-goal itself; sub-goal k then also counts as reached once the pallet is
  /// on the leg after it (on_next_leg). Off (the paper) by default here; tsdtransport turns it
  /// on. Not for a task with sub-goal headings (it is shown each sub-goal).
  Pursuit pursuit;

  /// Throws Error(kUsage) naming the field, its value and the rule.
  void validate() const;
};

/// Whether the pallet, within pass_radius_m of sub-goal k, has gone past it: beyond it along
/// the leg from `from` (the previous sub-goal, or the start), and on the next leg's side of
/// the line through it square to that leg. Never for the last sub-goal, or with a radius of 0
/// (the paper).
bool subgoal_passed(const std::vector<Vec2>& subgoals, std::size_t k, Vec2 from, Vec2 pallet,
                    double pass_radius_m);

/// One trial.
struct TrialRecord {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  bool success = false;
  Ending ending = Ending::kNone;  ///< kSuccess, kStepLimit or kNoProgress
  int steps = 0;
  int legs_done = 0;                ///< sub-goals reached
  int recoveries = 0;               ///< over the whole trial
  std::vector<int> recovery_steps;  ///< the control step at which each began
  double object_distance_m = 0.0;
  double robot_distance_m = 0.0;
  /// Of robot_distance_m: before the pallet first moved (getting to it from its start)...
  double robot_approach_m = 0.0;
  /// ...and later, in control steps in which the pallet stood still (moved less than
  /// kStillStep): re-staging round it, recovering.
  double robot_still_m = 0.0;
  /// Control steps at the trial's end in which neither body moved (the pallet's centre and the
  /// robot's each by less than kStillStep, the robot's heading by less than kStillTurn): a
  /// trial that ends in a deadlock (a greedy policy repeating an action that a wall blocks)
  /// ends with many.
  int motionless_end_steps = 0;
  double time_s = 0.0;                   ///< simulated
  std::vector<Pose> robot_path;          ///< every pose, when kept
  std::vector<Pose> pallet_path;         ///< every pose, when kept
  std::vector<int> leg_of_step;          ///< index of the sub-goal in force at each kept pose
  std::vector<Vec2> subgoals;            ///< the sub-goals it ended with (re-planning changes them)
  std::vector<double> subgoal_headings;  ///< rad, theirs, or empty
};

/// Which trials a run does: those with index mod count == index_of_shard.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};
/// Parses "I/N" (0 ≤ I < N); throws Error(kUsage) otherwise.
Shard parse_shard(const std::string& text);

/// Many trials: the tally every run summarises (its trials: those of this shard), the robot's
/// travel split as TrialRecord splits it (means over the successes), and each trial.
struct TransportSummary : sim::RunTally {
  double mean_robot_approach_m = 0.0;
  double mean_robot_still_m = 0.0;
  std::size_t recoveries = 0;  ///< over every trial
  /// Failed trials that ended with at least kMotionlessSteps motionless control steps.
  std::size_t motionless_failures = 0;
  std::vector<TrialRecord> records;  ///< by trial index
};

/// m, a pallet whose centre moves less than this in a control step stands still (2.5 cm/s at
/// the default 0.2 s period; a pallet turning on the spot counts as still).
inline constexpr double kStillStep = 0.005;
/// rad, a robot whose heading turns less than this in a control step does not turn.
inline constexpr double kStillTurn = 0.005;
/// Motionless control steps at its end that make a failed trial a motionless failure (20 s at
/// the default period: a policy that has stopped for good, not one pausing to re-stage).
inline constexpr int kMotionlessSteps = 100;

/// The seed of trial `index` of a run seeded `seed`: independent of threads and shards.
std::uint64_t trial_seed(std::uint64_t seed, std::size_t index);

/// An environment for trials of `task` (its legs have their own step limits).
std::unique_ptr<sim::PushEnv> trial_env(const TransportTask& task);

/// One trial of Algorithm 5 in `env` (built from `task`, reused between trials): the pallet at
/// the start with a random heading and the robot at a random free pose within 1.5 m of it (as
/// PushEnv::on_map places them), then the policy pushes towards each sub-goal in turn; a sub-goal
/// is reached when the pallet's centre is within ε_success of it.
TrialRecord run_trial(sim::PushEnv& env, const TransportTask& task,
                      const sim::PolicyFactory& policy, const TransportConfig& config,
                      std::uint64_t seed, std::size_t index, bool keep_paths);

/// Called after each trial with the trials done and the shard's total, one call at a time.
using TrialProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Trials 0..trials−1 of the shard, on `threads` threads (each with its own environment).
/// `keep_paths(index)` says which trials keep every pose; `on_trial`, when set, hears of each
/// trial done. The result does not depend on `threads`. `policy` and `task.replan` must be safe
/// to call from several threads (the re-planner is called under a lock).
TransportSummary run_trials(const TransportTask& task, const sim::PolicyFactory& policy,
                            const TransportConfig& config, std::size_t trials, std::uint64_t seed,
                            int threads, Shard shard,
                            const std::function<bool(std::size_t)>& keep_paths,
                            const TrialProgress& on_trial = {});

/// Trials `indices` of a run seeded `seed` (run_trials' other arguments alike) once more, on
/// this thread, keeping every pose: each trial is seeded by its index alone, so each record is
/// the one the run made, now with its paths (for pages of a few chosen trials of a long run).
std::vector<TrialRecord> rerun_trials(const TransportTask& task, const sim::PolicyFactory& policy,
                                      const TransportConfig& config, std::uint64_t seed,
                                      const std::vector<std::size_t>& indices);

/// Recomputes the totals and means of `s` from its records.
void summarise(TransportSummary& s);

}  // namespace tsd::transport
