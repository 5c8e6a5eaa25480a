#pragma once
// How an episode, a transport leg or a trial ended: named once here, used by the simulator, the
// learner, transport and the apps, and spelled by ending_name() in every JSON file and table.

#include <cstdint>
#include <optional>
#include <string_view>

namespace tsd {

/// In the order of their names, so maps keyed by it list them as the JSON's sorted keys do.
enum class Ending : std::uint8_t {
  kNone,        ///< still running
  kCollision,   ///< "collision": the pallet or the robot met a wall (terminate_on_collision)
  kNoProgress,  ///< "no_progress": a transport leg stalled (tsd's rule, with recovery)
  kStepLimit,   ///< "step_limit": an episode or leg ran out of steps (T_step)
  kSuccess,     ///< "success": the goal (the last sub-goal) reached
};

/// The name in JSON and on screen: "collision", "no_progress", "step_limit", "success" ("" for
/// kNone).
std::string_view ending_name(Ending e);
/// The ending named `name` (not kNone); none for any other text.
std::optional<Ending> ending_named(std::string_view name);

}  // namespace tsd
