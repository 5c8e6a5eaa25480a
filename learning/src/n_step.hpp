#pragma once
// n-step returns: turns a stream of one-step transitions into (s_t, a_t, Σ γ^k r_{t+k}, s_{t+n},
// γ^n) for the replay memory, flushing shorter returns at the end of an episode.

#include <deque>
#include <vector>

#include "tsd/learning/replay_buffer.hpp"

namespace tsd::learning::detail {

class NStepWriter {
 public:
  NStepWriter(int n, float gamma) : n_(n), gamma_(gamma) {}

  /// One step of an episode; when it ends (terminated or truncated) the rest is flushed.
  void push(const std::vector<float>& obs, int action, float reward,
            const std::vector<float>& next_obs, bool terminated, bool truncated,
            ReplayBuffer& out) {
    window_.push_back({obs, action, reward});
    if (terminated || truncated) {
      // Every return still open ends at this step's next state.
      while (!window_.empty()) emit(next_obs, terminated, out);
    } else if (static_cast<int>(window_.size()) == n_) {
      emit(next_obs, false, out);
    }
  }

  /// Ends every open return at `next_obs`, bootstrapping from it (the behaviour changes there,
  /// the episode does not end).
  void cut(const std::vector<float>& next_obs, ReplayBuffer& out) {
    while (!window_.empty()) emit(next_obs, false, out);
  }

 private:
  struct Step {
    std::vector<float> obs;
    int action;
    float reward;
  };

  /// Writes the oldest step's return over the window and drops it.
  void emit(const std::vector<float>& next_obs, bool terminated, ReplayBuffer& out) {
    float ret = 0.0f;
    float discount = 1.0f;
    for (const Step& s : window_) {
      ret += discount * s.reward;
      discount *= gamma_;
    }
    out.add(window_.front().obs, window_.front().action, ret, next_obs,
            terminated ? 0.0f : discount);
    window_.pop_front();
  }

  int n_;
  float gamma_;
  std::deque<Step> window_;
};

}  // namespace tsd::learning::detail
