#pragma once
// Which trials of a run a page replays (--html-trials).

#include <cstddef>
#include <string>
#include <vector>

namespace tsd::viewer {

/// Most trials a page replays.
inline constexpr std::size_t kMaxPageTracks = 40;
/// Successes a page shows by default (beside every failure).
inline constexpr std::size_t kDefaultSuccesses = 3;

/// Which trials a page shows (--html-trials): `auto` (the first kDefaultSuccesses successes
/// without a recovery and every failure or recovered trial, by index, up to kMaxPageTracks),
/// `all` (the first kMaxPageTracks), or a list of indices "0,5,137".
struct TrialPick {
  enum class Mode { kAuto, kAll, kList };
  Mode mode = Mode::kAuto;
  std::vector<std::size_t> list;  ///< kList: ascending, unique
};
/// Parses --html-trials; throws Error(kUsage, "--html-trials") with the rule.
TrialPick parse_trial_pick(const std::string& text);
/// Throws Error(kUsage, "--html-trials") unless every trial `pick` lists is one a run of
/// `trials` trials does in shard `shard_index` of `shard_count` (t mod count == index).
void check_listed(const TrialPick& pick, std::size_t trials, std::size_t shard_index = 0,
                  std::size_t shard_count = 1);
/// What a finished trial is, for picking.
struct Outcome {
  std::size_t index = 0;
  bool success = false;
  int recoveries = 0;
};
/// The trials `pick` shows among `outcomes` (a run's), ascending, at most kMaxPageTracks;
/// throws Error(kUsage, "--html-trials") when a listed trial is not among them.
std::vector<std::size_t> pick_trials(const TrialPick& pick, const std::vector<Outcome>& outcomes);

}  // namespace tsd::viewer
