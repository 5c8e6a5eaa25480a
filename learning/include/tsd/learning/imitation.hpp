#pragma once
// Ours, beside Algorithm 1: DAgger (Ross, Gordon & Bagnell 2011), imitation of an expert on the
// states the learner itself reaches. For skills the DQN does not find here (a pallet lined up
// for a door, docs/results.md): the expert (the scripted pusher, which sees the pallet's full
// pose) labels every state of every episode with its action, the network is trained as a
// classifier of those labels over everything gathered, and the next round's episodes are driven
// more and more by the network, so that it learns to recover from its own mistakes.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "tsd/learning/trainer.hpp"

namespace tsd::learning {

/// Runs DAgger in `make_env`'s environments (each with its demonstrator: the expert), with the
/// TrainConfig fields it shares with Algorithm 1 — the network and Adam; rounds of unit_episodes
/// episodes (a unit each, min_units to max_units of them); after each round
/// iterations_per_episode × unit_episodes updates on mini-batches of `batch` labels drawn from
/// the last replay_capacity labels; each round measured greedily on test_episodes (and
/// confirm_episodes) fresh episodes, the best kept, stopping at success_threshold. In round k
/// every step is driven by the expert with chance dagger_beta^(k−1) (round 1: the expert alone)
/// and otherwise by the network's greedy action, and any step is replaced by a uniformly random
/// action with chance dagger_noise; the expert's action is the label either way.
/// Loss: cross-entropy of the softmax of the network's outputs, so its greedy action (argmax,
/// as a Q-network's) is the action it rates likeliest. TrainResult::demo_transitions counts the
/// labels, TrainResult::expert_success is round 1's success (the expert driving, but for the
/// noise's random steps). Deterministic for a
/// given seed, the same for any thread count. Throws Error(kUsage) for an invalid config or an
/// environment without a demonstrator.
TrainResult imitate(const TrainingEnvMaker& make_env, const TrainConfig& config, std::uint64_t seed,
                    int threads = 1,
                    const std::function<void(const TrainProgress&)>& on_progress = {});

/// One episode's states, each labelled with the expert's action there.
struct LabelledEpisode {
  std::vector<float> obs;  ///< the observations, one after another
  std::vector<int> labels;
  bool success = false;
};
/// The action an imitation step takes: the expert's `label` with chance `beta`, else `net`'s
/// greedy action for `obs`; then, with chance `noise`, a uniformly random one of `actions`
/// instead. Three draws from `mix` every step, whichever is taken, so the stream never shifts.
std::size_t imitation_action(std::size_t label, const Mlp& net, const std::vector<float>& obs,
                             double beta, double noise, std::size_t actions, std::mt19937_64& mix);

/// Runs the episode of `seed` on worker `worker` (one at a time on each), every step driven by
/// the expert with chance `beta` and otherwise by `net`'s greedy action, and returns it labelled.
using LabelledEpisodeRunner =
    std::function<LabelledEpisode(int worker, std::uint64_t seed, const Mlp& net, double beta)>;
/// The success rate of `net` acting greedily (but as TrainConfig::eval_epsilon says) over
/// `episodes` episodes seeded from `seed_base`; the same for any thread count.
using GreedyMeasure = std::function<double(const Mlp& net, int episodes, std::uint64_t seed_base)>;

/// imitate's rounds on episodes from anywhere (ours: whole transport runs, recoveries included,
/// training/transport_imitation.hpp): `run` gives each round's labelled episodes (noise is the
/// runner's to add), `measure` measures each round's network; networks of `obs_size` inputs
/// and `actions` outputs. The rest as imitate.
TrainResult imitate_episodes(const LabelledEpisodeRunner& run, const GreedyMeasure& measure,
                             std::size_t obs_size, std::size_t actions, const TrainConfig& config,
                             std::uint64_t seed, int threads = 1,
                             const std::function<void(const TrainProgress&)>& on_progress = {});

}  // namespace tsd::learning
