// DAgger (learning/imitation.hpp) on a small deterministic environment: a line of cells whose
// goal is in its middle, so the expert's action depends on the state (left of the goal go right,
// right of it go left). The network must learn that mapping from the labels alone (no reward is
// read), the same for any thread count, and needs an expert to learn from.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "tsd/core/error.hpp"
#include "tsd/learning/imitation.hpp"

using namespace tsd;
using namespace tsd::learning;

namespace {

/// Cells 0 … 16, the goal at 8, the start at a seeded cell; actions left, right, stay; success on
/// stepping onto (or staying at) the goal; 40 steps. The observation is the cell, one-hot.
class Valley : public Environment {
 public:
  static constexpr int kCells = 17;
  static constexpr int kGoal = 8;
  std::size_t observation_size() const override { return kCells; }
  std::size_t action_count() const override { return 3; }
  std::vector<float> reset(std::uint64_t seed) override {
    cell_ = static_cast<int>(seed % kCells);
    steps_ = 0;
    return obs();
  }
  StepOutcome step(std::size_t a) override {
    cell_ = std::clamp(cell_ + (a == 0 ? -1 : a == 1 ? 1 : 0), 0, kCells - 1);
    ++steps_;
    StepOutcome out;
    out.observation = obs();
    if (cell_ == kGoal) {
      out.terminated = true;
      out.ending = Ending::kSuccess;
    } else if (steps_ >= 40) {
      out.truncated = true;
      out.ending = Ending::kStepLimit;
    }
    return out;
  }
  int cell() const { return cell_; }

 private:
  std::vector<float> obs() const {
    std::vector<float> v(kCells, 0.0f);
    v[static_cast<std::size_t>(cell_)] = 1.0f;
    return v;
  }
  int cell_ = 0;
  int steps_ = 0;
};

/// Valleys, each with an expert that walks to the goal (or, when `expert` is false, none).
TrainingEnvMaker valleys(bool expert = true) {
  return [expert] {
    auto env = std::make_unique<Valley>();
    const Valley* v = env.get();
    Demonstrator d;
    if (expert) {
      d.reset = [] {};
      d.act = [v] {
        return std::size_t{v->cell() < Valley::kGoal ? 1u : v->cell() > Valley::kGoal ? 0u : 2u};
      };
    }
    return TrainingEnv{std::move(env), d};
  };
}

TrainConfig small() {
  TrainConfig c;
  c.dagger = true;
  c.dagger_beta = 0.5f;
  c.dqn.network = MlpShape{Valley::kCells, {32}, 3};
  c.dqn.adam.learning_rate = 3e-3f;
  c.unit_episodes = 10;
  c.iterations_per_episode = 10;
  c.test_episodes = 17;
  c.success_threshold = 1.0;
  c.batch = 32;
  c.replay_capacity = 5000;
  c.max_units = 10;
  return c;
}

}  // namespace

TEST(Imitation, LearnsAnExpertWhoseActionDependsOnTheState) {
  TrainConfig c = small();
  c.min_units = 3;
  const TrainResult r = imitate(valleys(), c, 1);
  EXPECT_TRUE(r.reached_threshold);
  EXPECT_EQ(r.best_success, 1.0);
  EXPECT_GT(r.demo_transitions, 0);
  // Round 1's β is 1 (the expert alone), then 0.5, 0.25.
  ASSERT_GE(r.units.size(), 3u);
  EXPECT_FLOAT_EQ(r.units[0].epsilon, 1.0f);
  EXPECT_FLOAT_EQ(r.units[1].epsilon, 0.5f);
  EXPECT_FLOAT_EQ(r.units[2].epsilon, 0.25f);
}

TEST(Imitation, AFullMemoryKeepsTheNewestLabelsAndStillLearns) {
  // 40 labels kept of the ~450 gathered in ten rounds: the memory wraps many times over.
  TrainConfig c = small();
  c.replay_capacity = 40;
  c.dagger_beta = 1.0f;
  c.min_units = 10;
  const TrainResult a = imitate(valleys(), c, 2);
  const TrainResult b = imitate(valleys(), c, 2, 2);
  EXPECT_GT(a.demo_transitions, 300);
  EXPECT_TRUE(a.reached_threshold);
  ASSERT_EQ(a.units.size(), b.units.size());
  for (std::size_t u = 0; u < a.units.size(); ++u) {
    EXPECT_EQ(a.units[u].mean_loss, b.units[u].mean_loss);
  }
}

TEST(Imitation, AnExpertActionOutsideTheEnvironmentsIsRefused) {
  const TrainingEnvMaker bad = [] {
    return TrainingEnv{std::make_unique<Valley>(),
                       Demonstrator{{}, [] { return std::size_t{3}; }, {}}};
  };
  try {
    imitate(bad, small(), 1);
    FAIL() << "action 3 of 3 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_NE(std::string(e.what()).find("action 3"), std::string::npos) << e.what();
  }
  TrainConfig wrong = small();
  wrong.dqn.network.outputs = 4;
  EXPECT_THROW(imitate(valleys(), wrong, 1), Error);
}

TEST(Imitation, AFewLabelsAreNotEnough) {
  // One round of one episode's labels cannot teach every cell: the measurement says so.
  TrainConfig c = small();
  c.unit_episodes = 1;
  c.iterations_per_episode = 1;
  c.max_units = 1;
  const TrainResult r = imitate(valleys(), c, 1);
  EXPECT_FALSE(r.reached_threshold);
  EXPECT_LT(r.best_success, 1.0);
}

TEST(Imitation, RandomStepsAreStillLabelledWithTheExpertsAction) {
  // Every step random (dagger_noise 1): the walk never follows the expert, yet every state it
  // visits carries the expert's action, so the network learns the expert all the same.
  TrainConfig c = small();
  c.dagger_beta = 1.0f;
  c.dagger_noise = 1.0f;
  const TrainResult r = imitate(valleys(), c, 1);
  EXPECT_TRUE(r.reached_threshold);
  EXPECT_LT(r.expert_success, 1.0);  // the random walks of round 1 often miss the goal
  EXPECT_EQ(imitate(valleys(), small(), 1).expert_success, 1.0);  // the expert never does
  c.dagger_noise = 1.5f;
  EXPECT_THROW(imitate(valleys(), c, 1), Error);
}

TEST(Imitation, AnyThreadCountGivesTheSameNetwork) {
  TrainConfig c = small();
  c.max_units = 2;
  c.min_units = 2;                                         // both rounds run
  c.dqn.network = MlpShape{Valley::kCells, {300, 40}, 3};  // wide enough to split the products
  c.batch = 512;
  const TrainResult one = imitate(valleys(), c, 4, 1);
  const TrainResult two = imitate(valleys(), c, 4, 2);
  ASSERT_EQ(one.units.size(), 2u);
  ASSERT_EQ(two.units.size(), 2u);
  for (std::size_t u = 0; u < 2; ++u) {
    EXPECT_EQ(two.units[u].mean_loss, one.units[u].mean_loss);
    EXPECT_EQ(two.units[u].success_rate, one.units[u].success_rate);
    EXPECT_EQ(two.units[u].env_steps, one.units[u].env_steps);
  }
  for (std::size_t l = 0; l < one.best_params.weights.size(); ++l) {
    EXPECT_EQ(two.best_params.weights[l], one.best_params.weights[l]);
    EXPECT_EQ(two.best_params.biases[l], one.best_params.biases[l]);
  }
}

TEST(Imitation, NeedsAnExpert) {
  try {
    imitate(valleys(false), small(), 1);
    FAIL() << "no expert, yet it trained";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_NE(std::string(e.what()).find("expert"), std::string::npos) << e.what();
  }
}

TEST(Imitation, BetaMustBeAChance) {
  TrainConfig c = small();
  c.dagger_beta = 1.5f;
  try {
    imitate(valleys(), c, 1);
    FAIL() << "β 1.5 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_EQ(e.subject(), "dagger_beta");
  }
}

TEST(Imitation, WithoutFailuresOnlyTheLabelsOfSuccessesAreKept) {
  // Random walks (dagger_noise 1) that reach the goal in some episodes only: kept all, every
  // label counts; kept only of successes, fewer do, and the rest still teach the expert.
  TrainConfig c = small();
  c.dagger_beta = 1.0f;
  c.dagger_noise = 1.0f;
  c.max_units = 1;
  const TrainResult all = imitate(valleys(), c, 1);
  c.dagger_keep_failures = false;
  const TrainResult kept = imitate(valleys(), c, 1);
  EXPECT_LT(all.expert_success, 1.0);
  EXPECT_GT(kept.demo_transitions, 0);
  EXPECT_LT(kept.demo_transitions, all.demo_transitions);
  EXPECT_EQ(kept.units[0].env_steps, all.units[0].env_steps);  // every step still counted
  // An expert that never succeeds leaves nothing to learn from, and no update is made.
  c.dagger_noise = 0.0f;
  const TrainingEnvMaker lost = [] {
    Demonstrator d{{}, [] { return std::size_t{2}; }, {}};  // stays: never at the goal
    return TrainingEnv{std::make_unique<Valley>(), d};
  };
  const TrainResult none = imitate(lost, c, 3);
  EXPECT_EQ(none.demo_transitions, 0);
  EXPECT_EQ(none.units[0].updates, 0);
}
