#include "tsd/learning/adam.hpp"

#include <cmath>

#include "kernels.hpp"
#include "state_io.hpp"

namespace tsd::learning {

Adam::Adam(const MlpParams& like, const AdamConfig& config)
    : config_(config), m_(like.zeros_like()), v_(like.zeros_like()) {}

void Adam::step(MlpParams& params, const MlpParams& grads) {
  ++t_;
  const float c1 = 1.0f - std::pow(config_.beta1, static_cast<float>(t_));
  const float c2 = 1.0f - std::pow(config_.beta2, static_cast<float>(t_));
  const kernels::AdamStep s{config_.beta1, config_.beta2, config_.learning_rate / c1,
                            1.0f / std::sqrt(c2), config_.epsilon};
  auto update = [&](auto& p, const auto& g, auto& m, auto& v) {
    kernels::adam(static_cast<int>(p.size()), p.data(), g.data(), m.data(), v.data(), s, threads_);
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
