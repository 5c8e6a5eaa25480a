// World files (--world): every field read and written through one table, typos and bad values
// refused with the field's name, and the shipped default file equal to the built-in defaults.

#include <gtest/gtest.h>

#include <string>

#include "tsd/core/error.hpp"
#include "tsd/sim/world_file.hpp"

using namespace tsd;
using namespace tsd::sim;

namespace {

/// The message and kind of the error `text` is refused with.
std::pair<ErrorKind, std::string> refusal(const std::string& text) {
  try {
    world_from_json(text, "w.json");
  } catch (const Error& e) {
    return {e.kind(), e.what()};
  }
  ADD_FAILURE() << "accepted: " << text;
  return {ErrorKind::kUsage, ""};
}

}  // namespace

TEST(WorldFile, WritesAndReadsBackEveryField) {
  SimConfig c;
  c.pallet_mass_kg = 30.0;
  c.pallet_ground_friction = 0.5;
  c.robot_length_m = 0.4;
  c.substeps = 20;
  c.gravity_mps2 = 9.8;
  c.pallet_friction_grid = 3;
  const SimConfig back = world_from_json(world_json(c), "x");
  EXPECT_TRUE(world_differences(c, back).empty());
  EXPECT_EQ(back.pallet_mass_kg, 30.0);
  EXPECT_EQ(back.substeps, 20);
  EXPECT_EQ(back.pallet_friction_grid, 3);
}

TEST(WorldFile, OmittedFieldsKeepTheirDefaults) {
  const SimConfig c = world_from_json(R"({"object": {"mass_kg": 40}})", "x");
  EXPECT_EQ(c.pallet_mass_kg, 40.0);
  const SimConfig defaults;
  EXPECT_EQ(world_differences(defaults, c),
            (std::vector<std::string>{"object.mass_kg 15.0 → 40.0"}));
  EXPECT_TRUE(world_differences(defaults, world_from_json("{}", "x")).empty());
}

TEST(WorldFile, RefusesTyposWrongTypesAndBadValues) {
  for (const auto& [text, says] : std::vector<std::pair<std::string, std::string>>{
           {R"({"object": {"mass": 40}})", "unknown field 'object.mass'"},
           {R"({"pallet": {"mass_kg": 40}})", "unknown field 'pallet'"},
           {R"({"object": {"mass_kg": "heavy"}})", "'object.mass_kg' must be a number"},
           {R"({"time": {"substeps": 2.5}})", "'time.substeps' must be an integer"},
           {R"({"object": 3})", "'object' must be an object"},
           {R"({"object": {"mass_kg": -1}})", "pallet_mass_kg"},
           {R"({"contacts": {"restitution": 2}})", "restitution"},
           {"[1, 2]", "not a JSON object"},
           {"{\"robot\": ", "not JSON"}}) {
    const auto [kind, message] = refusal(text);
    EXPECT_EQ(kind, ErrorKind::kInvalidData) << text;
    EXPECT_NE(message.find(says), std::string::npos) << text << " → " << message;
  }
}

TEST(WorldFile, TheShippedDefaultWorldIsTheBuiltInOne) {
  const SimConfig shipped =
      read_world_file(std::string(TSD_WORLDS_DIR) + "/turtlebot3_waffle_pallet.json");
  EXPECT_TRUE(world_differences(SimConfig{}, shipped).empty());
  EXPECT_THROW(read_world_file(std::string(TSD_WORLDS_DIR) + "/none.json"), Error);
}

// A world tsdtrain recorded before object.friction_grid existed was trained on the friction
// joint, the default then: read so, it is not taken for today's grid (and no warning is lost).
TEST(WorldFile, ARecordWithoutTheFrictionGridWasTrainedOnTheJoint) {
  const std::string old = R"({"object": {"mass_kg": 15.0}})";
  EXPECT_EQ(world_from_json(old, "x").pallet_friction_grid, 3);
  EXPECT_EQ(recorded_world_from_json(old, "x").pallet_friction_grid, 1);
  EXPECT_EQ(
      recorded_world_from_json(R"({"object": {"friction_grid": 2}})", "x").pallet_friction_grid, 2);
  EXPECT_EQ(
      read_world_file(std::string(TSD_WORLDS_DIR) + "/friction_joint.json").pallet_friction_grid,
      1);
}
