// A short seeded training run in a small SLE measurably improves the greedy success rate, and
// the same seed gives the same run.

#include <gtest/gtest.h>

#include <iostream>

#include "tsd/learning/presets.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/training/sle_training.hpp"

using namespace tsd;

namespace {

learning::TrainResult short_run(std::uint64_t seed, double* before, int threads = 1) {
  learning::TrainConfig c = learning::fast_preset();
  c.demo_episodes = 30;
  c.pretrain_updates = 500;
  c.unit_episodes = 30;
  c.iterations_per_episode = 40;
  c.test_episodes = 30;
  c.epsilon_decay_episodes = 30;
  c.max_units = 2;
  learning::Trainer trainer(
      training::with_scripted_pusher([] { return sim::PushEnv::sle(4, sim::EnvConfig{}); }), c,
      seed, threads);
  if (before != nullptr) *before = trainer.evaluate(30, 777);
  return trainer.run();
}

}  // namespace

TEST(SleTraining, AShortSeededRunImprovesTheSuccessRate) {
  double before = 0;
  const learning::TrainResult r = short_run(1, &before);
  ASSERT_FALSE(r.units.empty());
  EXPECT_GT(r.best_success, before + 0.2) << "before " << before << ", best " << r.best_success;
  std::cout << "greedy success before " << before << ", best unit " << r.best_success << "\n";
}

TEST(SleTraining, SameSeedSameRun) {
  const learning::TrainResult a = short_run(2, nullptr);
  const learning::TrainResult b = short_run(2, nullptr);
  ASSERT_EQ(a.units.size(), b.units.size());
  for (std::size_t i = 0; i < a.units.size(); ++i) {
    EXPECT_EQ(a.units[i].success_rate, b.units[i].success_rate);
    EXPECT_EQ(a.units[i].mean_loss, b.units[i].mean_loss);
  }
}

// The fast preset's parts in the SLE (scripted demonstrations, take-overs, the weight average,
// confirmation-free measurement) on two threads: the same run as on one.
TEST(SleTraining, TwoThreadsSameRun) {
  const learning::TrainResult a = short_run(4, nullptr, 1);
  const learning::TrainResult b = short_run(4, nullptr, 2);
  ASSERT_EQ(a.units.size(), b.units.size());
  for (std::size_t i = 0; i < a.units.size(); ++i) {
    EXPECT_EQ(a.units[i].success_rate, b.units[i].success_rate);
    EXPECT_EQ(a.units[i].mean_loss, b.units[i].mean_loss);
  }
  EXPECT_EQ(a.takeovers, b.takeovers);
  for (std::size_t l = 0; l < a.best_params.weights.size(); ++l) {
    EXPECT_EQ(a.best_params.weights[l], b.best_params.weights[l]);
  }
}
