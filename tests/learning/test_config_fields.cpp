// The training fields' one table: every field can be set by its recorded name, and a wrong
// name or value is refused naming it.

#include <gtest/gtest.h>

#include "tsd/core/error.hpp"
#include "tsd/learning/config_fields.hpp"
#include "tsd/learning/presets.hpp"

using namespace tsd;
using namespace tsd::learning;

TEST(ConfigFields, SetsEachKindOfField) {
  TrainConfig c = rl_preset();
  set_field(c, "her_goals=0");
  set_field(c, "adam.learning_rate", "2.5e-4");
  set_field(c, "double_dqn", "false");
  set_field(c, "batch=128");
  set_field(c, "network.hidden=64,32");
  set_field(c, "success_threshold=0.9");
  EXPECT_EQ(c.her_goals, 0);
  EXPECT_EQ(c.dqn.adam.learning_rate, 2.5e-4f);
  EXPECT_FALSE(c.dqn.double_dqn);
  EXPECT_EQ(c.batch, 128u);
  EXPECT_EQ(c.dqn.network.hidden, (std::vector<int>{64, 32}));
  EXPECT_EQ(c.success_threshold, 0.9);
}

TEST(ConfigFields, EveryRecordedNameCanBeSetButTheEnvironmentsSizes) {
  const TrainConfig preset = fast_preset();
  int fields = 0;
  for_each_field(preset, [&](const char* name, const auto&) {
    ++fields;
    TrainConfig c = preset;
    const std::string n = name;
    if (n == "network.inputs" || n == "network.outputs") {
      EXPECT_THROW(set_field(c, n, "4"), Error) << n;
    } else if (n == "network.hidden") {
      EXPECT_NO_THROW(set_field(c, n, "16"));
    } else if (n == "double_dqn" || n == "huber") {
      EXPECT_NO_THROW(set_field(c, n, "true"));
    } else {
      EXPECT_NO_THROW(set_field(c, n, "1")) << n;
    }
  });
  EXPECT_GE(fields, 30);
}

TEST(ConfigFields, RefusesUnknownNamesAndBadValues) {
  TrainConfig c = fast_preset();
  auto message = [&](const std::string& assignment) {
    try {
      set_field(c, assignment);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage) << assignment;
      return std::string(e.subject()) + ": " + e.what();
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("no_such=1").find("no training field 'no_such'"), std::string::npos);
  EXPECT_NE(message("batch=12x").find("must be an integer"), std::string::npos);
  EXPECT_NE(message("gamma=nan").find("must be a finite number"), std::string::npos);
  EXPECT_NE(message("huber=yes").find("must be true or false"), std::string::npos);
  EXPECT_NE(message("batch").find("must be NAME=VALUE"), std::string::npos);
  EXPECT_NE(message("network.hidden=64,").find("must be an integer"), std::string::npos);
}
