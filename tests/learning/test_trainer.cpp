// Algorithm 1 on a small deterministic environment: a corridor of cells where only walking to
// the far end pays. A short seeded run must reach the threshold, and the same seed must give
// the same training.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <span>

#include "tsd/core/error.hpp"
#include "tsd/learning/trainer.hpp"

using namespace tsd;
using namespace tsd::learning;

namespace {

/// One step of a walk on cells 0 … last (actions left, right, stay): success on reaching
/// `last`, truncated after `limit` steps. The caller fills in the observation.
StepOutcome walk(int& cell, int& steps, std::size_t a, int last, int limit) {
  cell = std::clamp(cell + (a == 0 ? -1 : a == 1 ? 1 : 0), 0, last);
  ++steps;
  StepOutcome out;
  if (cell == last) {
    out.reward = 1.0;
    out.terminated = true;
    out.ending = Ending::kSuccess;
  } else if (steps >= limit) {
    out.truncated = true;
    out.ending = Ending::kStepLimit;
  }
  return out;
}

/// Cells 0 … 7, start at a seeded cell in 0 … 3, goal 7; actions left/right/stay; 30 steps.
class Corridor : public Environment {
 public:
  std::size_t observation_size() const override { return 8; }
  std::size_t action_count() const override { return 3; }
  std::vector<float> reset(std::uint64_t seed) override {
    cell_ = static_cast<int>(seed % 4);
    steps_ = 0;
    return obs();
  }
  StepOutcome step(std::size_t a) override {
    StepOutcome out = walk(cell_, steps_, a, 7, 30);
    out.observation = obs();
    return out;
  }

 private:
  std::vector<float> obs() const {
    std::vector<float> v(8, 0.0f);
    v[static_cast<std::size_t>(cell_)] = 1.0f;
    return v;
  }
  int cell_ = 0;
  int steps_ = 0;
};

/// A line of cells 0 … 40 with the goal at 40 and the start in 0 … 2: only reaching the goal
/// pays, and 60 steps of random walk essentially never get there, so plain DQN never sees a
/// reward; the goal is in the observation, so hindsight can relabel. A state is [cell].
class GoalLine : public Environment, public GoalEnvironment {
 public:
  static constexpr int kGoal = 40;
  std::size_t observation_size() const override { return 3; }
  std::size_t action_count() const override { return 3; }
  std::vector<float> reset(std::uint64_t seed) override {
    cell_ = static_cast<int>(seed % 3);
    steps_ = 0;
    return obs(cell_, kGoal);
  }
  StepOutcome step(std::size_t a) override {
    StepOutcome out = walk(cell_, steps_, a, kGoal, 60);
    out.observation = obs(cell_, kGoal);
    return out;
  }
  std::vector<double> state() const override { return {static_cast<double>(cell_)}; }
  std::vector<double> achieved_goal(std::span<const double> s) const override { return {s[0]}; }
  bool reached(std::span<const double> s, std::span<const double> g) const override {
    return s[0] == g[0];
  }
  Relabelled relabel(std::span<const std::vector<double>> states, std::size_t t,
                     std::span<const double> g) const override {
    const auto cell = static_cast<int>(states[t][0]);
    const auto goal = static_cast<int>(g[0]);
    return {obs(cell, goal), cell == goal ? 1.0 : 0.0, cell == goal};
  }
  std::vector<float> observe_start(std::span<const std::vector<double>> states,
                                   std::span<const double> g) const override {
    return obs(static_cast<int>(states[0][0]), static_cast<int>(g[0]));
  }

 private:
  static std::vector<float> obs(int cell, int goal) {
    return {cell / 40.0f, goal / 40.0f, (goal - cell) / 40.0f};
  }
  int cell_ = 0;
  int steps_ = 0;
};

TrainConfig goal_line_config(int her_goals) {
  TrainConfig c;
  c.dqn.network = MlpShape{3, {32, 32}, 3};
  c.dqn.gamma = 0.95f;
  c.dqn.adam.learning_rate = 1e-3f;
  c.dqn.double_dqn = true;
  c.unit_episodes = 50;
  c.iterations_per_episode = 20;
  c.target_period_episodes = 4;
  c.test_episodes = 6;
  c.success_threshold = 1.0;
  c.batch = 32;
  c.replay_capacity = 50'000;
  c.epsilon_start = 1.0f;
  c.epsilon_end = 0.1f;
  c.epsilon_decay_episodes = 100;
  c.max_units = 8;
  c.her_goals = her_goals;
  return c;
}

TrainingEnvMaker goal_lines() {
  return [] { return TrainingEnv{std::make_unique<GoalLine>(), {}}; };
}

/// Corridors for the trainer, with `expert` as their demonstrator.
TrainingEnvMaker corridors(Demonstrator expert = {}) {
  return [expert] { return TrainingEnv{std::make_unique<Corridor>(), expert}; };
}

TrainConfig small() {
  TrainConfig c;
  c.dqn.network = MlpShape{8, {32}, 3};
  c.dqn.gamma = 0.9f;
  c.dqn.adam.learning_rate = 3e-3f;
  c.unit_episodes = 40;
  c.iterations_per_episode = 20;
  c.target_period_episodes = 4;
  c.test_episodes = 8;
  c.success_threshold = 1.0;
  c.batch = 32;
  c.replay_capacity = 5000;
  c.epsilon_decay_episodes = 40;
  c.max_units = 10;
  return c;
}

}  // namespace

TEST(Trainer, ReachesTheThresholdOnACorridor) {
  Trainer trainer(corridors(), small(), 1);
  const double before = trainer.evaluate(8, 500);
  const TrainResult r = trainer.run();
  EXPECT_TRUE(r.reached_threshold);
  EXPECT_EQ(r.units.back().success_rate, 1.0);
  EXPECT_LT(before, 1.0);  // the untrained greedy policy does not already solve it
  EXPECT_NEAR(r.units.front().epsilon, 0.1f, 1e-6);
}

TEST(Trainer, DemonstrationsAndNStepReturnsAlsoReachIt) {
  TrainConfig c = small();
  c.n_step = 3;
  c.demo_episodes = 5;
  c.pretrain_updates = 200;
  c.dqn.margin_weight = 1.0f;
  Demonstrator expert{{}, [] { return std::size_t{1}; }, {}};  // always right
  Trainer trainer(corridors(expert), c, 2);
  const TrainResult r = trainer.run();
  EXPECT_TRUE(r.reached_threshold);
  EXPECT_GT(r.demo_transitions, 0);
  EXPECT_EQ(r.best_success, 1.0);
}

TEST(Trainer, SameSeedSameTraining) {
  TrainConfig c = small();
  c.max_units = 1;
  const TrainResult ra = Trainer(corridors(), c, 9).run();
  const TrainResult rb = Trainer(corridors(), c, 9).run();
  ASSERT_EQ(ra.units.size(), rb.units.size());
  EXPECT_EQ(ra.units[0].mean_loss, rb.units[0].mean_loss);
  EXPECT_EQ(ra.units[0].env_steps, rb.units[0].env_steps);
}

// tsdtrain --threads N: the learner's products, the demonstrations and the measurements spread
// over N threads, and the networks come out the same bit for bit.
TEST(Trainer, AnyThreadCountGivesTheSameNetworks) {
  TrainConfig c = small();
  c.success_threshold = 1.0;
  c.max_units = 2;
  c.n_step = 3;
  c.demo_episodes = 6;
  c.pretrain_updates = 50;
  c.dqn.margin_weight = 1.0f;
  c.dqn.network = MlpShape{8, {300, 40}, 3};  // wide enough that the products are split
  c.batch = 512;
  c.test_episodes = 13;
  const Demonstrator expert{{}, [] { return std::size_t{1}; }, {}};
  const TrainResult one = Trainer(corridors(expert), c, 6, 1).run();
  for (int threads : {2, 3}) {
    const TrainResult many = Trainer(corridors(expert), c, 6, threads).run();
    ASSERT_EQ(many.units.size(), one.units.size());
    for (std::size_t u = 0; u < one.units.size(); ++u) {
      EXPECT_EQ(many.units[u].mean_loss, one.units[u].mean_loss) << threads;
      EXPECT_EQ(many.units[u].success_rate, one.units[u].success_rate) << threads;
    }
    EXPECT_EQ(many.demo_transitions, one.demo_transitions);
    for (std::size_t l = 0; l < one.best_params.weights.size(); ++l) {
      EXPECT_EQ(many.best_params.weights[l], one.best_params.weights[l]) << threads;
      EXPECT_EQ(many.best_params.biases[l], one.best_params.biases[l]) << threads;
    }
  }
}

TEST(Trainer, ResumingFromACheckpointChangesNothing) {
  // Three units straight, against two units, a checkpoint, and a fresh trainer going on from
  // it: the same networks bit for bit, the same counters and units.
  TrainConfig c = small();
  c.success_threshold = 1.0;  // never stop early
  c.max_units = 3;
  c.n_step = 3;
  c.demo_episodes = 3;
  c.dqn.margin_weight = 1.0f;
  c.weight_average = 0.01f;
  const Demonstrator expert{{}, [] { return std::size_t{1}; }, {}};
  const TrainResult straight = Trainer(corridors(expert), c, 4).run();

  std::string saved;
  {
    TrainConfig first = c;
    first.max_units = 2;
    Trainer t(corridors(expert), first, 4);
    t.run({}, [&saved](const Trainer& tr) { saved = tr.checkpoint(); });
  }
  Trainer resumed(corridors(expert), c, 4);
  resumed.restore(saved);
  const TrainResult r = resumed.run();
  ASSERT_EQ(r.units.size(), straight.units.size());
  for (std::size_t u = 0; u < r.units.size(); ++u) {
    EXPECT_EQ(r.units[u].mean_loss, straight.units[u].mean_loss) << u;
    EXPECT_EQ(r.units[u].env_steps, straight.units[u].env_steps) << u;
    EXPECT_EQ(r.units[u].updates, straight.units[u].updates) << u;
    EXPECT_EQ(r.units[u].epsilon, straight.units[u].epsilon) << u;
  }
  for (std::size_t l = 0; l < r.best_params.weights.size(); ++l) {
    EXPECT_EQ(r.best_params.weights[l], straight.best_params.weights[l]);
  }

  // Not a checkpoint, a truncated one, or another seed's: refused.
  Trainer other(corridors(expert), c, 4);
  EXPECT_THROW(other.restore("garbage"), tsd::Error);
  EXPECT_THROW(other.restore(saved.substr(0, saved.size() / 2)), tsd::Error);
  Trainer wrong_seed(corridors(expert), c, 5);
  EXPECT_THROW(wrong_seed.restore(saved), tsd::Error);
}

// Hindsight replay earns a skill whose reward plain DQN never sees: on the 40-cell line, DQN
// with the same budget stays at 0 while with four hindsight goals per episode it learns to walk
// to any goal, the far one included.
TEST(Trainer, HindsightReplayReachesAGoalPlainDqnNeverSees) {
  const TrainResult plain = Trainer(goal_lines(), goal_line_config(0), 3).run();
  EXPECT_EQ(plain.best_success, 0.0);
  const TrainResult her = Trainer(goal_lines(), goal_line_config(4), 3).run();
  EXPECT_TRUE(her.reached_threshold) << "best " << her.best_success;
}

TEST(Trainer, HindsightNeedsAGoalEnvironment) {
  TrainConfig c = small();
  c.her_goals = 2;
  EXPECT_THROW(Trainer(corridors(), c, 1), Error);
}

// A warm start: a trainer started from another's trained network measures what that network
// does before it learns anything (its first unit's episodes then train it on); a network of
// other layers is refused.
TEST(Trainer, AWarmStartBeginsFromTheGivenNetwork) {
  TrainConfig c = small();
  const TrainResult trained = Trainer(corridors(), c, 1).run();
  ASSERT_TRUE(trained.reached_threshold);
  Trainer fresh(corridors(), c, 5);
  const double untrained = fresh.evaluate(8, 500);
  Trainer warm(corridors(), c, 5);
  warm.start_from(trained.best_params);
  EXPECT_EQ(warm.evaluate(8, 500), 1.0);
  EXPECT_LT(untrained, 1.0);
  TrainConfig other = c;
  other.dqn.network = MlpShape{8, {16}, 3};
  Trainer narrow(corridors(), other, 5);
  EXPECT_THROW(narrow.start_from(trained.best_params), tsd::Error);
  // Training goes on from it: the threshold is met in the first unit.
  c.epsilon_start = c.epsilon_end;
  Trainer on(corridors(), c, 5);
  on.start_from(trained.best_params);
  const TrainResult r = on.run();
  EXPECT_EQ(r.units.size(), 1u);
  EXPECT_TRUE(r.reached_threshold);
}
