#include "tsd/learning/adam.hpp"

#include <cmath>

#include "state_io.hpp"

namespace tsd::learning {

Adam::Adam(const MlpParams& like, const AdamConfig& config)
    : config_(config), m_(like.zeros_like()), v_(like.zeros_like()) {}

void Adam::step(MlpParams& params, const MlpParams& grads) {
  ++t_;
  const float b1 = config_.beta1;
  const float b2 = config_.beta2;
  const float c1 = 1.0f - std::pow(b1, static_cast<float>(t_));
  const float c2 = 1.0f - std::pow(b2, static_cast<float>(t_));
  const float lr = config_.learning_rate;
  const float eps = config_.epsilon;
  auto update = [&](auto& p, const auto& g, auto& m, auto& v) {
    m = b1 * m + (1.0f - b1) * g;
    v = b2 * v + (1.0f - b2) * g.cwiseProduct(g);
    p.array() -= lr * (m.array() / c1) / ((v.array() / c2).sqrt() + eps);
  };
  for (std::size_t l = 0; l < params.weights.size(); ++l) {
    update(params.weights[l], grads.weights[l], m_.weights[l], v_.weights[l]);
    update(params.biases[l], grads.biases[l], m_.biases[l], v_.biases[l]);
  }
}

void Adam::save(detail::StateWriter& out) const {
  out.pod(static_cast<std::int64_t>(t_));
  out.params(m_);
  out.params(v_);
}

void Adam::load(detail::StateReader& in) {
  t_ = static_cast<long>(in.pod<std::int64_t>());
  in.params(m_);
  in.params(v_);
}

}  // namespace tsd::learning
