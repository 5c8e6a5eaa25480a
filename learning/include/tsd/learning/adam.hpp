#pragma once
// Adam (Kingma & Ba 2015) over an MLP's parameters.

#include "tsd/learning/mlp.hpp"

namespace tsd::learning {

namespace detail {
class StateWriter;
class StateReader;
}  // namespace detail

/// Adam's settings; the paper's Table 2 gives the learning rate (0.001).
struct AdamConfig {
  float learning_rate = 1e-3f;
  float beta1 = 0.9f;
  float beta2 = 0.999f;
  float epsilon = 1e-8f;
};

/// The optimiser state: first and second moments, and the step count.
class Adam {
 public:
  Adam(const MlpParams& like, const AdamConfig& config);
  /// One step: params −= lr · m̂ / (√v̂ + ε), with bias-corrected moments.
  void step(MlpParams& params, const MlpParams& grads);
  long steps() const { return t_; }
  /// Threads for the step (the same parameters for any count).
  void set_threads(int threads) { threads_ = threads; }
  const MlpParams& first_moment() const { return m_; }
  const MlpParams& second_moment() const { return v_; }
  /// Checkpoints: the moments and the step count.
  void save(detail::StateWriter& out) const;
  void load(detail::StateReader& in);

 private:
  AdamConfig config_;
  MlpParams m_;
  MlpParams v_;
  long t_ = 0;
  int threads_ = 1;
};

}  // namespace tsd::learning
