#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <memory>
#include <vector>

#include "temp_dir.hpp"
#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/json_int.hpp"
#include "tsd/core/sha256.hpp"
#include "tsd/modelio/model_dir.hpp"

using namespace tsd;
using namespace tsd::modelio;

namespace {

/// A model directory to write, inside a fresh folder of the test's own (removed at the end).
std::string temp_dir(const std::string& name) {
  static std::vector<std::unique_ptr<test::TempDir>> dirs;
  dirs.push_back(std::make_unique<test::TempDir>("modelio_" + name));
  return dirs.back()->file("model");
}

ModelInfo info_of(const learning::Mlp& net) {
  ModelInfo i;
  i.shape = net.shape();
  i.sle_m = 6;
  i.command = "tsdtrain --sle 6 --out x";
  i.seed = 3;
  i.commit = "abc";
  i.act_epsilon = 0.03;
  i.extra_json = R"({"evaluation":{"success_rate":1.0}})";
  return i;
}

/// Removes model.json's checksum, as in models made before it: the checks of the weights' own
/// structure are reached (with it, any change to the file is refused by the checksum first).
void drop_checksum(const std::string& dir) {
  std::string meta = read_file(dir + "/model.json");
  const std::size_t at = meta.find("  \"weights_sha256\"");
  ASSERT_NE(at, std::string::npos);
  meta.erase(at, meta.find('\n', at) + 1 - at);
  write_file_atomic(dir + "/model.json", meta);
}

ErrorKind load_error(const std::string& dir) {
  try {
    load_model(dir);
  } catch (const Error& e) {
    return e.kind();
  }
  return ErrorKind::kInternal;
}

}  // namespace

TEST(ModelDir, SaveThenLoadIsBitIdentical) {
  const learning::Mlp net(learning::MlpShape{18, {16, 12}, 8}, 5);
  const std::string dir = temp_dir("roundtrip");
  save_model(dir, net, info_of(net));
  const LoadedModel m = load_model(dir);
  for (std::size_t l = 0; l < net.params().weights.size(); ++l) {
    EXPECT_EQ(m.net.params().weights[l], net.params().weights[l]);
    EXPECT_EQ(m.net.params().biases[l], net.params().biases[l]);
  }
  EXPECT_EQ(m.info.sle_m, 6);
  EXPECT_EQ(m.info.seed, 3u);
  EXPECT_EQ(m.info.act_epsilon, 0.03);
  EXPECT_NE(m.info.extra_json.find("success_rate"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ModelDir, RefusesTruncatedCorruptAndMismatchedModels) {
  const learning::Mlp net(learning::MlpShape{18, {16}, 8}, 5);
  const std::string dir = temp_dir("bad");
  save_model(dir, net, info_of(net));
  drop_checksum(dir);
  const std::string w = dir + "/weights.safetensors";
  const std::string good = read_file(w);

  write_file_atomic(w, good.substr(0, good.size() - 10));  // truncated data
  EXPECT_EQ(load_error(dir), ErrorKind::kInvalidData);
  write_file_atomic(w, good.substr(0, 5));  // truncated header length
  EXPECT_EQ(load_error(dir), ErrorKind::kInvalidData);
  std::string garbled = good;
  garbled[8] = '#';  // the header's opening brace: not JSON any more
  write_file_atomic(w, garbled);
  EXPECT_EQ(load_error(dir), ErrorKind::kInvalidData);

  // Another layout: weights of a 16-wide network under a model.json that says 32.
  write_file_atomic(w, good);
  std::string meta = read_file(dir + "/model.json");
  meta.replace(meta.find("16"), 2, "32");
  write_file_atomic(dir + "/model.json", meta);
  EXPECT_EQ(load_error(dir), ErrorKind::kInvalidData);
  meta.replace(meta.find("32"), 2, "16");
  const std::string eps = "\"act_epsilon\": 0.03";
  ASSERT_NE(meta.find(eps), std::string::npos) << meta;
  meta.replace(meta.find(eps), eps.size(), "\"act_epsilon\": 1.5");  // not a probability
  write_file_atomic(dir + "/model.json", meta);
  EXPECT_EQ(load_error(dir), ErrorKind::kInvalidData);
  write_file_atomic(dir + "/model.json", "{not json");
  EXPECT_EQ(load_error(dir), ErrorKind::kInvalidData);
  std::filesystem::remove(dir + "/model.json");
  EXPECT_EQ(load_error(dir), ErrorKind::kNoInput);
  EXPECT_EQ(load_error(dir + "/nonexistent"), ErrorKind::kNoInput);
  std::filesystem::remove_all(dir);
}

TEST(ModelDir, RefusesLayoutNumbersOutOfRangeBeforeAllocating) {
  const learning::Mlp net(learning::MlpShape{18, {16}, 8}, 5);
  const std::string dir = temp_dir("layout");
  save_model(dir, net, info_of(net));
  const std::string meta = read_file(dir + "/model.json");
  auto with_layout = [&](const std::string& from, const std::string& to) {
    std::string m = meta;
    const std::size_t at = m.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    m.replace(at, from.size(), to);
    write_file_atomic(dir + "/model.json", m);
  };
  auto message = [&dir] {
    try {
      load_model(dir);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInvalidData);
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  // 1e30 inputs: once cast to int unchecked (-2147483648).
  with_layout("\"inputs\": 18", "\"inputs\": 1e30");
  EXPECT_NE(message().find("layout.inputs must be an integer in [1, 65536], got 1e+30"),
            std::string::npos)
      << message();
  with_layout("\"inputs\": 18", "\"inputs\": 18.5");
  EXPECT_NE(message().find("layout.inputs must be an integer"), std::string::npos) << message();
  // Two 20,000-wide layers (1.6 GB of weights) over a file of a few kilobytes: refused first.
  std::string wide = meta;
  const std::size_t h = wide.find("\"hidden\"");
  ASSERT_NE(h, std::string::npos);
  wide.replace(h, wide.find(']', h) - h + 1, "\"hidden\": [20000, 20000]");
  write_file_atomic(dir + "/model.json", wide);
  EXPECT_NE(
      message().find("truncated: the layout needs 1602240032 bytes of weights, the file holds"),
      std::string::npos)
      << message();
  std::filesystem::remove_all(dir);
}

TEST(Sha256, KnownDigests) {
  // FIPS 180-2's examples (one block, two blocks) and the empty message.
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// model.json records the SHA-256 of weights.safetensors; one flipped bit inside the tensor
// data (a valid float still) is refused with the two digests, and an edited record too.
TEST(ModelDir, WeightsChecksumIsRecordedAndChecked) {
  const learning::Mlp net(learning::MlpShape{18, {16}, 8}, 5);
  const std::string dir = temp_dir("checksum");
  save_model(dir, net, info_of(net));
  const std::string w = dir + "/weights.safetensors";
  const std::string good = read_file(w);
  const std::string meta = read_file(dir + "/model.json");
  EXPECT_NE(meta.find("\"weights_sha256\": \"" + sha256_hex(good) + "\""), std::string::npos);
  EXPECT_NO_THROW(load_model(dir));
  std::string flipped = good;
  flipped[flipped.size() - 7] ^= 0x01;  // a low mantissa bit of the last bias
  write_file_atomic(w, flipped);
  try {
    load_model(dir);
    ADD_FAILURE() << "a flipped bit was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidData);
    EXPECT_EQ(e.subject(), w);
    EXPECT_NE(std::string(e.what()).find("its SHA-256 is " + sha256_hex(flipped) +
                                         ", model.json records " + sha256_hex(good)),
              std::string::npos)
        << e.what();
  }
  write_file_atomic(w, good);
  std::string edited = meta;
  edited.replace(edited.find(sha256_hex(good)), 3, "XYZ");
  write_file_atomic(dir + "/model.json", edited);
  EXPECT_EQ(load_error(dir), ErrorKind::kInvalidData);
  std::filesystem::remove_all(dir);
}

// json_int's range holds for any integer type and any JSON value, including one made in code
// (stored as a signed integer, which once skipped the upper bound for types narrower than 64).
TEST(JsonInt, TheRangeHoldsForEveryType) {
  const nlohmann::json big = std::int64_t{1'000'000};
  EXPECT_THROW(json_int<int>(big, "n", 1, 10, "f"), Error);
  EXPECT_THROW(json_int<int>(nlohmann::json(-5), "n", 0, 10, "f"), Error);
  EXPECT_THROW(json_int<std::size_t>(nlohmann::json(-1), "n", 0, 10, "f"), Error);
  EXPECT_THROW(json_int<int>(nlohmann::json(std::uint64_t{1} << 40), "n", 0, 1 << 30, "f"), Error);
  EXPECT_THROW(json_int<std::uint64_t>(nlohmann::json(18446744073709551616.0), "n", 0,
                                       std::numeric_limits<std::uint64_t>::max(), "f"),
               Error);
  EXPECT_EQ(json_int<int>(nlohmann::json(7), "n", 1, 10, "f"), 7);
  EXPECT_EQ(json_int<int>(nlohmann::json(std::int64_t{-3}), "n", -5, 10, "f"), -3);
  EXPECT_EQ(json_int<long>(nlohmann::json(4.0), "n", 0, 10, "f"), 4);
}
