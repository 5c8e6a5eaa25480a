#pragma once
// The labels imitation learns from (learning/imitation.hpp): observations and the expert's
// action at each, in a memory of fixed size.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tsd::learning::detail {

/// The labelled states, the oldest overwritten once `capacity` are held. Labels are actions
/// below 256 (imitate() checks the action count).
class LabelMemory {
 public:
  LabelMemory(std::size_t capacity, std::size_t obs_size)
      : capacity_(capacity), obs_size_(obs_size) {}
  void push(const float* obs, int label) {
    if (labels_.size() < capacity_) {
      obs_.insert(obs_.end(), obs, obs + obs_size_);
      labels_.push_back(static_cast<std::uint8_t>(label));
      return;
    }
    std::copy(obs, obs + obs_size_, obs_.begin() + static_cast<long>(next_ * obs_size_));
    labels_[next_] = static_cast<std::uint8_t>(label);
    next_ = (next_ + 1) % capacity_;
  }
  std::size_t size() const { return labels_.size(); }
  const float* obs(std::size_t i) const { return obs_.data() + i * obs_size_; }
  int label(std::size_t i) const { return labels_[i]; }

 private:
  std::size_t capacity_;
  std::size_t obs_size_;
  std::size_t next_ = 0;  ///< the slot overwritten next, once full
  std::vector<float> obs_;
  std::vector<std::uint8_t> labels_;
};

}  // namespace tsd::learning::detail
