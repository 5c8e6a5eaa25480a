#pragma once
// The measurement both learners make of a network (Algorithm 1, lines 27–29): its success rate
// over seeded episodes, acting greedily but for a random action with a small chance, and the
// unit's record made of it.

#include <cstdint>
#include <functional>
#include <vector>

#include "tsd/learning/mlp.hpp"
#include "tsd/learning/trainer.hpp"

namespace tsd::learning::detail {

/// Success rate of `net` (greedy, but a uniformly random action with chance `eval_epsilon`)
/// over `episodes` episodes seeded seed_base, seed_base + 1, …, spread over `threads` threads,
/// thread w in envs[w] (which must hold that many). The same for any thread count.
double greedy_success(std::vector<TrainingEnv>& envs, int threads, const Mlp& net,
                      float eval_epsilon, int episodes, std::uint64_t seed_base);

/// Measures unit `rec.unit` of a run seeded `seed` (lines 27–29): its success over
/// test_episodes, and at success_threshold over confirm_episodes more (`before_confirm` called
/// first, may be empty), pooled; each on evaluation seeds of its own, never seen in training.
/// `success(episodes, seed_base)` measures the network. Appends `rec` to result.units, and
/// keeps `params()` as the best when its pooled rate beats the best so far.
void measure_unit(UnitRecord rec, std::uint64_t seed, const TrainConfig& config,
                  const std::function<double(int, std::uint64_t)>& success,
                  const std::function<void()>& before_confirm,
                  const std::function<const MlpParams&()>& params, TrainResult& result);

}  // namespace tsd::learning::detail
