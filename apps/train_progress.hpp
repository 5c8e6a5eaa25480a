#pragma once
// tsdtrain's progress output: a line per measured unit (always, unless --quiet), and on a
// terminal a progress line naming the phase, with rate and time left.

#include <functional>
#include <string>

#include "tsd/learning/trainer.hpp"

namespace tsd::apps {

/// "unit 3: 300 episodes, success 0.87 (confirmation 0.981), ε 0.05, loss 0.0123\n".
std::string unit_line(const learning::UnitRecord& u);

/// The callback tsdtrain trains with. On a terminal (and not quiet) the line shows the phase:
/// demonstrations, pre-training (update i/N), the unit's episodes (with the last unit's
/// measured success, ε, loss, steps/s and the time left in the unit: a run stops when a unit
/// reaches the threshold, so the end of the unit is the next point it may stop), measuring, and the
/// final evaluation (episode i/N).
std::function<void(const learning::TrainProgress&)> train_progress(bool quiet);

}  // namespace tsd::apps
