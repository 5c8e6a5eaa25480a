// The learner's kernels: right against a double-precision product, and the same bits on every
// instruction set and thread count (what makes training reproducible across machines).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "kernels.hpp"

using namespace tsd::learning::kernels;

namespace {

std::vector<Isa> isas() {
  std::vector<Isa> all{Isa::kScalar};
  if (detected_isa() >= Isa::kAvx2) all.push_back(Isa::kAvx2);
  if (detected_isa() >= Isa::kAvx512) all.push_back(Isa::kAvx512);
  return all;
}

/// Restores the detected set when a test ends.
struct IsaGuard {
  ~IsaGuard() { use_isa(detected_isa()); }
};

std::vector<float> random_floats(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

struct Case {
  int m, n, k;
  bool b_transposed;
  Epilogue epilogue;
  int pad;  // extra leading-dimension rows, so ld ≠ rows is covered
};

/// Runs `c` on the current instruction set and `threads`; returns C (m × n, ld m + pad).
std::vector<float> run(const Case& c, std::uint64_t seed, int threads, std::vector<double>* ref) {
  std::mt19937_64 rng(seed);
  const int lda = c.m + c.pad;
  const int ldb = (c.b_transposed ? c.n : c.k) + c.pad;
  const int ldc = c.m + c.pad;
  const std::vector<float> a = random_floats(static_cast<std::size_t>(lda) * c.k, rng);
  const std::vector<float> b =
      random_floats(static_cast<std::size_t>(ldb) * (c.b_transposed ? c.k : c.n), rng);
  const std::vector<float> bias = random_floats(static_cast<std::size_t>(c.m), rng);
  const std::vector<float> mask = random_floats(static_cast<std::size_t>(ldc) * c.n, rng);
  std::vector<float> out(static_cast<std::size_t>(ldc) * c.n, 7.0f);
  Gemm g{c.m,        c.n, c.k,        a.data(),    lda,         b.data(), ldb, c.b_transposed,
         out.data(), ldc, c.epilogue, bias.data(), mask.data(), ldc};
  gemm(g, threads);
  if (ref != nullptr) {
    ref->assign(out.size(), 7.0);
    for (int j = 0; j < c.n; ++j) {
      for (int i = 0; i < c.m; ++i) {
        double s = 0;
        for (int p = 0; p < c.k; ++p) {
          const float bv = c.b_transposed ? b[j + p * ldb] : b[p + j * ldb];
          s += static_cast<double>(a[i + p * lda]) * bv;
        }
        if (c.epilogue == Epilogue::kBias || c.epilogue == Epilogue::kBiasRelu) s += bias[i];
        if (c.epilogue == Epilogue::kBiasRelu) s = std::max(s, 0.0);
        if (c.epilogue == Epilogue::kMask && !(mask[i + j * ldc] > 0)) s = 0;
        (*ref)[i + j * ldc] = s;
      }
    }
  }
  return out;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {256, 64, 256, false, Epilogue::kBiasRelu, 0},  // a hidden layer, fast preset batch
      {8, 64, 256, false, Epilogue::kBias, 0},        // the output layer
      {256, 1, 18, false, Epilogue::kBiasRelu, 0},    // acting: one observation
      {256, 256, 64, true, Epilogue::kStore, 0},      // a weight gradient
      {256, 18, 64, true, Epilogue::kStore, 0},       // the first layer's weight gradient
      {256, 64, 8, false, Epilogue::kMask, 0},        // back through the output layer
      {37, 29, 41, false, Epilogue::kBiasRelu, 3},    // ragged everywhere
      {5, 13, 7, true, Epilogue::kMask, 1},          {1, 1, 1, false, Epilogue::kStore, 0},
      {33, 7, 0, false, Epilogue::kBias, 2},  // k = 0: bias only
  };
  return all;
}

}  // namespace

TEST(Kernels, GemmMatchesADoublePrecisionProduct) {
  IsaGuard guard;
  for (Isa isa : isas()) {
    use_isa(isa);
    for (const Case& c : cases()) {
      std::vector<double> ref;
      const std::vector<float> got = run(c, 11, 1, &ref);
      for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_NEAR(got[i], ref[i], 1e-5 * (1 + c.k))
            << isa_name(isa) << " m" << c.m << " n" << c.n << " k" << c.k << " at " << i;
      }
    }
  }
}

// The property the reproducibility of training rests on: every instruction set and every
// thread count gives the same bits as the scalar chain of fused multiply-adds.
TEST(Kernels, GemmGivesTheSameBitsOnEveryInstructionSetAndThreadCount) {
  IsaGuard guard;
  for (const Case& c : cases()) {
    use_isa(Isa::kScalar);
    const std::vector<float> want = run(c, 5, 1, nullptr);
    for (Isa isa : isas()) {
      use_isa(isa);
      for (int threads : {1, 2, 3}) {
        const std::vector<float> got = run(c, 5, threads, nullptr);
        EXPECT_EQ(0, std::memcmp(got.data(), want.data(), got.size() * sizeof(float)))
            << isa_name(isa) << " threads " << threads << " m" << c.m << " n" << c.n << " k" << c.k;
      }
    }
  }
}

TEST(Kernels, RowSumsAndTransposeAreExactOnEverySet) {
  IsaGuard guard;
  std::mt19937_64 rng(3);
  const int m = 45;
  const int n = 70;
  const int lda = 47;
  const std::vector<float> a = random_floats(static_cast<std::size_t>(lda) * n, rng);
  std::vector<float> want(m);
  for (int i = 0; i < m; ++i) {
    float s = 0;
    for (int j = 0; j < n; ++j) s += a[i + j * lda];
    want[i] = s;
  }
  for (Isa isa : isas()) {
    use_isa(isa);
    std::vector<float> got(m);
    row_sums(m, n, a.data(), lda, got.data());
    EXPECT_EQ(0, std::memcmp(got.data(), want.data(), m * sizeof(float))) << isa_name(isa);
  }
  std::vector<float> t(static_cast<std::size_t>(n) * m);
  transpose(m, n, a.data(), lda, t.data());
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) ASSERT_EQ(t[j + i * n], a[i + j * lda]);
  }
}

TEST(Kernels, AdamGivesTheSameBitsOnEverySetAndThreadCount) {
  IsaGuard guard;
  std::mt19937_64 rng(9);
  const int n = 40000 + 13;  // split over threads, with a ragged tail
  const std::vector<float> g0 = random_floats(n, rng);
  const std::vector<float> p0 = random_floats(n, rng);
  const AdamStep step{0.9f, 0.999f, 1e-3f / 0.1f, 1.0f / std::sqrt(0.001f), 1e-8f};
  std::vector<float> want_p;
  std::vector<float> want_m;
  for (Isa isa : isas()) {
    for (int threads : {1, 2, 3}) {
      use_isa(isa);
      std::vector<float> p = p0;
      std::vector<float> m(n, 0.01f);
      std::vector<float> v(n, 0.0004f);
      for (int t = 0; t < 3; ++t) adam(n, p.data(), g0.data(), m.data(), v.data(), step, threads);
      if (want_p.empty()) {
        want_p = p;
        want_m = m;
        // Against the formula in double: the same step to float rounding.
        double md = 0.01, vd = 0.0004, pd = p0[5];
        for (int t = 0; t < 3; ++t) {
          md = 0.9 * md + 0.1 * g0[5];
          vd = 0.999 * vd + 0.001 * g0[5] * g0[5];
          pd -= step.step_size * md / (std::sqrt(vd) * step.inv_sqrt_c2 + 1e-8);
        }
        EXPECT_NEAR(p[5], pd, 1e-5);
      }
      EXPECT_EQ(0, std::memcmp(p.data(), want_p.data(), n * sizeof(float)))
          << isa_name(isa) << threads;
      EXPECT_EQ(0, std::memcmp(m.data(), want_m.data(), n * sizeof(float)))
          << isa_name(isa) << threads;
    }
  }
}

TEST(Kernels, BlendIsTheSameForEveryThreadCount) {
  std::mt19937_64 rng(4);
  const int n = 70000 + 5;
  const std::vector<float> x0 = random_floats(n, rng);
  const std::vector<float> y = random_floats(n, rng);
  std::vector<float> want = x0;
  for (int i = 0; i < n; ++i) want[i] = (1.0f - 0.01f) * want[i] + 0.01f * y[i];
  for (int threads : {1, 2, 3}) {
    std::vector<float> x = x0;
    blend(n, x.data(), y.data(), 0.01f, threads);
    EXPECT_EQ(0, std::memcmp(x.data(), want.data(), n * sizeof(float))) << threads;
  }
}

// ReLU follows the scalar rule x > 0 ? x : 0 on every set: NaN, negatives and zeros give +0.
TEST(Kernels, ReluAndMaskTreatNanAndNegativeZeroAsTheScalarRule) {
  IsaGuard guard;
  const float nan = std::nanf("");
  const std::vector<float> a{1.0f, -1.0f, 0.0f, 1.0f};  // 4 × 1
  const std::vector<float> b{1.0f};
  const std::vector<float> bias{nan, 0.0f, -0.0f, 2.0f};
  for (Isa isa : isas()) {
    use_isa(isa);
    std::vector<float> c(4, 9.0f);
    Gemm g{
        4,           1,       1, a.data(), 4, b.data(), 1, false, c.data(), 4, Epilogue::kBiasRelu,
        bias.data(), nullptr, 0};
    gemm(g);
    EXPECT_EQ(c[0], 0.0f) << isa_name(isa);
    EXPECT_FALSE(std::signbit(c[1])) << isa_name(isa);
    EXPECT_FALSE(std::signbit(c[2])) << isa_name(isa);
    EXPECT_EQ(c[3], 3.0f) << isa_name(isa);
  }
}
