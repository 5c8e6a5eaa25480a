#pragma once
// The measurement both learners make of a network (Algorithm 1, lines 27–29): its success rate
// over seeded episodes, acting greedily but for a random action with a small chance.

#include <cstdint>
#include <vector>

#include "tsd/learning/mlp.hpp"
#include "tsd/learning/trainer.hpp"

namespace tsd::learning::detail {

/// Success rate of `net` (greedy, but a uniformly random action with chance `eval_epsilon`)
/// over `episodes` episodes seeded seed_base, seed_base + 1, …, spread over `threads` threads,
/// thread w in envs[w] (which must hold that many). The same for any thread count.
double greedy_success(std::vector<TrainingEnv>& envs, int threads, const Mlp& net,
                      float eval_epsilon, int episodes, std::uint64_t seed_base);

}  // namespace tsd::learning::detail
