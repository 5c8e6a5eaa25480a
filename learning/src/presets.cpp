#include "tsd/learning/presets.hpp"

#include "tsd/core/error.hpp"

namespace tsd::learning {

TrainConfig paper_preset() {
  TrainConfig c;  // the defaults are Table 2's
  c.dqn.network = MlpShape{18, {256, 256, 256, 256}, 8};
  c.dqn.adam.learning_rate = 1e-3f;
  c.dqn.gamma = 0.99f;
  return c;
}

TrainConfig fast_preset() {
  TrainConfig c;
  c.dqn.network = MlpShape{18, {256, 256, 256}, 8};
  c.dqn.adam.learning_rate = 5e-4f;
  c.dqn.gamma = 0.99f;
  c.dqn.double_dqn = true;
  c.dqn.huber = true;
  c.dqn.margin = 0.8f;
  c.dqn.margin_weight = 1.0f;
  c.batch = 64;
  c.replay_capacity = 500'000;
  c.n_step = 10;
  c.demo_episodes = 300;
  c.demo_fraction = 0.5;
  c.pretrain_updates = 10'000;  // DQfD pre-training on the demonstrations
  c.stuck_window = 64;          // the scripted pusher takes over a stalled or looping agent
  c.takeover_steps = 40;
  c.weight_average = 0.0005f;  // units measured (and the best kept) on the weight average
  c.unit_episodes = 100;
  c.iterations_per_episode = 100;
  c.target_period_episodes = 4;
  c.test_episodes =
      100;  // 50 left ±0.04 of noise on a 0.9 success rate: too little to pick a unit by
  c.epsilon_start = 0.5f;
  c.epsilon_end = 0.05f;
  c.epsilon_decay_episodes = 300;
  // A unit at the threshold must hold it on 1,000 more episodes (pooled over 1,100: ±0.004 at
  // 0.98; with 500, an 8 m model stopped at 0.98 pooled held 0.971 on 1,000 fresh episodes).
  c.confirm_episodes = 1000;
  c.eval_epsilon = 0.03f;  // measured: docs/results.md, "acting with ε"
  c.max_units = 40;
  return c;
}

TrainConfig rl_preset() {
  // The fast preset's learner with no teacher: no demonstrations, no pre-training, no take-over.
  TrainConfig c = fast_preset();
  c.demo_episodes = 0;
  c.pretrain_updates = 0;
  c.stuck_window = 0;
  c.dqn.margin_weight = 0.0f;
  c.her_goals = 4;  // hindsight: each episode replayed aimed at 4 places the pallet reached
  c.replay_capacity = 2'000'000;
  c.epsilon_start = 1.0f;
  c.epsilon_end = 0.05f;
  c.epsilon_decay_episodes = 500;
  c.eval_epsilon = 0.0f;  // measured, kept and shipped greedy
  c.max_units = 20;       // the paper's 2,000 episodes (6 m)
  return c;
}

TrainConfig imitate_preset() {
  // Ours: no reinforcement at all; the scripted pusher imitated (learning/imitation.hpp).
  TrainConfig c;
  c.dqn.network = MlpShape{18, {256, 256, 256}, 8};
  c.dqn.adam.learning_rate = 5e-4f;
  c.dagger = true;
  // The expert drives every round (behaviour cloning on a growing set of its episodes):
  // measured better here than handing the driving over (β 0.8 or 0.9 a round), whose labels
  // come from an expert whose own phase the network's steps have put out of step
  // (docs/results.md, "Imitation through doors").
  c.dagger_beta = 1.0f;
  c.batch = 256;
  c.replay_capacity = 2'000'000;  // labels kept: every round's, for runs of this length
  c.unit_episodes = 100;
  c.iterations_per_episode = 100;  // 10,000 updates a round
  c.test_episodes = 100;
  c.confirm_episodes = 1000;  // as the fast and rl presets
  c.eval_epsilon = 0.0f;      // measured, kept and shipped greedy
  c.epsilon_start = 0.0f;     // (Algorithm 1's; unused)
  c.epsilon_end = 0.0f;
  c.max_units = 10;  // 1,000 of the expert's episodes: measured, docs/results.md
  return c;
}

TrainConfig preset_named(const std::string& name) {
  if (name == "paper") return paper_preset();
  if (name == "fast") return fast_preset();
  if (name == "rl") return rl_preset();
  if (name == "imitate") return imitate_preset();
  throw Error(ErrorKind::kUsage, "--preset",
              "must be paper, fast, rl or imitate, got '" + name + "'");
}

}  // namespace tsd::learning
