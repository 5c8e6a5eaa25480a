#include "checkpoint_trainer.hpp"

#include <nlohmann/json.hpp>

#include "fuzz_input.hpp"
#include "tsd/learning/presets.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/training/sle_training.hpp"

namespace tsd::fuzz {

namespace {

constexpr std::uint64_t kSeed = 7;

learning::TrainConfig small_config() {
  learning::TrainConfig c = learning::preset_named("rl");
  c.dqn.network.hidden = {16};
  c.unit_episodes = 2;
  c.iterations_per_episode = 2;
  c.test_episodes = 1;
  c.batch = 8;
  c.replay_capacity = 64;
  c.epsilon_decay_episodes = 2;
  c.max_units = 2;
  c.min_units = 1;
  c.confirm_episodes = 0;
  return c;
}

learning::Trainer make_trainer() {
  const learning::TrainingEnvMaker envs = [] {
    return learning::TrainingEnv{sim::PushEnv::sle(6.0, sim::EnvConfig{}), {}};
  };
  return learning::Trainer(envs, small_config(), kSeed, 1);
}

}  // namespace

learning::Trainer checkpoint_trainer() {
  return make_trainer();
}

std::string checkpoint_seed() {
  learning::Trainer trainer = make_trainer();
  std::string bytes;
  bool saved = false;
  trainer.run({}, [&](const learning::Trainer& t) {
    if (!saved) bytes = t.checkpoint();
    saved = true;
  });
  nlohmann::json j;
  j["sle_m"] = 6.0;
  j["preset"] = "rl";
  j["seed"] = kSeed;
  j["command"] = "tsdtrain --sle 6 --preset rl --seed 7";
  j["final_eval_episodes"] = 100;
  j["max_units"] = 2;
  j["overrides"] = std::vector<std::string>{"unit_episodes=2"};
  j["goal_chain"] = 1;
  return j.dump(2) + std::string(kSeparator) + bytes;
}

}  // namespace tsd::fuzz
