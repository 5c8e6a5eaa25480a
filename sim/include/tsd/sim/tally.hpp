#pragma once
// What every run of many seeded episodes or trials summarises — tsdsim, tsdtrain --eval and
// tsdtransport alike: the counts, the means over the successes (as the paper's tables give
// them), how the failures ended, and what the run cost. One type, one JSON writer.

#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>

#include "tsd/core/ending.hpp"

namespace tsd::sim {

struct RunTally {
  std::size_t trials = 0;
  std::size_t successes = 0;
  double success_rate = 0.0;
  double mean_object_distance_m = 0.0;     ///< the pallet's travel, over the successes
  double mean_robot_distance_m = 0.0;      ///< the robot's travel, over the successes
  double mean_time_s = 0.0;                ///< simulated, over the successes
  std::map<Ending, std::size_t> failures;  ///< how the failures ended → count
  std::uint64_t seed = 0;
  double wall_s = 0.0;
  std::uint64_t control_steps = 0;  ///< over every episode or trial

  /// Counts one episode or trial that took `steps` control steps: a success with its
  /// distances and time (summed until finish()), or a failure by how it ended.
  void add(bool success, Ending ending, int steps, double object_m, double robot_m, double time_s);
  /// Turns the sums into means over the successes, and sets the rate: once, after the last add.
  void finish();
};

/// Writes the members every summary JSON begins with (CONTRACTS.md) into the object `j`:
/// trials, successes, success_rate, mean_object_distance_m, mean_robot_distance_m, mean_time_s
/// (means null without a success), failures (by ending_name), seed, wall_s, control_steps;
/// values rounded to 6 decimals.
void put_tally(const RunTally& t, nlohmann::ordered_json& j);

/// `v` rounded to 6 decimals, as the summaries write means and times.
double round6(double v);

}  // namespace tsd::sim
