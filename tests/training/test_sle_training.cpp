// A short seeded training run in a small SLE measurably improves the greedy success rate, and
// the same seed gives the same run; a model of goal headings records them.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/learning/presets.hpp"
#include "tsd/modelio/model_dir.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/training/courses.hpp"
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

// Training courses: as many as asked, the same for a spec, each route starting at its
// corridor's start with legs of at most L_max, every point inside the corridor; a bad spec is
// refused naming the field.
TEST(Courses, ASpecGivesItsCourses) {
  training::CourseSpec spec;
  spec.count = 20;
  spec.seed = 3;
  const std::vector<sim::Course> a = training::make_courses(spec);
  const std::vector<sim::Course> b = training::make_courses(spec);
  ASSERT_EQ(a.size(), 20u);
  ASSERT_EQ(b.size(), 20u);
  int turns = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].route.size(), b[i].route.size());
    for (std::size_t k = 0; k < a[i].route.size(); ++k) {
      EXPECT_EQ(a[i].route[k].x, b[i].route[k].x);
      EXPECT_EQ(a[i].route[k].y, b[i].route[k].y);
    }
    ASSERT_GE(a[i].route.size(), 2u);
    ASSERT_FALSE(a[i].walls.empty());
    for (std::size_t k = 1; k < a[i].route.size(); ++k) {
      EXPECT_LE(distance(a[i].route[k - 1], a[i].route[k]), spec.lmax_m + 1e-9);
      if (k + 1 < a[i].route.size()) {
        const Vec2 u = a[i].route[k] - a[i].route[k - 1];
        const Vec2 v = a[i].route[k + 1] - a[i].route[k];
        if (std::abs(std::atan2(cross(u, v), dot(u, v))) > 0.5) ++turns;
      }
    }
  }
  EXPECT_GT(turns, 20) << "random corridors turn";
  spec.seed = 4;
  EXPECT_NE(training::make_courses(spec).front().route.size() * 1000 +
                training::make_courses(spec)[1].route.size(),
            a.front().route.size() * 1000 + a[1].route.size());
  spec.min_width_m = 0;
  try {
    training::make_courses(spec);
    ADD_FAILURE() << "a corridor of no width";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "course width");
  }
}

// A pushing environment with courses is what a course run trains in: the pallet of a course
// episode starts inside that course's corridor.
TEST(Courses, CourseEpisodesStartInTheirCorridor) {
  training::CourseSpec spec;
  spec.count = 10;
  const auto courses =
      std::make_shared<const std::vector<sim::Course>>(training::make_courses(spec));
  sim::EnvConfig c;
  c.goal_chain = 3;
  c.course_fraction = 1.0;
  auto env = sim::PushEnv::sle(12, c);
  env->set_courses(courses);
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    env->reset(seed);
    ASSERT_TRUE(env->on_course());
    bool found = false;
    for (const sim::Course& course : *courses) {
      for (Vec2 p : course.route)
        found = found || distance(p, env->world().pallet().p) < 1e-5;  // Box2D: float
    }
    EXPECT_TRUE(found) << seed;
    EXPECT_GE(env->world().pallet_wall_gap(0.5), c.course_pallet_wall_gap_m - 1e-9) << seed;
  }
}

// checkpoint.json's numbers are range-checked before any cast (`get<int>()` of 1e30 was
// undefined behaviour); a good record parses.
TEST(Checkpoint, RecordNumbersAreRangeChecked) {
  const std::string good =
      R"({"sle_m": 6, "preset": "rl", "seed": 18446744073709551615, "command": "tsdtrain",
          "final_eval_episodes": 100, "max_units": 3, "goal_chain": 2})";
  const training::CheckpointRecord r = training::parse_checkpoint_record(good, "c.json");
  EXPECT_EQ(r.request.seed, 18446744073709551615ULL);
  EXPECT_EQ(r.request.max_units, 3);
  EXPECT_EQ(r.request.goal_chain, 2);
  EXPECT_FALSE(r.task.has_value());
  EXPECT_FALSE(r.request.axis_always);
  // A heading model's record with the axis always shown reads back so.
  const std::string headed =
      R"({"sle_m": 6, "preset": "rl", "seed": 1, "command": "tsdtrain", "final_eval_episodes": 1,
          "max_units": 1, "goal_heading": 0.5, "goal_heading_spread_rad": 0,
          "observe_axis_always": true})";
  EXPECT_TRUE(training::parse_checkpoint_record(headed, "c.json").request.axis_always);
  const std::pair<std::string, std::string> bad[] = {
      {R"("final_eval_episodes": 1e30)", "final_eval_episodes must be an integer"},
      {R"("max_units": -1)", "max_units must be an integer"},
      {R"("max_units": 2.5)", "max_units must be an integer"},
      {R"("goal_chain": 0)", "goal_chain must be an integer"},
      // 2^64 is above the largest uint64 though double(UINT64_MAX) rounds to it.
      {R"("seed": 18446744073709551616.0)", "seed must be an integer"},
      {R"("seed": -1)", "seed must be an integer"},
      // What a run would refuse as a flag is corrupt data in a checkpoint (exit 65, not 64).
      {R"("preset": "turbo")", "corrupt: "},
      {R"("goal_chain": 2, "courses": {"count": 3, "fraction": 0.5, "min_legs": 0, "max_legs": 0,
          "min_width_m": 2, "max_width_m": 3, "lmax_m": 2, "turn_room_m": 0})",
       "corrupt: course legs"},
      {R"("goal_chain": 2, "goal_heading": 1.5, "goal_heading_spread_rad": 0.5)",
       "corrupt: goal_heading"},
      // The axis always shown needs goal headings; imitation keeps no checkpoint.
      {R"("goal_chain": 2, "observe_axis_always": true)", "without goal_heading"},
      {R"("goal_chain": 2, "goal_heading": 0.5, "goal_heading_spread_rad": 0.5,
          "observe_axis_always": "yes")",
       "corrupt: "},
      {R"("preset": "imitate")", "keeps no checkpoint"},
  };
  for (const auto& [field, message] : bad) {
    std::string text = good;
    const std::string key = field.substr(0, field.find(':'));
    const auto at = text.find(key);
    text.replace(at, text.find_first_of(",}", at) - at, field);
    try {
      training::parse_checkpoint_record(text, "c.json");
      ADD_FAILURE() << "accepted " << field;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidData) << field;
      EXPECT_EQ(e.subject(), "c.json") << field;
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// A model of goal headings (tsdtrain --goal-heading): its network reads 11 values per frame,
// model.json records the headings it trained on, and it loads as a policy that reads them.
TEST(SleTraining, AModelOfGoalHeadingsRecordsThemAndLoads) {
  const std::string dir = ::testing::TempDir() + "/tsd_heading_model";
  std::filesystem::remove_all(dir);
  training::SleTrainingRequest req;
  req.sle_m = 4;
  req.preset = "rl";
  req.seed = 3;
  req.out_dir = dir;
  req.final_eval_episodes = 3;
  req.goal_heading = 0.5;
  req.goal_heading_spread_rad = 0.5;
  req.overrides = {"unit_episodes=3", "test_episodes=3", "iterations_per_episode=2",
                   "max_units=1",     "min_units=1",     "batch=16"};
  const training::SleTrainingOutcome out = training::train_in_sle(req);
  EXPECT_EQ(out.result.units.size(), 1u);
  const modelio::LoadedModel m = modelio::load_model(dir);
  EXPECT_EQ(m.net.shape().inputs, 33);
  const training::GoalHeadings h = training::model_goal_headings(dir);
  EXPECT_EQ(h.fraction, 0.5);
  EXPECT_EQ(h.spread_rad, 0.5);
  EXPECT_EQ(h.eps_rad, sim::MdpConfig{}.eps_heading_rad);
  sim::EnvConfig given;
  h.apply(given, 0.0);  // as transport gives it: observed, none drawn
  EXPECT_TRUE(given.mdp.observe_heading);
  EXPECT_EQ(given.goal_heading_fraction, 0.0);
  const std::string meta = read_file(dir + "/model.json");
  EXPECT_NE(meta.find("\"eps_heading_rad\""), std::string::npos);
  EXPECT_NE(meta.find("goal heading"), std::string::npos);  // the observation's description
  // It acts on the observation with headings; the paper's models record none.
  sim::EnvConfig c;
  c.mdp.observe_heading = true;
  auto env = sim::PushEnv::sle(4, c);
  const std::vector<float> obs = env->reset(1);
  const sim::Policy policy = training::model_policy(dir)(0, 1);
  EXPECT_LT(policy(*env, obs), sim::kActionCount);
  EXPECT_EQ(training::model_goal_headings(TSD_MODELS_DIR "/sle6").fraction, 0.0);
  // A model.json whose headings are out of range or mistyped is refused as invalid data.
  for (const char* bad :
       {R"("goal_heading": 1.5)", R"("goal_heading": "half")", R"("eps_heading_rad": 0)",
        R"("eps_heading_rad": 0.15, "observe_axis_always": "yes")"}) {
    std::string edited = meta;
    const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
    const auto at = edited.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    edited.replace(at, edited.find_first_of(",\n}", at) - at, bad);
    write_file_atomic(dir + "/model.json", edited);
    try {
      (void)training::model_goal_headings(dir);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidData) << bad;
    }
  }
  std::filesystem::remove_all(dir);
}
