#include "tsd/learning/mlp.hpp"

#include <cmath>
#include <random>
#include <string>

#include "tsd/core/error.hpp"

namespace tsd::learning {

void MlpShape::validate() const {
  if (inputs < 1) {
    throw Error(ErrorKind::kUsage, "inputs", "must be ≥ 1, got " + std::to_string(inputs));
  }
  if (outputs < 1) {
    throw Error(ErrorKind::kUsage, "outputs", "must be ≥ 1, got " + std::to_string(outputs));
  }
  for (std::size_t i = 0; i < hidden.size(); ++i) {
    if (hidden[i] < 1) {
      throw Error(
          ErrorKind::kUsage, "hidden",
          "layer " + std::to_string(i) + " must be ≥ 1 wide, got " + std::to_string(hidden[i]));
    }
  }
}

MlpParams MlpParams::zeros_like() const {
  MlpParams z;
  for (const auto& w : weights) z.weights.push_back(Eigen::MatrixXf::Zero(w.rows(), w.cols()));
  for (const auto& b : biases) z.biases.push_back(Eigen::VectorXf::Zero(b.size()));
  return z;
}

std::size_t MlpParams::count() const {
  std::size_t n = 0;
  for (const auto& w : weights) n += static_cast<std::size_t>(w.size());
  for (const auto& b : biases) n += static_cast<std::size_t>(b.size());
  return n;
}

Mlp::Mlp(const MlpShape& shape, std::uint64_t seed) : shape_(shape) {
  shape_.validate();
  std::mt19937_64 rng(seed);
  // Box–Muller from the generator's raw bits, so weights are the same on every platform.
  auto normal = [&rng]() {
    const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  };
  std::vector<int> sizes{shape_.inputs};
  sizes.insert(sizes.end(), shape_.hidden.begin(), shape_.hidden.end());
  sizes.push_back(shape_.outputs);
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const double scale = std::sqrt(2.0 / sizes[l]);
    Eigen::MatrixXf w(sizes[l + 1], sizes[l]);
    for (Eigen::Index j = 0; j < w.cols(); ++j) {
      for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = static_cast<float>(scale * normal());
    }
    params_.weights.push_back(std::move(w));
    params_.biases.push_back(Eigen::VectorXf::Zero(sizes[l + 1]));
  }
}

const Eigen::MatrixXf& Mlp::forward(const Eigen::MatrixXf& x) {
  const std::size_t layers = params_.weights.size();
  activations_.resize(layers + 1);
  activations_[0] = x;
  for (std::size_t l = 0; l < layers; ++l) {
    activations_[l + 1].noalias() = params_.weights[l] * activations_[l];
    activations_[l + 1].colwise() += params_.biases[l];
    if (l + 1 < layers) activations_[l + 1] = activations_[l + 1].cwiseMax(0.0f);
  }
  return activations_.back();
}

Eigen::MatrixXf Mlp::predict(const Eigen::MatrixXf& x) const {
  Eigen::MatrixXf a = x;
  const std::size_t layers = params_.weights.size();
  for (std::size_t l = 0; l < layers; ++l) {
    Eigen::MatrixXf z = params_.weights[l] * a;
    z.colwise() += params_.biases[l];
    a = l + 1 < layers ? Eigen::MatrixXf(z.cwiseMax(0.0f)) : z;
  }
  return a;
}

void Mlp::backward(const Eigen::MatrixXf& d_output, MlpParams& grads) const {
  const std::size_t layers = params_.weights.size();
  Eigen::MatrixXf delta = d_output;  // dLoss / d(pre-activation) of the current layer
  for (std::size_t l = layers; l-- > 0;) {
    grads.weights[l].noalias() = delta * activations_[l].transpose();
    grads.biases[l] = delta.rowwise().sum();
    if (l == 0) break;
    Eigen::MatrixXf back = params_.weights[l].transpose() * delta;
    // ReLU: the gradient passes where the layer's output was positive.
    delta = back.cwiseProduct((activations_[l].array() > 0.0f).cast<float>().matrix());
  }
}

}  // namespace tsd::learning
