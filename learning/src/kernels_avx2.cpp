// The AVX2 + FMA kernels (built with -mavx2 -mfma; called only when the CPU has both). The same
// arithmetic as kernels_avx512.cpp, eight lanes at a time; only intrinsics and file-local code
// (see there why).

#include <immintrin.h>

#include "kernels.hpp"

namespace tsd::learning::kernels::detail {

namespace {

constexpr long kLanes = 8;  // long: lane offsets are pointer offsets

template <int NR>
inline void pack_b(const Gemm& g, int j0, float* pack) {
  if (!g.b_transposed) {
    const float* col = g.b + static_cast<long>(j0) * g.ldb;
    const long ldb = g.ldb;
    for (int p = 0; p < g.k; ++p) {
#pragma GCC unroll 16
      for (int j = 0; j < NR; ++j) pack[p * NR + j] = col[p + j * ldb];
    }
  } else {
    for (int p = 0; p < g.k; ++p) {
      const float* row = g.b + static_cast<long>(p) * g.ldb + j0;
      for (int j = 0; j < NR; ++j) pack[p * NR + j] = row[j];
    }
  }
}

/// Lanes below `rows` set (all when rows ≥ 8, none when rows ≤ 0).
inline __m256i lanes(int rows) {
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(rows), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}

template <bool Masked>
inline __m256 load(const float* p, __m256i mask) {
  if constexpr (Masked) {
    return _mm256_maskload_ps(p, mask);
  } else {
    return _mm256_loadu_ps(p);
  }
}

template <bool Masked>
inline void store(float* p, __m256i mask, __m256 x) {
  if constexpr (Masked) {
    _mm256_maskstore_ps(p, mask, x);
  } else {
    _mm256_storeu_ps(p, x);
  }
}

/// x where gate > 0, else 0 (as the scalar gate > 0 ? x : 0).
inline __m256 gate(__m256 x, __m256 by) {
  return _mm256_and_ps(x, _mm256_cmp_ps(by, _mm256_setzero_ps(), _CMP_GT_OQ));
}

template <int MV, int NR, bool Masked>
inline void tile(const Gemm& g, int i0, int rows, int j0, const float* pack) {
  __m256i mask[MV];
#pragma GCC unroll 16
  for (int v = 0; v < MV; ++v) mask[v] = lanes(rows - v * kLanes);
  __m256 acc[MV][NR];
#pragma GCC unroll 16
  for (int v = 0; v < MV; ++v) {
#pragma GCC unroll 16
    for (int j = 0; j < NR; ++j) acc[v][j] = _mm256_setzero_ps();
  }
  const float* ap = g.a + i0;
  const long lda = g.lda;
  const int k = g.k;
  for (int p = 0; p < k; ++p, ap += lda, pack += NR) {
    __m256 av[MV];
#pragma GCC unroll 16
    for (int v = 0; v < MV; ++v) av[v] = load<Masked>(ap + v * kLanes, mask[v]);
#pragma GCC unroll 16
    for (int j = 0; j < NR; ++j) {
      const __m256 bj = _mm256_broadcast_ss(pack + j);
#pragma GCC unroll 16
      for (int v = 0; v < MV; ++v) acc[v][j] = _mm256_fmadd_ps(av[v], bj, acc[v][j]);
    }
  }
  const Epilogue epilogue = g.epilogue;
#pragma GCC unroll 16
  for (int v = 0; v < MV; ++v) {
    if (Masked && rows - v * kLanes <= 0) continue;
    const int i = i0 + v * kLanes;
    __m256 bias = _mm256_setzero_ps();
    if (epilogue == Epilogue::kBias || epilogue == Epilogue::kBiasRelu) {
      bias = load<Masked>(g.bias + i, mask[v]);
    }
#pragma GCC unroll 16
    for (int j = 0; j < NR; ++j) {
      __m256 x = acc[v][j];
      if (epilogue == Epilogue::kBias) {
        x = _mm256_add_ps(x, bias);
      } else if (epilogue == Epilogue::kBiasRelu) {
        x = _mm256_add_ps(x, bias);
        x = gate(x, x);
      } else if (epilogue == Epilogue::kMask) {
        x = gate(x, load<Masked>(g.mask + i + static_cast<long>(j0 + j) * g.ldmask, mask[v]));
      }
      store<Masked>(g.c + i + static_cast<long>(j0 + j) * g.ldc, mask[v], x);
    }
  }
}

/// The last rows, fewer than MV vectors: a tile of just the vectors they need.
template <int MV, int NR>
void tail(const Gemm& g, int i0, int rows, int j0, const float* pack) {
  if constexpr (MV > 1) {
    if (rows <= (MV - 1) * kLanes) {
      tail<MV - 1, NR>(g, i0, rows, j0, pack);
      return;
    }
  }
  tile<MV, NR, true>(g, i0, rows, j0, pack);
}

template <int MV, int NR>
void block(const Gemm& g, int j0, float* pack) {
  pack_b<NR>(g, j0, pack);
  constexpr int kRows = MV * kLanes;
  int i0 = 0;
  for (; i0 + kRows <= g.m; i0 += kRows) tile<MV, NR, false>(g, i0, kRows, j0, pack);
  if (i0 < g.m) tail<MV, NR>(g, i0, g.m - i0, j0, pack);
}

}  // namespace

void gemm_columns_avx2(const Gemm& g, int j_begin, int j_end, float* pack) {
  int j = j_begin;
  for (; j + 6 <= j_end; j += 6) block<2, 6>(g, j, pack);
  switch (j_end - j) {
    case 5:
      block<2, 5>(g, j, pack);
      break;
    case 4:
      block<2, 4>(g, j, pack);
      break;
    case 3:
      block<2, 3>(g, j, pack);
      break;
    case 2:
      block<4, 2>(g, j, pack);
      break;
    case 1:
      block<8, 1>(g, j, pack);
      break;
    default:
      break;
  }
}

void row_sums_avx2(int m, int n, const float* a, int lda, float* out) {
  constexpr int kV = 12;
  for (int i0 = 0; i0 < m; i0 += kV * kLanes) {
    __m256i mask[kV];
    __m256 s[kV];
#pragma GCC unroll 16
    for (int v = 0; v < kV; ++v) {
      mask[v] = lanes(m - i0 - v * kLanes);
      s[v] = _mm256_setzero_ps();
    }
    for (int j = 0; j < n; ++j) {
      const float* col = a + static_cast<long>(j) * lda + i0;
#pragma GCC unroll 16
      for (int v = 0; v < kV; ++v) {
        s[v] = _mm256_add_ps(s[v], _mm256_maskload_ps(col + v * kLanes, mask[v]));
      }
    }
#pragma GCC unroll 16
    for (int v = 0; v < kV; ++v) _mm256_maskstore_ps(out + i0 + v * kLanes, mask[v], s[v]);
  }
}

void adam_avx2(int n, float* p, const float* g, float* m, float* v, const AdamStep& s) {
  const __m256 b1 = _mm256_set1_ps(s.beta1);
  const __m256 b2 = _mm256_set1_ps(s.beta2);
  const __m256 one_minus_b1 = _mm256_set1_ps(1.0f - s.beta1);
  const __m256 one_minus_b2 = _mm256_set1_ps(1.0f - s.beta2);
  const __m256 step_size = _mm256_set1_ps(s.step_size);
  const __m256 inv_sqrt_c2 = _mm256_set1_ps(s.inv_sqrt_c2);
  const __m256 eps = _mm256_set1_ps(s.epsilon);
  for (int i = 0; i < n; i += kLanes) {
    const __m256i mask = lanes(n - i);
    const __m256 gi = _mm256_maskload_ps(g + i, mask);
    const __m256 mi = _mm256_add_ps(_mm256_mul_ps(b1, _mm256_maskload_ps(m + i, mask)),
                                    _mm256_mul_ps(one_minus_b1, gi));
    const __m256 vi = _mm256_add_ps(_mm256_mul_ps(b2, _mm256_maskload_ps(v + i, mask)),
                                    _mm256_mul_ps(one_minus_b2, _mm256_mul_ps(gi, gi)));
    const __m256 step =
        _mm256_div_ps(_mm256_mul_ps(step_size, mi),
                      _mm256_add_ps(_mm256_mul_ps(_mm256_sqrt_ps(vi), inv_sqrt_c2), eps));
    _mm256_maskstore_ps(m + i, mask, mi);
    _mm256_maskstore_ps(v + i, mask, vi);
    _mm256_maskstore_ps(p + i, mask, _mm256_sub_ps(_mm256_maskload_ps(p + i, mask), step));
  }
}

}  // namespace tsd::learning::kernels::detail
