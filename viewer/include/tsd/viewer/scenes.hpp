#pragma once
// Scenes (page.hpp) of what the programs make: a planned route, transport trials, sim episodes.

#include <string>
#include <vector>

#include "tsd/planning/route.hpp"
#include "tsd/sim/push_env.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/sim/tally.hpp"
#include "tsd/transport/transport.hpp"
#include "tsd/viewer/page.hpp"

namespace tsd::viewer {

/// The title, command and summary lines of a page.
struct Caption {
  std::string title;
  std::string command;
  std::vector<std::string> summary;
};

/// A run's tally as page lines: "187/200 successes (0.935)", the means over the successes, how
/// the failures ended.
std::vector<std::string> tally_lines(const sim::RunTally& t);

/// The route on every part of `map` (tsdplan --html).
Scene plan_scene(const geometry::Map& map, const planning::Route& route, Caption caption);

/// The trials of `summary` whose poses were kept and that `pick` chooses, along `task`'s route
/// (tsdtransport --html); poses decimated to fit the page (decimation()).
Scene transport_scene(const transport::TransportTask& task,
                      const transport::TransportSummary& summary, const TrialPick& pick,
                      Caption caption);

/// The episodes of `summary` (poses kept) that `pick` chooses, in `env`'s arena (tsdsim --html).
Scene sim_scene(const sim::PushEnv& env, const sim::RolloutSummary& summary, const TrialPick& pick,
                Caption caption);

}  // namespace tsd::viewer
