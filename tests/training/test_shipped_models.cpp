// The shipped models (models/sle6, sle8, sle12) still push: each is re-evaluated on a few seeded
// episodes of its SLE, so a change to the simulator, the observation or the model format that
// breaks them is caught. Their full evaluation is in their model.json and docs/results.md.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tsd/sim/push_env.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/training/sle_training.hpp"

using namespace tsd;

namespace {

class ShippedModel : public ::testing::TestWithParam<int> {};

TEST_P(ShippedModel, PushesInItsSle) {
  const int side = GetParam();
  const std::string dir = std::string(TSD_MODELS_DIR) + "/sle" + std::to_string(side);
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

INSTANTIATE_TEST_SUITE_P(Models, ShippedModel, ::testing::Values(6, 8, 12),
                         [](const auto& info) { return "sle" + std::to_string(info.param); });

}  // namespace
