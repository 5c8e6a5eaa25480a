#pragma once
// The trainer whose checkpoints the checkpoint target restores: a small rl-preset run in the
// 6 m SLE, so that a restore costs microseconds. make_checkpoint_seed writes the corpus's seed
// from the same trainer after one unit.

#include <string>

#include "tsd/learning/trainer.hpp"

namespace tsd::fuzz {

/// A fresh trainer of that run, as `tsdtrain --resume` builds one before restoring (so no
/// input's outcome depends on the inputs before it).
learning::Trainer checkpoint_trainer();
/// A real checkpoint.json and checkpoint.tsd of checkpoint_trainer()'s run after one unit,
/// joined by kSeparator: the checkpoint target's seed input.
std::string checkpoint_seed();

}  // namespace tsd::fuzz
