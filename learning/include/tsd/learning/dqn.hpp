#pragma once
// The DQN update (section 5.3, eqs. 7–9): an active and a target Q-network, the TD loss over a
// replay mini-batch, Adam.

#include <cstdint>

#include "tsd/learning/adam.hpp"
#include "tsd/learning/mlp.hpp"
#include "tsd/learning/replay_buffer.hpp"

namespace tsd::learning {

/// Settings of the update. The paper's Table 2: γ 0.99, α 0.001, batch 512.
struct DqnConfig {
  MlpShape network;
  AdamConfig adam;
  float gamma = 0.99f;      ///< discount γ
  bool double_dqn = false;  ///< choose a′ with the active network, value it with the target
  bool huber = false;  ///< Huber loss (δ clipped to ±1 in the gradient) instead of eq. (8)'s square
  /// DQfD's large-margin loss on demonstrations (Hester et al. 2018): for a demonstrated action
  /// a_E, max_a [Q(s, a) + margin·(a ≠ a_E)] − Q(s, a_E), weighted by margin_weight.
  float margin = 0.8f;
  float margin_weight = 0.0f;  ///< 0 switches it off
};

/// Active network θ, target network θ′ and the optimiser.
class DqnLearner {
 public:
  DqnLearner(const DqnConfig& config, std::uint64_t seed);

  /// One gradient step on `batch`; returns the mean loss before the step.
  /// TD target y = R + d · Q′(s′, a*) (d = γ^n, 0 at termination) with a* = argmax Q′(s′, ·),
  /// or argmax Q(s′, ·) for Double DQN; loss mean ½(Q(s, a) − y)² (eq. 8) or its Huber form.
  double update(const Batch& batch);
  /// θ′ ← θ (Algorithm 1, line 26).
  void sync_target();
  /// argmax_a Q(s, a) for one observation (ties to the lowest action).
  int greedy_action(const Eigen::VectorXf& obs) const;
  /// Threads for the update's products; the weights come out the same for any count.
  void set_threads(int threads);

  const Mlp& active() const { return active_; }
  Mlp& active() { return active_; }
  const Mlp& target() const { return target_; }
  const DqnConfig& config() const { return config_; }
  long updates() const { return adam_.steps(); }
  /// Checkpoints: both networks and the optimiser.
  void save(detail::StateWriter& out) const;
  void load(detail::StateReader& in);

 private:
  DqnConfig config_;
  Mlp active_;
  Mlp target_;
  Adam adam_;
  MlpParams grads_;
  Eigen::MatrixXf d_q_;  ///< dLoss/dQ of the last batch
};

}  // namespace tsd::learning
