#include "train_progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

namespace tsd::apps {

std::string unit_line(const learning::UnitRecord& u) {
  return fmt::format(
      "unit {}: {} episodes, success {:.2f}{}, {} {:.2f}, loss {:.4f}\n", u.unit, u.episodes,
      u.success_rate,
      u.confirm_rate < 0 ? std::string() : fmt::format(" (confirmation {:.3f})", u.confirm_rate),
      u.imitation ? "β" : "ε", u.epsilon, u.mean_loss);
}

namespace {

/// The phase's part of the line.
std::string phase_text(const learning::TrainProgress& p) {
  using learning::TrainPhase;
  switch (p.phase) {
    case TrainPhase::kDemonstrations:
      return fmt::format("demonstrations: the scripted pusher's {} episodes", p.phase_total);
    case TrainPhase::kPretraining:
      return fmt::format("pre-training on the demonstrations: update {}/{}", p.phase_done,
                         p.phase_total);
    case TrainPhase::kMeasuring:
      return fmt::format("unit {}/≤{}: measuring, {} {} episodes", p.unit, p.max_units,
                         p.phase_done == 0 ? p.phase_total : p.phase_total - p.phase_done,
                         p.phase_done == 0 ? "test" : "confirmation");
    case TrainPhase::kEvaluation:
      return fmt::format("final evaluation: episode {}/{}", p.phase_done, p.phase_total);
    case TrainPhase::kEpisodes: {
      const long in_unit = p.episode - static_cast<long>(p.unit - 1) * p.unit_episodes;
      const double per_episode = p.elapsed_s / static_cast<double>(std::max(p.episode, 1L));
      return fmt::format(
          "unit {}/≤{}: episode {}/{} | last unit's success {} | {} {:.2f} | loss {:.4f} | {:.0f} "
          "steps/s | {:.0f} s, unit ends in ~{:.0f} s",
          p.unit, p.max_units, in_unit, p.unit_episodes,
          p.last_success < 0 ? std::string("-") : fmt::format("{:.2f}", p.last_success),
          p.imitation ? "β" : "ε", p.epsilon, p.recent_loss,
          static_cast<double>(p.env_steps) / std::max(p.elapsed_s, 1e-9), p.elapsed_s,
          per_episode * static_cast<double>(p.unit_episodes - in_unit));
    }
  }
  return "";
}

}  // namespace

std::function<void(const learning::TrainProgress&)> train_progress(bool quiet) {
  const bool bar = !quiet && ::isatty(STDERR_FILENO) != 0;
  return [bar, quiet](const learning::TrainProgress& p) {
    if (p.unit_done != nullptr) {
      if (!quiet) std::cerr << (bar ? "\r\x1b[K" : "") << unit_line(*p.unit_done);
      return;
    }
    if (!bar) return;
    if (p.phase == learning::TrainPhase::kEpisodes && p.episode % 5 != 0) return;
    std::cerr << '\r' << phase_text(p) << "\x1b[K" << std::flush;
  };
}

}  // namespace tsd::apps
