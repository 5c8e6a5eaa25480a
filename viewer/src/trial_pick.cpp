#include "tsd/viewer/trial_pick.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "tsd/core/error.hpp"

namespace tsd::viewer {

TrialPick parse_trial_pick(const std::string& text) {
  TrialPick p;
  if (text == "auto") return p;
  if (text == "all") {
    p.mode = TrialPick::Mode::kAll;
    return p;
  }
  p.mode = TrialPick::Mode::kList;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string item = text.substr(from, comma - from);
    std::size_t v = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size()) {
      throw Error(ErrorKind::kUsage, "--html-trials",
                  fmt::format("'{}' is not auto, all, or trial indices like 0,5,137", text));
    }
    p.list.push_back(v);
    from = comma + 1;
  }
  std::sort(p.list.begin(), p.list.end());
  p.list.erase(std::unique(p.list.begin(), p.list.end()), p.list.end());
  if (p.list.size() > kMaxPageTracks) {
    throw Error(
        ErrorKind::kUsage, "--html-trials",
        fmt::format("{} trials listed; a page holds at most {}", p.list.size(), kMaxPageTracks));
  }
  return p;
}

void check_listed(const TrialPick& pick, std::size_t trials, std::size_t shard_index,
                  std::size_t shard_count) {
  for (const std::size_t i : pick.list) {
    if (i >= trials || i % shard_count != shard_index) {
      throw Error(
          ErrorKind::kUsage, "--html-trials",
          shard_count == 1
              ? fmt::format("trial {} is not run: the trials are 0 to {}", i, trials - 1)
              : fmt::format("trial {} is not run by shard {}/{}", i, shard_index, shard_count));
    }
  }
}

std::vector<std::size_t> pick_trials(const TrialPick& pick, const std::vector<Outcome>& outcomes) {
  std::vector<Outcome> sorted = outcomes;
  std::sort(sorted.begin(), sorted.end(),
            [](const Outcome& a, const Outcome& b) { return a.index < b.index; });
  std::vector<std::size_t> out;
  if (pick.mode == TrialPick::Mode::kList) {
    for (const std::size_t i : pick.list) {
      if (!std::any_of(sorted.begin(), sorted.end(),
                       [i](const Outcome& o) { return o.index == i; })) {
        throw Error(ErrorKind::kUsage, "--html-trials",
                    fmt::format("trial {} is not among this run's trials", i));
      }
      out.push_back(i);
    }
    return out;
  }
  std::size_t successes = 0;
  for (const Outcome& o : sorted) {
    if (out.size() == kMaxPageTracks) break;
    const bool plain_success = o.success && o.recoveries == 0;
    if (pick.mode == TrialPick::Mode::kAll || !plain_success || successes++ < kDefaultSuccesses) {
      out.push_back(o.index);
    }
  }
  return out;
}

}  // namespace tsd::viewer
