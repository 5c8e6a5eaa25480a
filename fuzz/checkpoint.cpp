// Fuzz target: a training checkpoint (checkpoint.json, then checkpoint.tsd) as `tsdtrain
// --resume` reads it: the record parsed, the state restored into a trainer of its kind.

#include <string>

#include "checkpoint_trainer.hpp"
#include "fuzz_input.hpp"
#include "tsd/core/error.hpp"
#include "tsd/training/sle_training.hpp"

namespace {

void run(const std::vector<std::string>& parts) {
  try {
    (void)tsd::training::parse_checkpoint_record(parts[0], "checkpoint.json");
  } catch (const tsd::Error& e) {
    if (e.kind() == tsd::ErrorKind::kInternal) throw;
  }
  tsd::learning::Trainer trainer = tsd::fuzz::checkpoint_trainer();
  trainer.restore(parts[1]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tsd::fuzz::expect_answer(run, tsd::fuzz::split_parts(data, size, 2));
  return 0;
}
