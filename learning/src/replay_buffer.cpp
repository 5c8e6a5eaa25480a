#include "tsd/learning/replay_buffer.hpp"

#include <algorithm>
#include <cassert>

#include "state_io.hpp"

namespace tsd::learning {

ReplayBuffer::ReplayBuffer(std::size_t capacity, std::size_t obs_size)
    : capacity_(capacity),
      obs_size_(obs_size),
      obs_(capacity * obs_size),
      next_obs_(capacity * obs_size),
      actions_(capacity),
      rewards_(capacity),
      discount_(capacity) {
  assert(capacity > 0 && obs_size > 0);
}

void ReplayBuffer::add(std::span<const float> obs, int action, float reward,
                       std::span<const float> next_obs, float discount) {
  assert(obs.size() == obs_size_ && next_obs.size() == obs_size_);
  std::copy(obs.begin(), obs.end(), obs_.begin() + static_cast<std::ptrdiff_t>(next_ * obs_size_));
  std::copy(next_obs.begin(), next_obs.end(),
            next_obs_.begin() + static_cast<std::ptrdiff_t>(next_ * obs_size_));
  actions_[next_] = action;
  rewards_[next_] = reward;
  discount_[next_] = discount;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

void ReplayBuffer::save(detail::StateWriter& out) const {
  out.pod(static_cast<std::uint64_t>(capacity_));
  out.pod(static_cast<std::uint64_t>(obs_size_));
  out.pod(static_cast<std::uint64_t>(size_));
  out.pod(static_cast<std::uint64_t>(next_));
  out.vec(obs_, size_ * obs_size_);
  out.vec(next_obs_, size_ * obs_size_);
  out.vec(actions_, size_);
  out.vec(rewards_, size_);
  out.vec(discount_, size_);
}

void ReplayBuffer::load(detail::StateReader& in) {
  if (in.pod<std::uint64_t>() != capacity_ || in.pod<std::uint64_t>() != obs_size_) {
    detail::StateReader::fail("a replay memory of another size");
  }
  size_ = in.pod<std::uint64_t>();
  next_ = in.pod<std::uint64_t>();
  if (size_ > capacity_ || next_ >= capacity_) {
    detail::StateReader::fail("a replay memory overfull");
  }
  in.vec(obs_, size_ * obs_size_);
  in.vec(next_obs_, size_ * obs_size_);
  in.vec(actions_, size_);
  in.vec(rewards_, size_);
  in.vec(discount_, size_);
}

void ReplayBuffer::sample(std::size_t batch, std::mt19937_64& rng, Batch& out, bool demo) const {
  assert(size_ > 0);
  const auto b = static_cast<Eigen::Index>(batch);
  const auto d = static_cast<Eigen::Index>(obs_size_);
  out.obs.resize(d, b);
  out.next_obs.resize(d, b);
  out.actions.resize(batch);
  out.rewards.resize(b);
  out.discount.resize(b);
  out.demo.assign(batch, demo ? 1 : 0);
  for (Eigen::Index j = 0; j < b; ++j) {
    const std::size_t i = static_cast<std::size_t>(rng() % size_);
    out.obs.col(j) = Eigen::Map<const Eigen::VectorXf>(obs_.data() + i * obs_size_, d);
    out.next_obs.col(j) = Eigen::Map<const Eigen::VectorXf>(next_obs_.data() + i * obs_size_, d);
    out.actions[static_cast<std::size_t>(j)] = actions_[i];
    out.rewards(j) = rewards_[i];
    out.discount(j) = discount_[i];
  }
}

void Batch::append(const Batch& other) {
  const Eigen::Index n = obs.cols();
  const Eigen::Index m = other.obs.cols();
  auto grow = [n, m](Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
    a.conservativeResize(b.rows(), n + m);
    a.rightCols(m) = b;
  };
  grow(obs, other.obs);
  grow(next_obs, other.next_obs);
  actions.insert(actions.end(), other.actions.begin(), other.actions.end());
  rewards.conservativeResize(n + m);
  rewards.tail(m) = other.rewards;
  discount.conservativeResize(n + m);
  discount.tail(m) = other.discount;
  demo.insert(demo.end(), other.demo.begin(), other.demo.end());
}

}  // namespace tsd::learning
