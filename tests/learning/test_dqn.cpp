// DQN converges to the known optimal Q of a tiny deterministic chain MDP.

#include <gtest/gtest.h>

#include <cmath>

#include "n_step.hpp"
#include "tsd/learning/dqn.hpp"

using namespace tsd::learning;

namespace {
constexpr int kStates = 5;  // 0 … 4; reaching 4 pays 1 and ends the episode
constexpr float kGamma = 0.9f;

std::vector<float> one_hot(int s) {
  std::vector<float> v(kStates, 0.0f);
  v[static_cast<std::size_t>(s)] = 1.0f;
  return v;
}

/// Q*(s, right) = γ^(3 − s); Q*(s, left) = γ · V*(max(s − 1, 0)) with V*(s) = γ^(3 − s).
float q_star(int s, int a) {
  if (a == 1) return std::pow(kGamma, 3 - s);
  return kGamma * std::pow(kGamma, 3 - std::max(s - 1, 0));
}
}  // namespace

TEST(Dqn, LearnsTheOptimalQOfAChain) {
  for (bool double_dqn : {false, true}) {
    DqnConfig c;
    c.network = MlpShape{kStates, {32}, 2};
    c.adam.learning_rate = 3e-3f;
    c.gamma = kGamma;
    c.double_dqn = double_dqn;
    DqnLearner dqn(c, 3);
    ReplayBuffer replay(1000, kStates);
    for (int s = 0; s < kStates - 1; ++s) {
      for (int a = 0; a < 2; ++a) {
        const int next = a == 1 ? s + 1 : std::max(s - 1, 0);
        const bool end = next == kStates - 1;
        replay.add(one_hot(s), a, end ? 1.0f : 0.0f, one_hot(next), end ? 0.0f : kGamma);
      }
    }
    std::mt19937_64 rng(5);
    Batch batch;
    for (int i = 0; i < 4000; ++i) {
      replay.sample(32, rng, batch);
      dqn.update(batch);
      if (i % 50 == 0) dqn.sync_target();
    }
    for (int s = 0; s < kStates - 1; ++s) {
      const Eigen::MatrixXf q =
          dqn.active().predict(Eigen::Map<const Eigen::VectorXf>(one_hot(s).data(), kStates));
      for (int a = 0; a < 2; ++a)
        EXPECT_NEAR(q(a, 0), q_star(s, a), 0.03) << "s " << s << " a " << a;
      EXPECT_EQ(dqn.greedy_action(Eigen::Map<const Eigen::VectorXf>(one_hot(s).data(), kStates)),
                1);
    }
  }
}

TEST(Dqn, HuberClipsTheGradientOfLargeErrors) {
  DqnConfig c;
  c.network = MlpShape{1, {}, 1};
  c.huber = true;
  c.gamma = 0.0f;
  c.adam.learning_rate = 1e-9f;  // effectively no step: the loss is what is checked
  DqnLearner dqn(c, 1);
  dqn.active().params().weights[0].setZero();
  Batch b;
  b.obs = Eigen::MatrixXf::Zero(1, 1);
  b.next_obs = Eigen::MatrixXf::Zero(1, 1);
  b.actions = {0};
  b.rewards = Eigen::VectorXf::Constant(1, 3.0f);
  b.discount = Eigen::VectorXf::Zero(1);
  EXPECT_NEAR(dqn.update(b), 3.0 - 0.5, 1e-6);  // |δ| = 3 > 1: |δ| − ½
}

TEST(ReplayBuffer, OverwritesTheOldestAndSamplesWhatItHolds) {
  ReplayBuffer r(3, 1);
  for (int i = 0; i < 5; ++i) {
    const float v = static_cast<float>(i);
    r.add(std::span<const float>(&v, 1), i, v, std::span<const float>(&v, 1), i == 4 ? 0.0f : 0.9f);
  }
  EXPECT_EQ(r.size(), 3u);
  std::mt19937_64 rng(1);
  Batch b;
  r.sample(200, rng, b);
  for (Eigen::Index j = 0; j < 200; ++j) {
    EXPECT_GE(b.obs(0, j), 2.0f);  // 0 and 1 were overwritten
    EXPECT_EQ(b.rewards(j), b.obs(0, j));
    EXPECT_EQ(b.discount(j), b.obs(0, j) == 4.0f ? 0.0f : 0.9f);
  }
}

TEST(NStep, ReturnsAndDiscountsOverTheWindowAndAtTheEnd) {
  ReplayBuffer r(10, 1);
  detail::NStepWriter w(3, 0.5f);
  auto o = [](float v) { return std::vector<float>{v}; };
  // Rewards 1, 2, 4, 8 then the episode terminates.
  w.push(o(0), 0, 1, o(1), false, false, r);
  w.push(o(1), 0, 2, o(2), false, false, r);
  w.push(o(2), 0, 4, o(3), false, false, r);  // emits s0: 1 + 0.5·2 + 0.25·4 = 3, s′ = 3, γ³
  w.push(o(3), 0, 8, o(4), true, false,
         r);  // emits s1 (2 + 2 + 2 = 6), s2 (4 + 4), s3 (8), all terminal
  ASSERT_EQ(r.size(), 4u);
  std::mt19937_64 rng(1);
  Batch b;
  r.sample(400, rng, b);
  for (Eigen::Index j = 0; j < b.obs.cols(); ++j) {
    const int s = static_cast<int>(b.obs(0, j));
    const float want[4] = {3.0f, 6.0f, 8.0f, 8.0f};
    EXPECT_FLOAT_EQ(b.rewards(j), want[s]) << s;
    EXPECT_FLOAT_EQ(b.discount(j), s == 0 ? 0.125f : 0.0f) << s;
    EXPECT_FLOAT_EQ(b.next_obs(0, j), s == 0 ? 3.0f : 4.0f) << s;
  }
}

TEST(Dqn, LargeMarginLossRaisesTheDemonstratedAction) {
  DqnConfig c;
  c.network = MlpShape{2, {8}, 3};
  c.margin_weight = 1.0f;
  c.gamma = 0.0f;
  c.adam.learning_rate = 1e-2f;
  DqnLearner dqn(c, 4);
  Batch b;
  b.obs = Eigen::MatrixXf::Constant(2, 1, 0.5f);
  b.next_obs = b.obs;
  b.actions = {2};
  b.rewards = Eigen::VectorXf::Zero(1);
  b.discount = Eigen::VectorXf::Zero(1);
  b.demo = {1};
  for (int i = 0; i < 300; ++i) dqn.update(b);
  const Eigen::MatrixXf q = dqn.active().predict(b.obs);
  EXPECT_EQ(dqn.greedy_action(b.obs.col(0)), 2);
  EXPECT_GE(q(2, 0) - std::max(q(0, 0), q(1, 0)), 0.79f);  // by about the margin
}
