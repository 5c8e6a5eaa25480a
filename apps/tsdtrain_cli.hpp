#pragma once
// tsdtrain's command line: its flags, what they set, and the rules on combining them
// (CONTRACTS.md, docs/cli.md).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "tsd/sim/push_env.hpp"

namespace tsd::apps {

/// Everything tsdtrain's flags set, at their defaults until parsed.
struct TrainArgs {
  double sle = 0;
  std::string out_dir;
  std::string preset = "fast";
  std::uint64_t seed = 1;
  int threads = 1;
  std::string resume;
  std::string eval_dir;
  std::size_t trials = 100;
  bool json = false;
  bool quiet = false;
  std::string map_path;
  bool end_to_end = false;
  int max_units = 0;
  int goal_chain = 1;
  double goal_heading = 0.0;
  double heading_spread = sim::EnvConfig{}.goal_heading_spread_rad;
  CLI::Option* spread_opt = nullptr;
  bool axis_always = false;
  bool observe_route = false;
  std::string course_method = "paper";
  std::string course_width;  ///< "MIN,MAX", m (empty: the default)
  int course_chain = 0;
  bool in_transport = false;
  bool course_right_angles = false;
  double course_rooms = 0.0;
  double course_turn = -1;  ///< °, the most a course's leg turns (negative: the default)
  double start_gap = sim::EnvConfig{}.pallet_wall_gap_m;
  int courses = 0;
  double course_fraction = sim::EnvConfig{}.course_fraction;
  std::string init_model;
  std::vector<std::string> overrides;
  double act_epsilon = -1;
  std::string world_path;
  CLI::Option* preset_opt = nullptr;
  CLI::Option* start_gap_opt = nullptr;
  CLI::Option* fraction_opt = nullptr;
};

/// Adds tsdtrain's flags to `app`, storing into `a`.
void add_train_flags(CLI::App& app, TrainArgs& a);

/// Throws Error(kUsage) naming the flag when the parsed flags do not go together (--resume
/// with anything it takes from the checkpoint; --end-to-end with SLE-only flags; …).
void check_train_flags(const TrainArgs& a);

}  // namespace tsd::apps
