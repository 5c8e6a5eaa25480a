#include "tsd/learning/dqn.hpp"

#include "kernels.hpp"
#include "state_io.hpp"

namespace tsd::learning {

DqnLearner::DqnLearner(const DqnConfig& config, std::uint64_t seed)
    : config_(config),
      active_(config.network, seed),
      target_(active_),  // Algorithm 1, lines 10–11: θ′ and θ start identical
      adam_(active_.params(), config.adam),
      grads_(active_.params().zeros_like()) {}

void DqnLearner::save(detail::StateWriter& out) const {
  out.params(active_.params());
  out.params(target_.params());
  adam_.save(out);
}

void DqnLearner::load(detail::StateReader& in) {
  in.params(active_.params());
  in.params(target_.params());
  adam_.load(in);
}

void DqnLearner::sync_target() {
  target_.params() = active_.params();
}

int DqnLearner::greedy_action(const Eigen::VectorXf& obs) const {
  return active_.greedy_action(
      std::span<const float>(obs.data(), static_cast<std::size_t>(obs.size())));
}

void DqnLearner::set_threads(int threads) {
  active_.set_threads(threads);
  target_.set_threads(threads);
  adam_.set_threads(threads);
}

double DqnLearner::update(const Batch& batch) {
  const kernels::FlushSubnormals flush;
  const Eigen::Index b = batch.obs.cols();
  const Eigen::MatrixXf q_next_target = target_.predict(batch.next_obs);
  Eigen::VectorXf next_value(b);
  if (config_.double_dqn) {
    const Eigen::MatrixXf q_next_active = active_.predict(batch.next_obs);
    for (Eigen::Index j = 0; j < b; ++j) {
      Eigen::Index a = 0;
      q_next_active.col(j).maxCoeff(&a);
      next_value(j) = q_next_target(a, j);
    }
  } else {
    next_value = q_next_target.colwise().maxCoeff().transpose();
  }
  const Eigen::VectorXf y = batch.rewards + batch.discount.cwiseProduct(next_value);

  const Eigen::MatrixXf& q = active_.forward(batch.obs);
  Eigen::MatrixXf& d_q = d_q_;
  d_q.setZero(q.rows(), b);
  double loss = 0.0;
  for (Eigen::Index j = 0; j < b; ++j) {
    const int a = batch.actions[static_cast<std::size_t>(j)];
    const float delta = q(a, j) - y(j);
    const float abs_delta = std::abs(delta);
    if (config_.huber && abs_delta > 1.0f) {
      loss += abs_delta - 0.5;
      d_q(a, j) = delta > 0 ? 1.0f : -1.0f;
    } else {
      loss += 0.5 * static_cast<double>(delta) * delta;
      d_q(a, j) = delta;
    }
  }
  // Large-margin loss on demonstrations: push the demonstrated action's value above the others.
  if (config_.margin_weight > 0 && !batch.demo.empty()) {
    for (Eigen::Index j = 0; j < b; ++j) {
      if (!batch.demo[static_cast<std::size_t>(j)]) continue;
      const int a_e = batch.actions[static_cast<std::size_t>(j)];
      Eigen::VectorXf scored = q.col(j).array() + config_.margin;
      scored(a_e) -= config_.margin;  // l(a_E, a) = margin for every a but a_E
      Eigen::Index best = 0;
      const float with_margin = scored.maxCoeff(&best);
      const float violation = with_margin - q(a_e, j);
      if (best != a_e && violation > 0) {
        loss += config_.margin_weight * violation;
        d_q(best, j) += config_.margin_weight;
        d_q(a_e, j) -= config_.margin_weight;
      }
    }
  }
  d_q /= static_cast<float>(b);
  active_.backward(d_q, grads_);
  adam_.step(active_.params(), grads_);
  return loss / static_cast<double>(b);
}

}  // namespace tsd::learning
