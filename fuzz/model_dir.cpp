// Fuzz target: a model directory (model.json, then weights.safetensors), loaded and checked as
// tsdtransport --model and tsdsim --policy load it, then asked for one action.

#include <memory>
#include <string>

#include "fuzz_input.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/training/sle_training.hpp"

namespace {

void run(const std::vector<std::string>& parts) {
  tsd::fuzz::scratch_file("model.json", parts[0]);
  tsd::fuzz::scratch_file("weights.safetensors", parts[1]);
  const tsd::sim::PolicyFactory factory = tsd::training::model_policy(tsd::fuzz::scratch_dir());
  (void)tsd::training::model_world(tsd::fuzz::scratch_dir());
  static const std::unique_ptr<tsd::sim::PushEnv> env =
      tsd::sim::PushEnv::sle(6.0, tsd::sim::EnvConfig{});
  tsd::sim::Policy policy = factory(0, 1);
  (void)policy(*env, std::vector<float>(18, 0.5f));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tsd::fuzz::expect_answer(run, tsd::fuzz::split_parts(data, size, 2));
  return 0;
}
