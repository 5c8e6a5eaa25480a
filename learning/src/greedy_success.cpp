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

void detail::measure_unit(UnitRecord rec, std::uint64_t seed, const TrainConfig& config,
                          const std::function<double(int, std::uint64_t)>& success,
                          const std::function<void()>& before_confirm,
                          const std::function<const MlpParams&()>& params, TrainResult& result) {
  const std::uint64_t eval_base = seed * 1'000'003ULL + 0x7E57000000ULL;
  const auto unit = static_cast<std::uint64_t>(rec.unit);
  rec.success_rate = success(config.test_episodes, eval_base + unit * 1000);
  rec.pooled_rate = rec.success_rate;
  if (rec.success_rate >= config.success_threshold && config.confirm_episodes > 0) {
    if (before_confirm) before_confirm();
    rec.confirm_rate = success(config.confirm_episodes, eval_base + 0x00C0'0000ULL + unit * 1000);
    rec.pooled_rate =
        (rec.success_rate * config.test_episodes + rec.confirm_rate * config.confirm_episodes) /
        (config.test_episodes + config.confirm_episodes);
  }
  result.units.push_back(rec);
  if (rec.pooled_rate > result.best_success) {
    result.best_success = rec.pooled_rate;
    result.best_unit = rec.unit;
    result.best_params = params();
  }
}

}  // namespace tsd::learning
