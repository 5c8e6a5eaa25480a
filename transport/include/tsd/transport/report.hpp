#pragma once
// What a transport run writes: the summary JSON (CONTRACTS.md, plus every trial so shards can
// be merged), the paper's Table 5 row, the trajectories as SVG (Figures 6–9) and as CSV.

#include <string>
#include <vector>

#include "tsd/transport/transport.hpp"

namespace tsd::transport {

/// Most trials one run holds (tsdtransport --trials; a merged summary is checked against it).
inline constexpr std::size_t kMaxTrials = 1'000'000;

/// What was run, so merged shards can be checked to belong together.
struct RunInfo {
  std::string map;         ///< the map file as given
  std::string policy;      ///< "scripted" or the model directory
  double sle_m = 0;        ///< the model's SLE side (0 for the scripted pusher)
  double act_epsilon = 0;  ///< the model's chance of a random action (0: greedy, scripted)
  double lmax_m = 0;
  std::string method;
  bool recovery = true;
  double pass_radius_m = 0;          ///< TransportConfig::pass_radius_m
  double lookahead_m = 0;            ///< TransportConfig::pursuit (0: off, the paper)
  double lookahead_gain = 0;         ///< TransportConfig::pursuit
  std::string robot_start = "near";  ///< "near" or "behind" (sim::EnvConfig::robot_behind)
  std::size_t trials_total = 0;      ///< trials of the whole run, every shard together
  Shard shard;
  std::size_t subgoals = 0;
  double route_length_m = 0;
  double clearance_m = 0;  ///< the route's: the asked clearance, plus the turn room if widened
};

/// The summary JSON: CONTRACTS.md's members, then "recoveries", "control_steps",
/// "motionless_failures", "run" (RunInfo) and "trial_results" (one object per trial, by index).
std::string summary_json(const TransportSummary& s, const RunInfo& info);

/// Reads the outputs of `tsdtransport --json` of shards of one run and joins them into the
/// summary a single run gives (wall_s is the sum). Throws Error(kInvalidData) naming the file
/// when one is not such an output, belongs to another run, or trials are missing or repeated;
/// Error(kNoInput) when one cannot be read.
std::pair<TransportSummary, RunInfo> merge_summaries(const std::vector<std::string>& files);

/// The paper's Table 5 columns as one Markdown row: environment, SLE, L_max^w,
/// success/trials (rate), mean object travel, mean robot travel (over the successes).
std::string table_row(const TransportSummary& s, const RunInfo& info);
/// The header of those rows.
std::string table_header();

/// Up to ten trials with kept paths over the map: object paths on the left, robot paths on the
/// right, sub-goals marked and numbered, as in the paper's Figures 6–9.
std::string trajectories_svg(const TransportTask& task, const TransportSummary& s,
                             const std::string& title);

/// Every kept pose: trial, step, t_s, subgoal, robot x/y/θ, object x/y/θ (CSV with a header).
std::string trajectories_csv(const TransportSummary& s, double control_period_s);

}  // namespace tsd::transport
