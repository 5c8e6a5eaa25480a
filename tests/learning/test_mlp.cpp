#include <gtest/gtest.h>

#include "tsd/learning/adam.hpp"
#include "tsd/learning/mlp.hpp"

using namespace tsd::learning;

namespace {
/// Loss L = ½ Σ (out − target)², whose gradient with respect to the outputs is out − target.
double loss(const Eigen::MatrixXf& out, const Eigen::MatrixXf& target) {
  return 0.5 * (out - target).cast<double>().squaredNorm();
}
}  // namespace

// Backpropagation against central finite differences, every parameter of a small network.
TEST(Mlp, GradientMatchesFiniteDifferences) {
  MlpShape shape{5, {7, 6}, 3};
  Mlp net(shape, 42);
  // Non-zero biases: with the zero initial biases, a unit whose inputs are all dead sits exactly
  // on the ReLU's kink, where finite differences see half a slope.
  for (auto& b : net.params().biases) b = 0.1f * Eigen::VectorXf::Random(b.size());
  Eigen::MatrixXf x = Eigen::MatrixXf::Random(5, 4);
  Eigen::MatrixXf target = Eigen::MatrixXf::Random(3, 4);
  const Eigen::MatrixXf out = net.forward(x);
  MlpParams grads = net.params().zeros_like();
  net.backward(out - target, grads);

  // Small enough that no ReLU changes side, large enough for float arithmetic.
  const float h = 1e-3f;
  int checked = 0;
  auto check = [&](float& p, float analytic) {
    const float keep = p;
    p = keep + h;
    const double up = loss(net.predict(x), target);
    p = keep - h;
    const double down = loss(net.predict(x), target);
    p = keep;
    const double numeric = (up - down) / (2 * h);
    EXPECT_NEAR(analytic, numeric, 2e-2 * std::max(1.0, std::abs(numeric)));
    ++checked;
  };
  for (std::size_t l = 0; l < net.params().weights.size(); ++l) {
    auto& w = net.params().weights[l];
    for (Eigen::Index i = 0; i < w.size(); ++i) check(w.data()[i], grads.weights[l].data()[i]);
    auto& b = net.params().biases[l];
    for (Eigen::Index i = 0; i < b.size(); ++i) check(b.data()[i], grads.biases[l].data()[i]);
  }
  EXPECT_EQ(checked, static_cast<int>(net.params().count()));
}

TEST(Mlp, PredictEqualsForwardAndSeedsReproduce) {
  Mlp a(MlpShape{18, {32, 32}, 8}, 7);
  Mlp b(MlpShape{18, {32, 32}, 8}, 7);
  Mlp c(MlpShape{18, {32, 32}, 8}, 8);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(18, 5);
  EXPECT_TRUE(a.forward(x).isApprox(a.predict(x)));
  EXPECT_EQ(a.params().weights[0], b.params().weights[0]);
  EXPECT_NE(a.params().weights[0], c.params().weights[0]);
}

// Hand computation: from zero moments, one step moves each parameter by lr·g/(|g| + ε·…), i.e.
// by almost exactly lr against the sign of its gradient.
TEST(Adam, FirstStepAgainstAHandComputation) {
  MlpParams p;
  p.weights.push_back(Eigen::MatrixXf::Constant(1, 2, 1.0f));
  p.biases.push_back(Eigen::VectorXf::Constant(1, 0.5f));
  MlpParams g = p.zeros_like();
  g.weights[0] << 0.2f, -4.0f;
  g.biases[0] << 1e-3f;
  Adam adam(p, AdamConfig{0.01f, 0.9f, 0.999f, 1e-8f});
  adam.step(p, g);
  // m̂ = g and v̂ = g² after bias correction: Δ = −lr · g / (|g| + ε).
  EXPECT_NEAR(p.weights[0](0, 0), 1.0f - 0.01f * 0.2f / (0.2f + 1e-8f), 1e-6);
  EXPECT_NEAR(p.weights[0](0, 1), 1.0f + 0.01f, 1e-6);
  EXPECT_NEAR(p.biases[0](0), 0.5f - 0.01f * 1e-3f / (1e-3f + 1e-8f), 1e-6);
  EXPECT_NEAR(adam.first_moment().weights[0](0, 1), 0.1f * -4.0f, 1e-6);
  EXPECT_NEAR(adam.second_moment().weights[0](0, 1), 0.001f * 16.0f, 1e-6);
  EXPECT_EQ(adam.steps(), 1);
}

TEST(Adam, FitsALinearMap) {
  // y = A x: a net without hidden layers trained by Adam reaches a small error.
  Mlp net(MlpShape{3, {}, 2}, 1);
  Adam adam(net.params(), AdamConfig{0.05f});
  Eigen::MatrixXf a(2, 3);
  a << 1, -2, 0.5, 0.3, 0.7, -1;
  MlpParams g = net.params().zeros_like();
  double last = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::MatrixXf x = Eigen::MatrixXf::Random(3, 16);
    const Eigen::MatrixXf y = a * x;
    const Eigen::MatrixXf out = net.forward(x);
    last = loss(out, y) / 16;
    net.backward((out - y) / 16.0f, g);
    adam.step(net.params(), g);
  }
  EXPECT_LT(last, 1e-3);
}
