// The learner against a task with published DQN figures: CartPole-v1, its dynamics exactly as
// Gymnasium defines them, trained the way cleanrl's dqn.py trains it (500,000 steps, one
// update every 10 steps after 10,000, a target copy every 500 steps, ε 1 → 0.05 over half the
// steps). cleanrl reports episodic returns near the 500 cap; CartPole-v1 counts as solved at a
// mean of 475. If the DQN code (network, backpropagation, Adam, replay, TD target) were wrong,
// this would not reach it: the pushing task's failures cannot be blamed on the learner.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "tsd/learning/dqn.hpp"

using namespace tsd::learning;

namespace {

/// gymnasium/envs/classic_control/cartpole.py (v1: 500 steps), Euler integration, in double;
/// observations handed out as float32 as Gymnasium does.
class CartPole {
 public:
  std::array<float, 4> reset(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (double& v : state_) v = u(rng);
    steps_ = 0;
    return obs();
  }
  /// Returns the next observation; sets `terminated` (pole or cart out of bounds) and
  /// `truncated` (500 steps). The reward is 1 on every step.
  std::array<float, 4> step(int action, bool* terminated, bool* truncated) {
    constexpr double kGravity = 9.8, kMassCart = 1.0, kMassPole = 0.1;
    constexpr double kTotalMass = kMassPole + kMassCart, kLength = 0.5;
    constexpr double kPoleMassLength = kMassPole * kLength, kForceMag = 10.0, kTau = 0.02;
    constexpr double kThetaThreshold = 12 * 2 * M_PI / 360, kXThreshold = 2.4;
    auto& [x, x_dot, theta, theta_dot] = state_;
    const double force = action == 1 ? kForceMag : -kForceMag;
    const double costheta = std::cos(theta);
    const double sintheta = std::sin(theta);
    const double temp = (force + kPoleMassLength * theta_dot * theta_dot * sintheta) / kTotalMass;
    const double thetaacc = (kGravity * sintheta - costheta * temp) /
                            (kLength * (4.0 / 3.0 - kMassPole * costheta * costheta / kTotalMass));
    const double xacc = temp - kPoleMassLength * thetaacc * costheta / kTotalMass;
    x = x + kTau * x_dot;
    x_dot = x_dot + kTau * xacc;
    theta = theta + kTau * theta_dot;
    theta_dot = theta_dot + kTau * thetaacc;
    *terminated =
        x < -kXThreshold || x > kXThreshold || theta < -kThetaThreshold || theta > kThetaThreshold;
    *truncated = !*terminated && ++steps_ >= 500;
    return obs();
  }

 private:
  std::array<float, 4> obs() const {
    return {static_cast<float>(state_[0]), static_cast<float>(state_[1]),
            static_cast<float>(state_[2]), static_cast<float>(state_[3])};
  }
  std::array<double, 4> state_{};
  int steps_ = 0;
};

/// cleanrl dqn.py's defaults for CartPole-v1.
struct CleanrlDqn {
  long total_timesteps = 500'000;
  float learning_rate = 2.5e-4f;
  std::size_t buffer_size = 10'000;
  float gamma = 0.99f;
  long target_network_frequency = 500;
  std::size_t batch_size = 128;
  float start_e = 1.0f;
  float end_e = 0.05f;
  double exploration_fraction = 0.5;
  long learning_starts = 10'000;
  long train_frequency = 10;
};

/// Trains as cleanrl does and returns the greedy policy's mean return over 100 fresh episodes.
double train_and_evaluate(std::uint64_t seed) {
  const CleanrlDqn c;
  DqnConfig d;
  d.network = MlpShape{4, {120, 84}, 2};  // cleanrl's QNetwork
  d.adam.learning_rate = c.learning_rate;
  d.gamma = c.gamma;  // plain DQN target, squared loss, as cleanrl
  DqnLearner dqn(d, seed);
  ReplayBuffer replay(c.buffer_size, 4);
  std::mt19937_64 rng(seed * 7919 + 1);
  CartPole env;
  std::array<float, 4> obs = env.reset(rng);
  Batch batch;
  const double horizon = c.exploration_fraction * static_cast<double>(c.total_timesteps);
  for (long step = 0; step < c.total_timesteps; ++step) {
    const double slope = (c.end_e - c.start_e) / horizon;
    const double eps =
        std::max(slope * static_cast<double>(step) + c.start_e, static_cast<double>(c.end_e));
    int action = 0;
    if (static_cast<double>(rng() >> 11) * 0x1.0p-53 < eps) {
      action = static_cast<int>(rng() % 2);
    } else {
      action = dqn.active().greedy_action(obs);
    }
    bool terminated = false;
    bool truncated = false;
    const std::array<float, 4> next = env.step(action, &terminated, &truncated);
    // cleanrl stores the true next observation and bootstraps unless the episode terminated.
    replay.add(obs, action, 1.0f, next, terminated ? 0.0f : c.gamma);
    obs = terminated || truncated ? env.reset(rng) : next;
    if (step > c.learning_starts) {
      if (step % c.train_frequency == 0) {
        replay.sample(c.batch_size, rng, batch);
        dqn.update(batch);
      }
      if (step % c.target_network_frequency == 0) dqn.sync_target();
    }
  }
  double total = 0;
  std::mt19937_64 eval_rng(seed ^ 0xCA27'90'1EULL);
  for (int e = 0; e < 100; ++e) {
    std::array<float, 4> o = env.reset(eval_rng);
    for (;;) {
      bool terminated = false;
      bool truncated = false;
      o = env.step(dqn.active().greedy_action(o), &terminated, &truncated);
      total += 1;
      if (terminated || truncated) break;
    }
  }
  return total / 100;
}

}  // namespace

// Three training seeds, each deterministic on every machine and thread count.
TEST(CartPole, DqnSolvesItWithinCleanrlsBudget) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const double mean_return = train_and_evaluate(seed);
    std::cout << "CartPole-v1, seed " << seed
              << ": greedy mean return over 100 episodes after 500,000 steps " << mean_return
              << "\n";
    EXPECT_GE(mean_return, 475.0) << "seed " << seed;
  }
}
