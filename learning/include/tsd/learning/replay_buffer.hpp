#pragma once
// Experience replay memory D (section 5.3): a ring buffer of transitions, sampled uniformly.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

namespace tsd::learning {

namespace detail {
class StateWriter;
class StateReader;
}  // namespace detail

/// A sampled mini-batch, column j one transition.
struct Batch {
  Eigen::MatrixXf obs;       ///< [obs × B]
  Eigen::MatrixXf next_obs;  ///< [obs × B]
  std::vector<int> actions;  ///< [B]
  Eigen::VectorXf rewards;   ///< [B]
  Eigen::VectorXf discount;  ///< [B]: γ^n of the stored return, 0 where the episode terminated
  std::vector<unsigned char> demo;  ///< [B]: 1 where the transition is a demonstration

  /// Appends `other`'s transitions after this batch's.
  void append(const Batch& other);
};

/// Fixed capacity; the oldest transitions are overwritten first.
class ReplayBuffer {
 public:
  ReplayBuffer(std::size_t capacity, std::size_t obs_size);
  /// Adds (s, a, R, s′, d): R is the (n-step) return and d the factor of s′'s value in the TD
  /// target — γ^n, or 0 when the episode terminated by the MDP (not by truncation).
  void add(std::span<const float> obs, int action, float reward, std::span<const float> next_obs,
           float discount);
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  /// Fills `out` with `batch` transitions drawn uniformly with replacement, flagged `demo`.
  /// Precondition: size() > 0.
  void sample(std::size_t batch, std::mt19937_64& rng, Batch& out, bool demo = false) const;
  /// Checkpoints: the stored transitions and the write position.
  void save(detail::StateWriter& out) const;
  void load(detail::StateReader& in);

 private:
  std::size_t capacity_;
  std::size_t obs_size_;
  std::size_t size_ = 0;
  std::size_t next_ = 0;
  std::vector<float> obs_;
  std::vector<float> next_obs_;
  std::vector<int> actions_;
  std::vector<float> rewards_;
  std::vector<float> discount_;
};

}  // namespace tsd::learning
