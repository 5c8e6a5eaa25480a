// The shipped models (models/sle6, sle8 and sle12, learned by reinforcement alone, and
// sle6-imitate, learned by imitating the scripted pusher) still push: each is re-evaluated on
// a few seeded episodes of its SLE, so a change to the simulator, the observation or the model
// format that breaks them is caught. Their full evaluation is in their model.json and
// docs/results.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tsd/sim/push_env.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/training/sle_training.hpp"

using namespace tsd;

namespace {

struct Shipped {
  const char* name;  ///< the directory in models/
  int side;          ///< m
};
void PrintTo(const Shipped& s, std::ostream* os) {
  *os << s.name;
}

class ShippedModel : public ::testing::TestWithParam<Shipped> {};

TEST_P(ShippedModel, PushesInItsSle) {
  const int side = GetParam().side;
  const std::string dir = std::string(TSD_MODELS_DIR) + "/" + GetParam().name;
  ASSERT_EQ(training::model_sle(dir), side);
  // model.json records how it was made.
  std::ifstream meta(dir + "/model.json");
  const nlohmann::json j = nlohmann::json::parse(meta);
  EXPECT_NE(j.at("command").get<std::string>().find("tsdtrain --sle " + std::to_string(side)),
            std::string::npos);
  EXPECT_GE(j.at("evaluation").at("success_rate").get<double>(), 0.9);

  auto env = sim::PushEnv::sle(side, sim::EnvConfig{});
  const sim::RolloutSummary s = sim::run_episodes(*env, training::model_policy(dir), 20, 99, false);
  EXPECT_GE(s.successes, 18u) << dir;
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModel,
                         ::testing::Values(Shipped{"sle6", 6}, Shipped{"sle8", 8},
                                           Shipped{"sle12", 12}),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// The shipped models were trained with no teacher of any kind, and act greedily.
TEST(ShippedModel, TheyLearnedAlone) {
  for (const char* name : {"sle6", "sle8", "sle12"}) {
    std::ifstream meta(std::string(TSD_MODELS_DIR) + "/" + name + "/model.json");
    const nlohmann::json j = nlohmann::json::parse(meta);
    EXPECT_EQ(j.at("preset"), "rl") << name;
    EXPECT_EQ(j.at("act_epsilon").get<double>(), 0.0) << name;
    EXPECT_EQ(j.at("training").at("demo_transitions").get<long>(), 0) << name;
    EXPECT_EQ(j.at("training").at("takeovers").get<long>(), 0) << name;
    EXPECT_EQ(j.at("config").at("demo_episodes").get<int>(), 0) << name;
    EXPECT_EQ(j.at("config").at("pretrain_updates").get<int>(), 0) << name;
    // Their weights carry the checksum load_model checks (sha256sum's digest).
    EXPECT_EQ(j.at("weights_sha256").get<std::string>().size(), 64u) << name;
  }
}

// models/sle6-imitate: a network that imitates the scripted pusher (--preset imitate), for
// routes through doors. model.json says so; re-run in its SLE with its goal headings (half of
// the goals headed, reached only lined up), it still pushes.
TEST(ShippedModel, TheImitationModelSaysWhatItLearnedFromAndStillPushes) {
  const std::string dir = std::string(TSD_MODELS_DIR) + "/sle6-imitate";
  std::ifstream meta(dir + "/model.json");
  const nlohmann::json j = nlohmann::json::parse(meta);
  EXPECT_EQ(j.at("preset"), "imitate");
  EXPECT_TRUE(j.at("config").at("dagger").get<bool>());
  EXPECT_EQ(j.at("act_epsilon").get<double>(), 0.0);
  EXPECT_GT(j.at("training").at("demo_transitions").get<long>(), 0);
  EXPECT_TRUE(j.at("observe_axis_always").get<bool>());
  EXPECT_EQ(j.at("weights_sha256").get<std::string>().size(), 64u);
  EXPECT_NE(j.at("command").get<std::string>().find("tsdtrain --sle 6 --preset imitate"),
            std::string::npos);
  const training::GoalHeadings headed = training::model_goal_headings(dir);
  EXPECT_EQ(headed.fraction, 0.5);
  EXPECT_TRUE(headed.axis_always);
  sim::EnvConfig config;
  headed.apply(config, headed.fraction);
  auto env = sim::PushEnv::sle(6, config);
  const sim::RolloutSummary s = sim::run_episodes(*env, training::model_policy(dir), 20, 99, false);
  EXPECT_GE(s.successes, 16u);
}

}  // namespace
