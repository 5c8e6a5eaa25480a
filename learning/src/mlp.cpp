#include "tsd/learning/mlp.hpp"

#include <cassert>
#include <cmath>
#include <random>
#include <string>

#include "kernels.hpp"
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

namespace {

/// out = layer(x): W·x + b, then ReLU unless it is the output layer.
void layer_forward(const Eigen::MatrixXf& w, const Eigen::VectorXf& b, const float* x, int cols,
                   bool relu, float* out, int threads) {
  const int m = static_cast<int>(w.rows());
  const int k = static_cast<int>(w.cols());
  const kernels::Gemm g{.m = m,
                        .n = cols,
                        .k = k,
                        .a = w.data(),
                        .lda = m,
                        .b = x,
                        .ldb = k,
                        .c = out,
                        .ldc = m,
                        .epilogue = relu ? kernels::Epilogue::kBiasRelu : kernels::Epilogue::kBias,
                        .bias = b.data()};
  kernels::gemm(g, threads);
}

}  // namespace

const Eigen::MatrixXf& Mlp::forward(const Eigen::MatrixXf& x) {
  assert(x.rows() == shape_.inputs);
  const std::size_t layers = params_.weights.size();
  const int cols = static_cast<int>(x.cols());
  activations_.resize(layers + 1);
  activations_[0] = x;
  for (std::size_t l = 0; l < layers; ++l) {
    activations_[l + 1].resize(params_.weights[l].rows(), cols);
    layer_forward(params_.weights[l], params_.biases[l], activations_[l].data(), cols,
                  l + 1 < layers, activations_[l + 1].data(), threads_);
  }
  return activations_.back();
}

Eigen::MatrixXf Mlp::predict(const Eigen::MatrixXf& x) const {
  assert(x.rows() == shape_.inputs);
  const std::size_t layers = params_.weights.size();
  const int cols = static_cast<int>(x.cols());
  Eigen::MatrixXf out(shape_.outputs, cols);
  thread_local std::vector<float> ping;
  thread_local std::vector<float> pong;
  const float* in = x.data();
  for (std::size_t l = 0; l < layers; ++l) {
    const bool last = l + 1 == layers;
    float* dst = out.data();
    if (!last) {
      std::vector<float>& buf = l % 2 == 0 ? ping : pong;
      buf.resize(static_cast<std::size_t>(params_.weights[l].rows()) * cols);
      dst = buf.data();
    }
    layer_forward(params_.weights[l], params_.biases[l], in, cols, !last, dst, threads_);
    in = dst;
  }
  return out;
}

int Mlp::greedy_action(std::span<const float> obs) const {
  assert(static_cast<int>(obs.size()) == shape_.inputs);
  const std::size_t layers = params_.weights.size();
  thread_local std::vector<float> buf[2];
  const float* in = obs.data();
  for (std::size_t l = 0; l < layers; ++l) {
    std::vector<float>& dst = buf[l % 2];
    dst.resize(static_cast<std::size_t>(params_.weights[l].rows()));
    layer_forward(params_.weights[l], params_.biases[l], in, 1, l + 1 < layers, dst.data(), 1);
    in = dst.data();
  }
  int best = 0;
  for (int a = 1; a < shape_.outputs; ++a) {
    if (in[a] > in[best]) best = a;
  }
  return best;
}

void Mlp::backward(const Eigen::MatrixXf& d_output, MlpParams& grads) {
  const std::size_t layers = params_.weights.size();
  const int cols = static_cast<int>(d_output.cols());
  assert(activations_.size() == layers + 1 && activations_[0].cols() == cols);
  deltas_.resize(layers);
  transposed_.resize(layers);
  deltas_[layers - 1] = d_output;
  for (std::size_t l = layers; l-- > 0;) {
    const Eigen::MatrixXf& w = params_.weights[l];
    const Eigen::MatrixXf& delta = deltas_[l];  // dLoss / d(pre-activation) of layer l
    const int out = static_cast<int>(w.rows());
    const int in = static_cast<int>(w.cols());
    // dW = δ · aᵀ, db = Σ over the batch of δ.
    const kernels::Gemm dw{.m = out,
                           .n = in,
                           .k = cols,
                           .a = delta.data(),
                           .lda = out,
                           .b = activations_[l].data(),
                           .ldb = in,
                           .b_transposed = true,
                           .c = grads.weights[l].data(),
                           .ldc = out};
    kernels::gemm(dw, threads_);
    kernels::row_sums(out, cols, delta.data(), out, grads.biases[l].data());
    if (l == 0) break;
    // δ below = (Wᵀ · δ) where the layer's output was positive (ReLU's gradient).
    Eigen::MatrixXf& wt = transposed_[l];
    wt.resize(in, out);
    kernels::transpose(out, in, w.data(), out, wt.data());
    Eigen::MatrixXf& below = deltas_[l - 1];
    below.resize(in, cols);
    const kernels::Gemm back{.m = in,
                             .n = cols,
                             .k = out,
                             .a = wt.data(),
                             .lda = in,
                             .b = delta.data(),
                             .ldb = out,
                             .c = below.data(),
                             .ldc = in,
                             .epilogue = kernels::Epilogue::kMask,
                             .mask = activations_[l].data(),
                             .ldmask = in};
    kernels::gemm(back, threads_);
  }
}

}  // namespace tsd::learning
