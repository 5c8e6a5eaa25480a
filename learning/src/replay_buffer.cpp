#include "tsd/learning/replay_buffer.hpp"

#include <algorithm>
#include <cassert>

namespace tsd::learning {

ReplayBuffer::ReplayBuffer(std::size_t capacity, std::size_t obs_size)
    : capacity_(capacity),
      obs_size_(obs_size),
      obs_(capacity * obs_size),
      next_obs_(capacity * obs_size),
      actions_(capacity),
      rewards_(capacity),
      terminal_(capacity) {
  assert(capacity > 0 && obs_size > 0);
}

void ReplayBuffer::add(std::span<const float> obs, int action, float reward,
                       std::span<const float> next_obs, bool terminal) {
  assert(obs.size() == obs_size_ && next_obs.size() == obs_size_);
  std::copy(obs.begin(), obs.end(), obs_.begin() + static_cast<std::ptrdiff_t>(next_ * obs_size_));
  std::copy(next_obs.begin(), next_obs.end(),
            next_obs_.begin() + static_cast<std::ptrdiff_t>(next_ * obs_size_));
  actions_[next_] = action;
  rewards_[next_] = reward;
  terminal_[next_] = terminal ? 1 : 0;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

void ReplayBuffer::sample(std::size_t batch, std::mt19937_64& rng, Batch& out) const {
  assert(size_ > 0);
  const auto b = static_cast<Eigen::Index>(batch);
  const auto d = static_cast<Eigen::Index>(obs_size_);
  out.obs.resize(d, b);
  out.next_obs.resize(d, b);
  out.actions.resize(batch);
  out.rewards.resize(b);
  out.bootstrap.resize(b);
  for (Eigen::Index j = 0; j < b; ++j) {
    const std::size_t i = static_cast<std::size_t>(rng() % size_);
    out.obs.col(j) = Eigen::Map<const Eigen::VectorXf>(obs_.data() + i * obs_size_, d);
    out.next_obs.col(j) = Eigen::Map<const Eigen::VectorXf>(next_obs_.data() + i * obs_size_, d);
    out.actions[static_cast<std::size_t>(j)] = actions_[i];
    out.rewards(j) = rewards_[i];
    out.bootstrap(j) = terminal_[i] ? 0.0f : 1.0f;
  }
}

}  // namespace tsd::learning
