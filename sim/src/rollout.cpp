#include "tsd/sim/rollout.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <random>

#include "tsd/core/parallel.hpp"
#include "tsd/sim/scripted_pusher.hpp"

namespace tsd::sim {

std::uint64_t episode_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + index + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

EpisodeRecord run_episode(PushEnv& env, const PolicyFactory& make_policy, std::size_t index,
                          std::uint64_t seed, bool keep_paths) {
  EpisodeRecord rec;
  rec.seed = seed;
  std::vector<float> obs = env.reset(rec.seed);
  Policy policy = make_policy(index, rec.seed);
  if (keep_paths) {
    rec.robot_path.push_back(env.world().robot());
    rec.pallet_path.push_back(env.world().pallet());
  }
  for (;;) {
    StepOutcome out = env.step(policy(env, obs));
    if (keep_paths) {
      rec.robot_path.push_back(env.world().robot());
      rec.pallet_path.push_back(env.world().pallet());
    }
    obs = std::move(out.observation);
    if (out.terminated || out.truncated) {
      rec.success = out.ending == Ending::kSuccess;
      rec.ending = out.ending;
      break;
    }
  }
  rec.steps = env.steps();
  rec.object_distance_m = env.object_travel_m();
  rec.robot_distance_m = env.robot_travel_m();
  rec.time_s = env.steps() * env.config().sim.control_period_s;
  return rec;
}

RolloutSummary run_episodes(PushEnv& env, const PolicyFactory& make_policy, std::size_t episodes,
                            std::uint64_t seed, bool keep_paths, int threads,
                            const std::function<void(std::size_t, std::size_t)>& on_episode) {
  const auto t0 = std::chrono::steady_clock::now();
  RolloutSummary s;
  s.seed = seed;
  s.episodes.resize(episodes);
  // Every other thread's environment is made before any episode runs: `env` changes (its goal
  // moves along a chain) once episodes run in it.
  std::vector<std::unique_ptr<PushEnv>> others(static_cast<std::size_t>(std::max(threads, 1)));
  for (std::size_t w = 1; w < others.size() && w < episodes; ++w) others[w] = env.fresh();
  std::mutex progress_lock;
  std::size_t done = 0;
  parallel_for(episodes, std::max(threads, 1), [&](int worker, std::size_t i) {
    PushEnv* e = worker > 0 ? others[static_cast<std::size_t>(worker)].get() : &env;
    s.episodes[i] = run_episode(*e, make_policy, i, episode_seed(seed, i), keep_paths);
    if (on_episode) {
      const std::lock_guard<std::mutex> hold(progress_lock);
      on_episode(++done, episodes);
    }
  });
  // Totals in episode order, so they do not depend on which thread ran what.
  for (const EpisodeRecord& rec : s.episodes) {
    s.add(rec.success, rec.ending, rec.steps, rec.object_distance_m, rec.robot_distance_m,
          rec.time_s);
  }
  s.finish();
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

PolicyFactory random_policy() {
  return [](std::size_t, std::uint64_t seed) -> Policy {
    auto rng = std::make_shared<std::mt19937_64>(seed ^ 0xA5A5A5A5ULL);
    return [rng](const PushEnv&, const std::vector<float>&) {
      return static_cast<std::size_t>((*rng)() % kActionCount);
    };
  };
}

PolicyFactory with_random_actions(PolicyFactory base, double epsilon) {
  if (epsilon <= 0.0) return base;
  return [base = std::move(base), epsilon](std::size_t index, std::uint64_t seed) -> Policy {
    auto rng = std::make_shared<std::mt19937_64>(episode_seed(seed, 0xE951));
    return [policy = base(index, seed), rng, epsilon](const PushEnv& env,
                                                      const std::vector<float>& obs) {
      const double u = static_cast<double>((*rng)() >> 11) * 0x1.0p-53;
      const std::size_t random = static_cast<std::size_t>((*rng)() % kActionCount);
      // Both draws every step, so the choice does not shift the stream.
      return u < epsilon ? random : policy(env, obs);
    };
  };
}

PolicyFactory scripted_policy(bool told_goal_after, const ScriptedPusherConfig& config) {
  return [told_goal_after, config](std::size_t, std::uint64_t) -> Policy {
    auto pusher = std::make_shared<std::optional<ScriptedPusher>>();
    return [pusher, told_goal_after, config](const PushEnv& env, const std::vector<float>&) {
      if (!*pusher) {
        pusher->emplace(env.config().sim, config);
        (*pusher)->set_walls(env.walls());
      }
      return (*pusher)->act(env.world().robot(), env.world().pallet(), env.goal(),
                            env.goal_heading(), told_goal_after ? env.goal_after() : std::nullopt,
                            told_goal_after ? env.turn_ahead() : std::nullopt);
    };
  };
}

}  // namespace tsd::sim
