#pragma once
// Scenes (page.hpp) of runs: transport trials and sim episodes, replayed.

#include <string>
#include <vector>

#include "tsd/sim/push_env.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/sim/tally.hpp"
#include "tsd/transport/transport.hpp"
#include "tsd/viewer/page.hpp"
#include "tsd/viewer/plan_scene.hpp"
#include "tsd/viewer/trial_pick.hpp"

namespace tsd::viewer {

/// A run's tally as page lines: "187/200 successes (0.935)", the means over the successes, how
/// the failures ended.
std::vector<std::string> tally_lines(const sim::RunTally& t);

/// The trials of `summary` that `pick` chooses, along `task`'s route (tsdtransport --html): run
/// once more with their poses (transport::rerun_trials, the run's other arguments alike), and
/// decimated to fit the page (decimation()). A re-run that ends otherwise than the run's own
/// record is an internal error.
Scene transport_scene(const transport::TransportTask& task, const sim::PolicyFactory& policy,
                      const transport::TransportConfig& config,
                      const transport::TransportSummary& summary, const TrialPick& pick,
                      Caption caption);

/// The episodes of `summary` that `pick` chooses, in `env`'s arena (tsdsim --html), run once
/// more in `env` with their poses (sim::run_episode) and checked likewise. `env` must keep one
/// arena and one goal (no training courses, a goal chain of 1).
Scene sim_scene(sim::PushEnv& env, const sim::PolicyFactory& policy,
                const sim::RolloutSummary& summary, const TrialPick& pick, Caption caption);

}  // namespace tsd::viewer
