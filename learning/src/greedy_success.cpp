#include "greedy_success.hpp"

#include <random>

#include "tsd/core/parallel.hpp"

namespace tsd::learning {

double detail::greedy_success(std::vector<TrainingEnv>& envs, int threads, const Mlp& net,
                              float eval_epsilon, int episodes, std::uint64_t seed_base) {
  std::vector<unsigned char> success(static_cast<std::size_t>(episodes), 0);
  parallel_for(success.size(), threads, [&](int worker, std::size_t i) {
    Environment& env = *envs[static_cast<std::size_t>(worker)].env;
    const std::uint64_t seed = seed_base + static_cast<std::uint64_t>(i);
    std::vector<float> obs = env.reset(seed);
    std::mt19937_64 noise(seed ^ 0xE951E951E951ULL);  // never the training stream
    for (;;) {
      auto best = static_cast<std::size_t>(net.greedy_action(obs));
      const double u = static_cast<double>(noise() >> 11) * 0x1.0p-53;
      const auto random = static_cast<std::size_t>(noise() % env.action_count());
      if (u < eval_epsilon) best = random;
      StepOutcome out = env.step(best);
      if (out.terminated || out.truncated) {
        success[i] = out.ending == Ending::kSuccess ? 1 : 0;
        break;
      }
      obs = std::move(out.observation);
    }
  });
  int successes = 0;
  for (const unsigned char ok : success) successes += ok;
  return static_cast<double>(successes) / episodes;
}

}  // namespace tsd::learning
