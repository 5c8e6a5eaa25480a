#include "kernels.hpp"

#include "team.hpp"

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace tsd::learning::kernels {

namespace {

Isa detect() {
  Isa best = Isa::kScalar;
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) best = Isa::kAvx2;
  if (best == Isa::kAvx2 && __builtin_cpu_supports("avx512f")) best = Isa::kAvx512;
#endif
  if (const char* want = std::getenv("TSD_ISA")) {
    Isa asked = best;
    if (std::strcmp(want, "scalar") == 0) asked = Isa::kScalar;
    if (std::strcmp(want, "avx2") == 0) asked = Isa::kAvx2;
    best = std::min(best, asked);
  }
  return best;
}

struct Table {
  detail::GemmColumns gemm_columns;
  detail::RowSums row_sums;
  detail::Adam adam;
};

Table table_for(Isa isa) {
  switch (isa) {
#if defined(__x86_64__)
    case Isa::kAvx512:
      return {detail::gemm_columns_avx512, detail::row_sums_avx512, detail::adam_avx512};
    case Isa::kAvx2:
      return {detail::gemm_columns_avx2, detail::row_sums_avx2, detail::adam_avx2};
#endif
    default:
      return {detail::gemm_columns_scalar, detail::row_sums_scalar, detail::adam_scalar};
  }
}

Isa& active() {
  static Isa isa = detected_isa();
  return isa;
}

Table& table() {
  static Table t = table_for(active());
  return t;
}

/// Products smaller than this many multiply-adds run on one thread: waking a second costs more.
constexpr double kMinParallelMacs = 1 << 18;
/// Columns are split in multiples of this (every kernel's column block divides it).
constexpr int kColumnGrain = 12;

}  // namespace

Isa detected_isa() {
  static const Isa isa = detect();
  return isa;
}

Isa active_isa() {
  return active();
}

void use_isa(Isa isa) {
  assert(isa <= detected_isa());
  active() = isa;
  table() = table_for(isa);
}

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::kAvx512:
      return "avx512";
    case Isa::kAvx2:
      return "avx2";
    default:
      return "scalar";
  }
}

void gemm(const Gemm& g, int threads) {
  assert(g.m >= 1 && g.n >= 1 && g.k >= 0);
  const detail::GemmColumns run = table().gemm_columns;
  const double macs = static_cast<double>(g.m) * g.n * g.k;
  const int blocks = (g.n + kColumnGrain - 1) / kColumnGrain;
  if (threads <= 1 || blocks <= 1 || macs < kMinParallelMacs) {
    thread_local std::vector<float> pack;
    pack.resize(static_cast<std::size_t>(g.k) * 16 + 16);
    run(g, 0, g.n, pack.data());
    return;
  }
  // One chunk per column block: whichever thread is free takes the next.
  run_chunks(blocks, threads, [&](int chunk) {
    thread_local std::vector<float> pack;
    pack.resize(static_cast<std::size_t>(g.k) * 16 + 16);
    const int begin = chunk * kColumnGrain;
    run(g, begin, std::min(g.n, begin + kColumnGrain), pack.data());
  });
}

FlushSubnormals::FlushSubnormals() {
#if defined(__x86_64__)
  saved_ = _mm_getcsr();
  _mm_setcsr(saved_ | 0x8040u);  // FTZ (bit 15) and DAZ (bit 6)
#endif
}

FlushSubnormals::~FlushSubnormals() {
#if defined(__x86_64__)
  _mm_setcsr(saved_);
#endif
}

void row_sums(int m, int n, const float* a, int lda, float* out) {
  table().row_sums(m, n, a, lda, out);
}

namespace {

/// Calls fn(begin, end) on up to `threads` threads for contiguous shares of [0, n), each a
/// whole number of 64-byte lines but the last (one thread below `min_n`). The workers round
/// and flush as the caller does.
template <typename Fn>
void for_ranges(int n, int threads, int min_n, const Fn& fn) {
  if (threads <= 1 || n < min_n) {
    fn(0, n);
    return;
  }
  // Chunks of whole 64-byte lines (the last takes the rest), a few per thread.
  const int chunks = 4 * threads;
  const long lines = n / 16;
  run_chunks(chunks, threads, [&](int c) {
    const int begin = static_cast<int>(lines * c / chunks * 16);
    const int end = c + 1 == chunks ? n : static_cast<int>(lines * (c + 1) / chunks * 16);
    if (begin < end) fn(begin, end);
  });
}

}  // namespace

void adam(int n, float* p, const float* g, float* m, float* v, const AdamStep& s, int threads) {
  const detail::Adam run = table().adam;
  for_ranges(n, threads, 1 << 14, [&](int begin, int end) {
    run(end - begin, p + begin, g + begin, m + begin, v + begin, s);
  });
}

void blend(int n, float* x, const float* y, float tau, int threads) {
  const float keep = 1.0f - tau;
  for_ranges(n, threads, 1 << 15, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) x[i] = keep * x[i] + tau * y[i];
  });
}

void transpose(int m, int n, const float* a, int lda, float* out) {
  auto at = [&](int i, int j) { return a[i + static_cast<std::ptrdiff_t>(j) * lda]; };
  auto to = [&](int i, int j) -> float& { return out[j + static_cast<std::ptrdiff_t>(i) * n]; };
  int i0 = 0;
#if defined(__x86_64__)
  // 16 rows at a time, 4 × 4 blocks through SSE registers (every x86-64 has SSE): each cache
  // line read or written is used whole before it is left (the outputs' rows, 1 KB apart, would
  // otherwise fall into a few L1 sets). A copy: no rounding at all.
  for (; i0 + 16 <= m; i0 += 16) {
    int j0 = 0;
    for (; j0 + 4 <= n; j0 += 4) {
      for (int ib = i0; ib < i0 + 16; ib += 4) {
        const float* src = &a[ib + static_cast<std::ptrdiff_t>(j0) * lda];
        __m128 c0 = _mm_loadu_ps(src);
        __m128 c1 = _mm_loadu_ps(src + lda);
        __m128 c2 = _mm_loadu_ps(src + 2 * static_cast<std::ptrdiff_t>(lda));
        __m128 c3 = _mm_loadu_ps(src + 3 * static_cast<std::ptrdiff_t>(lda));
        _MM_TRANSPOSE4_PS(c0, c1, c2, c3);
        _mm_storeu_ps(&to(ib, j0), c0);
        _mm_storeu_ps(&to(ib + 1, j0), c1);
        _mm_storeu_ps(&to(ib + 2, j0), c2);
        _mm_storeu_ps(&to(ib + 3, j0), c3);
      }
    }
    for (; j0 < n; ++j0) {
      for (int i = i0; i < i0 + 16; ++i) to(i, j0) = at(i, j0);
    }
  }
#endif
  for (; i0 < m; ++i0) {
    for (int j = 0; j < n; ++j) to(i0, j) = at(i0, j);
  }
}

namespace detail {

float epilogue(const Gemm& g, int i, int j, float acc) {
  switch (g.epilogue) {
    case Epilogue::kBias:
      return acc + g.bias[i];
    case Epilogue::kBiasRelu: {
      const float x = acc + g.bias[i];
      return x > 0.0f ? x : 0.0f;
    }
    case Epilogue::kMask:
      return g.mask[i + static_cast<std::ptrdiff_t>(j) * g.ldmask] > 0.0f ? acc : 0.0f;
    default:
      return acc;
  }
}

void gemm_columns_scalar(const Gemm& g, int j_begin, int j_end, float* /*pack*/) {
  for (int j = j_begin; j < j_end; ++j) {
    for (int i = 0; i < g.m; ++i) {
      float acc = 0.0f;
      for (int p = 0; p < g.k; ++p) {
        const float bv = g.b_transposed ? g.b[j + static_cast<std::ptrdiff_t>(p) * g.ldb]
                                        : g.b[p + static_cast<std::ptrdiff_t>(j) * g.ldb];
        acc = std::fma(g.a[i + static_cast<std::ptrdiff_t>(p) * g.lda], bv, acc);
      }
      g.c[i + static_cast<std::ptrdiff_t>(j) * g.ldc] = epilogue(g, i, j, acc);
    }
  }
}

void adam_scalar(int n, float* p, const float* g, float* m, float* v, const AdamStep& s) {
  const float one_minus_b1 = 1.0f - s.beta1;
  const float one_minus_b2 = 1.0f - s.beta2;
  for (int i = 0; i < n; ++i) {
    m[i] = s.beta1 * m[i] + one_minus_b1 * g[i];
    v[i] = s.beta2 * v[i] + one_minus_b2 * (g[i] * g[i]);
    p[i] = p[i] - (s.step_size * m[i]) / (std::sqrt(v[i]) * s.inv_sqrt_c2 + s.epsilon);
  }
}

void row_sums_scalar(int m, int n, const float* a, int lda, float* out) {
  for (int i = 0; i < m; ++i) {
    float s = 0.0f;
    for (int j = 0; j < n; ++j) s += a[i + static_cast<std::ptrdiff_t>(j) * lda];
    out[i] = s;
  }
}

}  // namespace detail

}  // namespace tsd::learning::kernels
