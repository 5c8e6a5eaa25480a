#pragma once
// Running many seeded episodes and summarising them (the summary of CONTRACTS.md).

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tsd/sim/push_env.hpp"
#include "tsd/sim/scripted_pusher.hpp"
#include "tsd/sim/tally.hpp"

namespace tsd::sim {

/// Chooses an action from the environment's state and observation.
using Policy =
    std::function<std::size_t(const PushEnv& env, const std::vector<float>& observation)>;
/// Makes a fresh policy for episode `index` with episode seed `seed` (so policies with state or
/// randomness start each episode the same way whatever ran before).
using PolicyFactory = std::function<Policy(std::size_t index, std::uint64_t seed)>;

/// One episode.
struct EpisodeRecord {
  std::uint64_t seed = 0;
  bool success = false;
  Ending ending = Ending::kNone;
  int steps = 0;
  double object_distance_m = 0.0;  ///< the pallet's travel
  double robot_distance_m = 0.0;   ///< the robot's travel
  double time_s = 0.0;             ///< simulated time
  std::vector<Pose> robot_path;    ///< every pose, when kept
  std::vector<Pose> pallet_path;
};

/// Many episodes: the tally (means over the successes, as in the paper's tables), and each.
struct RolloutSummary : RunTally {
  std::vector<EpisodeRecord> episodes;
};

/// The seed of episode `index` of a run seeded `seed` (SplitMix64 of both): independent of how
/// many episodes run, or in what order.
std::uint64_t episode_seed(std::uint64_t seed, std::uint64_t index);

/// Episode `index` of a run, seeded `seed` (its episode_seed), in `env`; every pose kept when
/// `keep_paths`. The same record whatever ran in `env` before (run_episodes is made of these).
EpisodeRecord run_episode(PushEnv& env, const PolicyFactory& policy, std::size_t index,
                          std::uint64_t seed, bool keep_paths);

/// Runs `episodes` episodes of `env`, episode i from episode_seed(seed, i). Keeps every pose
/// when `keep_paths`. On `threads` threads (the others in env.fresh() copies), with the same
/// summary for any count; `policy` must then be safe to call from several threads (every policy
/// here is).
/// `on_episode(done, total)`, when set, hears of each episode done, one call at a time.
RolloutSummary run_episodes(PushEnv& env, const PolicyFactory& policy, std::size_t episodes,
                            std::uint64_t seed, bool keep_paths, int threads = 1,
                            const std::function<void(std::size_t, std::size_t)>& on_episode = {});

/// `base` with, at each step, chance `epsilon` of a uniformly random action instead; the draws
/// are seeded by the episode's seed, so a run stays reproducible whatever else runs.
PolicyFactory with_random_actions(PolicyFactory base, double epsilon);

/// A policy that picks uniformly among the eight actions, seeded.
PolicyFactory random_policy();
/// The scripted pusher (it reads the full poses from the environment, and the route ahead —
/// the sub-goal after the one in force and the next turn — unless `told_goal_after` is false:
/// an ablation), tuned by `config`.
PolicyFactory scripted_policy(bool told_goal_after = true, const ScriptedPusherConfig& config = {});

/// The summary as one JSON object (CONTRACTS.md) plus "control_steps" and "steps_per_s".
std::string summary_json(const RolloutSummary& summary);

/// Trajectories like the paper's Figure 4: the arena, every episode's pallet path (and the
/// robot's, lighter), starts and ends marked, the goal.
std::string trajectories_svg(const PushEnv& env, const RolloutSummary& summary,
                             const std::string& title);

}  // namespace tsd::sim
