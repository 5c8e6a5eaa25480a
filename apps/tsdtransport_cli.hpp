#pragma once
// tsdtransport's command line: its flags, what they set, and the merge subcommand
// (CONTRACTS.md, docs/cli.md).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <string>
#include <thread>

#include "tsd/core/atomic_file.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner_config.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/transport/report.hpp"
#include "tsd/transport/transport.hpp"
#include "tsd/viewer/trial_pick.hpp"

namespace tsd::apps {

/// Everything tsdtransport's flags set, at their defaults until parsed.
struct TransportArgs {
  std::string map_path;
  std::string model_dir;
  std::string policy_name;
  planning::PlannerConfig plan_config;
  transport::TransportConfig config;
  std::string method = "paper";
  std::size_t trials = 200;
  std::uint64_t seed = 1;
  int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::string shard_text = "0/1";
  std::string json_path;
  std::string svg_path;
  std::string trajectories_path;
  std::string html_path;
  std::string html_trials = "auto";
  std::string start_text;
  std::string goal_text;
  bool no_recovery = false;
  bool end_to_end = false;
  bool quiet = false;
  double act_epsilon = -1;
  geometry::MapReadOptions read;
  std::string plan_only;
  std::string world_path;
  std::string robot_start = "near";
  CLI::Option* model_opt = nullptr;
  CLI::Option* policy_opt = nullptr;
  CLI::Option* method_opt = nullptr;
  CLI::Option* leg_steps_opt = nullptr;
};

/// Adds tsdtransport's flags to `app`, storing into `a` (and sets the defaults measurement
/// chose: docs/results.md).
void add_transport_flags(CLI::App& app, TransportArgs& a);

/// What a run writes, by its flags: the drawing (--svg), the page (--html), every pose
/// (--trajectories), the summary JSON (--json) and, unless the JSON goes to stdout, the table
/// row on stdout. `command` is the run's command line, for the page; the page's trials are run
/// again with `policy` (viewer::transport_scene). In tsdtransport_outputs.cpp.
std::vector<OutputFile> transport_outputs(
    const TransportArgs& a, const transport::TransportTask& task, const sim::PolicyFactory& policy,
    const transport::TransportSummary& summary, const transport::RunInfo& info,
    const viewer::TrialPick& pick, const std::string& command);

/// `tsdtransport merge F... [--json [F]]`: joins the --json outputs of a run's shards.
int transport_merge_main(int argc, char** argv);

}  // namespace tsd::apps
