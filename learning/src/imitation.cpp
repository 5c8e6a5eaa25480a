#include "tsd/learning/imitation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "greedy_success.hpp"
#include "label_memory.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/parallel.hpp"
#include "tsd/learning/adam.hpp"

namespace tsd::learning {

namespace {

double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// An episode from `seed`, each step driven by the expert with chance `beta` (else by `net`,
/// greedily) and then replaced by a random action with chance `noise`, each state labelled with
/// the expert's action.
LabelledEpisode run_labelled(TrainingEnv& te, const Mlp& net, double beta, double noise,
                             std::uint64_t seed) {
  LabelledEpisode ep;
  std::mt19937_64 mix(seed ^ 0xDA66E2DA66E2ULL);
  if (te.demonstrator.reset) te.demonstrator.reset();
  std::vector<float> obs = te.env->reset(seed);
  for (;;) {
    const std::size_t label = te.demonstrator.act();
    if (label >= te.env->action_count()) {
      throw Error(ErrorKind::kUsage, "dagger",
                  "the expert's action " + std::to_string(label) + " is not one of the " +
                      std::to_string(te.env->action_count()) + " actions");
    }
    const std::size_t a =
        imitation_action(label, net, obs, beta, noise, te.env->action_count(), mix);
    ep.obs.insert(ep.obs.end(), obs.begin(), obs.end());
    ep.labels.push_back(static_cast<int>(label));
    StepOutcome out = te.env->step(a);
    if (out.terminated || out.truncated) {
      ep.success = out.ending == Ending::kSuccess;
      return ep;
    }
    obs = std::move(out.observation);
  }
}

/// One Adam step on the cross-entropy of a mini-batch of labels; returns the mean loss.
double classify_step(Mlp& net, Adam& adam, MlpParams& grads, const detail::LabelMemory& memory,
                     std::size_t batch, std::mt19937_64& rng, Eigen::MatrixXf& x,
                     std::vector<int>& y) {
  const auto n = static_cast<long>(batch);
  for (long b = 0; b < n; ++b) {
    const std::size_t i = rng() % memory.size();
    x.col(b) = Eigen::Map<const Eigen::VectorXf>(memory.obs(i), x.rows());
    y[static_cast<std::size_t>(b)] = memory.label(i);
  }
  Eigen::MatrixXf d = net.forward(x);  // the logits, then dLoss/dlogits
  double loss = 0.0;
  for (long b = 0; b < n; ++b) {
    auto col = d.col(b);
    const float top = col.maxCoeff();
    col = (col.array() - top).exp().matrix();
    const float sum = col.sum();
    col /= sum;
    const int label = y[static_cast<std::size_t>(b)];
    loss -= std::log(std::max(col(label), 1e-30f));
    col(label) -= 1.0f;
  }
  d /= static_cast<float>(n);
  net.backward(d, grads);
  adam.step(net.params(), grads);
  return loss / static_cast<double>(n);
}

}  // namespace

std::size_t imitation_action(std::size_t label, const Mlp& net, const std::vector<float>& obs,
                             double beta, double noise, std::size_t actions, std::mt19937_64& mix) {
  const bool by_expert = uniform(mix) < beta;
  const std::size_t a = by_expert ? label : static_cast<std::size_t>(net.greedy_action(obs));
  const bool noisy = uniform(mix) < noise;
  const auto random = static_cast<std::size_t>(mix() % actions);
  return noisy ? random : a;
}

TrainResult imitate(const TrainingEnvMaker& make_env, const TrainConfig& config, std::uint64_t seed,
                    int threads, const std::function<void(const TrainProgress&)>& on_progress) {
  config.validate();
  if (threads < 1) throw Error(ErrorKind::kUsage, "threads", "must be ≥ 1");
  std::vector<TrainingEnv> envs;
  for (int w = 0; w < threads; ++w) {
    envs.push_back(make_env());
    if (!envs.back().demonstrator.act) {
      throw Error(ErrorKind::kUsage, "dagger", "imitation needs an expert (a demonstrator)");
    }
  }
  const double noise = config.dagger_noise;
  return imitate_episodes(
      [&envs, noise](int worker, std::uint64_t s, const Mlp& net, double beta) {
        return run_labelled(envs[static_cast<std::size_t>(worker)], net, beta, noise, s);
      },
      [&envs, threads, &config](const Mlp& net, int n, std::uint64_t seed_base) {
        return detail::greedy_success(envs, threads, net, config.eval_epsilon, n, seed_base);
      },
      envs.front().env->observation_size(), envs.front().env->action_count(), config, seed, threads,
      on_progress);
}

TrainResult imitate_episodes(const LabelledEpisodeRunner& run, const GreedyMeasure& measure,
                             std::size_t obs_size, std::size_t actions, const TrainConfig& config,
                             std::uint64_t seed, int threads,
                             const std::function<void(const TrainProgress&)>& on_progress) {
  config.validate();
  if (threads < 1) throw Error(ErrorKind::kUsage, "threads", "must be ≥ 1");
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  if (static_cast<std::size_t>(config.dqn.network.inputs) != obs_size ||
      static_cast<std::size_t>(config.dqn.network.outputs) != actions) {
    throw Error(ErrorKind::kUsage, "network",
                "its " + std::to_string(config.dqn.network.inputs) + " inputs and " +
                    std::to_string(config.dqn.network.outputs) + " outputs must be the " +
                    "environment's observation (" + std::to_string(obs_size) + ") and actions (" +
                    std::to_string(actions) + ")");
  }
  if (actions > 256) {
    throw Error(ErrorKind::kUsage, "dagger", "labels are kept for at most 256 actions");
  }
  Mlp net(config.dqn.network, seed);
  net.set_threads(threads);
  Adam adam(net.params(), config.dqn.adam);
  adam.set_threads(threads);
  MlpParams grads = net.params().zeros_like();
  detail::LabelMemory memory(config.replay_capacity, obs_size);
  std::mt19937_64 rng(seed ^ 0xDA66E2000000ULL);
  Eigen::MatrixXf x(static_cast<long>(obs_size), static_cast<long>(config.batch));
  std::vector<int> y(config.batch);

  TrainResult result;
  long episodes = 0;
  long env_steps = 0;
  // Where training is, for on_progress (β in the ε field).
  const auto progress = [&](int unit, double beta) {
    TrainProgress p;
    p.phase = TrainPhase::kEpisodes;
    p.unit = unit;
    p.max_units = config.max_units;
    p.unit_episodes = config.unit_episodes;
    p.episode = episodes;
    p.max_episodes = static_cast<long>(config.unit_episodes) * config.max_units;
    p.epsilon = static_cast<float>(beta);
    p.imitation = true;
    p.last_success = result.units.empty() ? -1.0 : result.units.back().success_rate;
    p.env_steps = env_steps;
    p.elapsed_s = elapsed();
    return p;
  };
  for (int unit = 1; unit <= config.max_units; ++unit) {
    // The round's episodes, on every thread; their labels into memory in episode order.
    const double beta = std::pow(static_cast<double>(config.dagger_beta), unit - 1);
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(config.unit_episodes));
    for (auto& s : seeds) s = rng();
    std::vector<LabelledEpisode> round(seeds.size());
    parallel_for(seeds.size(), threads, [&](int worker, std::size_t i) {
      round[i] = run(worker, seeds[i], net, beta);
      for (const int label : round[i].labels) {
        if (label < 0 || static_cast<std::size_t>(label) >= actions) {
          throw Error(ErrorKind::kUsage, "dagger",
                      "the expert's action " + std::to_string(label) + " is not one of the " +
                          std::to_string(actions) + " actions");
        }
      }
      if (round[i].obs.size() != round[i].labels.size() * obs_size) {
        throw Error(ErrorKind::kUsage, "dagger", "an episode's observations and labels differ");
      }
    });
    int driven_ok = 0;
    for (const LabelledEpisode& ep : round) {
      driven_ok += ep.success ? 1 : 0;
      env_steps += static_cast<long>(ep.labels.size());
      if (!ep.success && !config.dagger_keep_failures) continue;
      for (std::size_t k = 0; k < ep.labels.size(); ++k) {
        memory.push(ep.obs.data() + k * obs_size, ep.labels[k]);
      }
      result.demo_transitions += static_cast<long>(ep.labels.size());
    }
    episodes += config.unit_episodes;
    if (unit == 1) result.expert_success = driven_ok / static_cast<double>(round.size());
    if (on_progress) on_progress(progress(unit, beta));
    // The classifier on everything gathered so far.
    double loss_sum = 0.0;
    // (None while no episode has been kept.)
    const long updates = memory.size() == 0 ? 0
                                            : static_cast<long>(config.iterations_per_episode) *
                                                  config.unit_episodes;
    for (long u = 0; u < updates; ++u) {
      loss_sum += classify_step(net, adam, grads, memory, config.batch, rng, x, y);
    }
    // Measured as Algorithm 1's units are.
    UnitRecord rec;
    rec.unit = unit;
    rec.episodes = episodes;
    rec.env_steps = env_steps;
    rec.updates = adam.steps();
    rec.epsilon = static_cast<float>(beta);
    rec.imitation = true;
    rec.mean_loss = updates > 0 ? loss_sum / static_cast<double>(updates) : 0.0;
    detail::measure_unit(
        rec, seed, config,
        [&](int n, std::uint64_t seed_base) { return measure(net, n, seed_base); }, {},
        [&net]() -> const MlpParams& { return net.params(); }, result);
    if (on_progress) {
      TrainProgress p = progress(unit, beta);
      p.recent_loss = rec.mean_loss;
      p.unit_done = &result.units.back();
      on_progress(p);
    }
    if (result.best_success >= config.success_threshold) result.reached_threshold = true;
    if (result.reached_threshold && unit >= config.min_units) break;
  }
  return result;
}

}  // namespace tsd::learning
