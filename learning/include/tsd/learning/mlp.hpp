#pragma once
// A multilayer perceptron with ReLU hidden layers and a linear output (the paper's Q-network:
// 4 layers of 256), batched forward and backward passes written once. Parameters and batches
// are Eigen matrices; the products run in the learner's own kernels (learning/src/kernels.hpp),
// whose results do not depend on the CPU's vector width or the thread count.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace tsd::learning {

/// Layer sizes.
struct MlpShape {
  int inputs = 18;                              ///< observation size
  std::vector<int> hidden{256, 256, 256, 256};  ///< widths of the ReLU layers
  int outputs = 8;                              ///< one Q-value per action

  /// Throws Error(kUsage) naming the field when a size is not positive.
  void validate() const;
};

/// Weights and biases of every layer, layer l mapping size[l] → size[l+1].
struct MlpParams {
  std::vector<Eigen::MatrixXf> weights;  ///< [out × in] per layer
  std::vector<Eigen::VectorXf> biases;   ///< [out] per layer

  /// Same layout, all zeros (for gradients and optimiser moments).
  MlpParams zeros_like() const;
  std::size_t count() const;  ///< number of scalars
};

/// The network. forward() and backward() keep state (not thread-safe); predict() and
/// greedy_action() may be called from several threads at once.
class Mlp {
 public:
  /// He-initialised weights (normal, std √(2 / fan_in)) and zero biases, from `seed`.
  Mlp(const MlpShape& shape, std::uint64_t seed);

  const MlpShape& shape() const { return shape_; }
  MlpParams& params() { return params_; }
  const MlpParams& params() const { return params_; }

  /// Outputs for a batch: `x` is [inputs × batch], the result [outputs × batch]. Keeps the
  /// activations for backward().
  const Eigen::MatrixXf& forward(const Eigen::MatrixXf& x);
  /// Outputs without keeping anything (for acting and for target networks).
  Eigen::MatrixXf predict(const Eigen::MatrixXf& x) const;
  /// argmax_a of the outputs for one observation of shape().inputs entries, ties to the lowest
  /// index (the greedy action); allocates nothing.
  int greedy_action(std::span<const float> obs) const;
  /// Gradients of a loss with respect to every parameter, given dLoss/dOutput [outputs × batch]
  /// of the last forward(). Writes into `grads` (same layout as params()).
  void backward(const Eigen::MatrixXf& d_output, MlpParams& grads);
  /// Threads for the batched products of forward(), predict() and backward() (default 1); the
  /// results are the same for any count.
  void set_threads(int threads) { threads_ = threads; }

 private:
  MlpShape shape_;
  MlpParams params_;
  int threads_ = 1;
  std::vector<Eigen::MatrixXf> activations_;  ///< input, then every layer's output
  // backward()'s work, one per layer so that no buffer changes size (a 256 KB reallocation
  // costs its page faults on every update).
  std::vector<Eigen::MatrixXf> deltas_;      ///< dLoss/d(pre-activation) of each layer
  std::vector<Eigen::MatrixXf> transposed_;  ///< each layer's weights, transposed
};

}  // namespace tsd::learning
