// A short seeded training run in a small SLE measurably improves the greedy success rate, and
// the same seed gives the same run.

#include <gtest/gtest.h>

#include <iostream>

#include "tsd/learning/presets.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/sim/scripted_pusher.hpp"

using namespace tsd;

namespace {

learning::TrainResult short_run(std::uint64_t seed, double* before) {
  auto env = sim::PushEnv::sle(4, sim::EnvConfig{});
  learning::TrainConfig c = learning::fast_preset();
  c.demo_episodes = 30;
  c.pretrain_updates = 500;
  c.unit_episodes = 30;
  c.iterations_per_episode = 40;
  c.test_episodes = 30;
  c.epsilon_decay_episodes = 30;
  c.max_units = 2;
  sim::ScriptedPusher pusher(env->config().sim);
  learning::Demonstrator expert{
      [&] { pusher.reset(); },
      [&] { return pusher.act(env->world().robot(), env->world().pallet(), env->goal()); },
      [&](bool stalled) {
        if (stalled) pusher.back_off();
      }};
  learning::Trainer trainer(*env, c, seed, expert);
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
