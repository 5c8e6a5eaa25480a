// The AVX-512 kernels (built with -mavx512f; called only when the CPU has it). Only intrinsics
// and code local to this file: an inline function shared with other files could be emitted here
// with AVX-512 instructions and picked by the linker for a CPU without them.

#include <immintrin.h>

#include "kernels.hpp"

namespace tsd::learning::kernels::detail {

namespace {

constexpr long kLanes = 16;  // long: lane offsets are pointer offsets

/// pack[p · NR + j] = op(B)(p, j0 + j): the column block read once, contiguously.
template <int NR>
inline void pack_b(const Gemm& g, int j0, float* pack) {
  if (!g.b_transposed) {
    // The block [k × NR] stored row by row is its transpose stored column by column.
    transpose(g.k, NR, g.b + static_cast<long>(j0) * g.ldb, g.ldb, pack);
  } else {
    for (int p = 0; p < g.k; ++p) {
      const float* row = g.b + static_cast<long>(p) * g.ldb + j0;
      for (int j = 0; j < NR; ++j) pack[p * NR + j] = row[j];
    }
  }
}

inline __mmask16 lanes(int rows) {
  if (rows >= kLanes) return 0xFFFF;
  return rows > 0 ? static_cast<__mmask16>((1u << rows) - 1u) : 0;
}

template <bool Masked>
inline __m512 load(const float* p, __mmask16 mask) {
  if constexpr (Masked) {
    return _mm512_maskz_loadu_ps(mask, p);
  } else {
    return _mm512_loadu_ps(p);
  }
}

template <bool Masked>
inline void store(float* p, __mmask16 mask, __m512 x) {
  if constexpr (Masked) {
    _mm512_mask_storeu_ps(p, mask, x);
  } else {
    _mm512_storeu_ps(p, x);
  }
}

/// x where gate > 0, else 0 (as the scalar gate > 0 ? x : 0).
inline __m512 gate(__m512 x, __m512 by) {
  return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(by, _mm512_setzero_ps(), _CMP_GT_OQ), x);
}

/// Rows [i0, i0 + rows) × columns [j0, j0 + NR) of C: MV vectors of rows, NR columns, all in
/// registers; one FMA chain per element over p in order. Masked: the tile's last rows.
template <int MV, int NR, bool Masked>
inline void tile(const Gemm& g, int i0, int rows, int j0, const float* pack) {
  __mmask16 mask[MV];
#pragma GCC unroll 16
  for (int v = 0; v < MV; ++v) mask[v] = lanes(rows - v * kLanes);
  __m512 acc[MV][NR];
#pragma GCC unroll 16
  for (int v = 0; v < MV; ++v) {
#pragma GCC unroll 16
    for (int j = 0; j < NR; ++j) acc[v][j] = _mm512_setzero_ps();
  }
  const float* ap = g.a + i0;
  const long lda = g.lda;
  const int k = g.k;
  for (int p = 0; p < k; ++p, ap += lda, pack += NR) {
    __m512 av[MV];
#pragma GCC unroll 16
    for (int v = 0; v < MV; ++v) av[v] = load<Masked>(ap + v * kLanes, mask[v]);
#pragma GCC unroll 16
    for (int j = 0; j < NR; ++j) {
      const __m512 bj = _mm512_set1_ps(pack[j]);
#pragma GCC unroll 16
      for (int v = 0; v < MV; ++v) acc[v][j] = _mm512_fmadd_ps(av[v], bj, acc[v][j]);
    }
  }
  const Epilogue epilogue = g.epilogue;
#pragma GCC unroll 16
  for (int v = 0; v < MV; ++v) {
    if (Masked && rows - v * kLanes <= 0) continue;
    const int i = i0 + v * kLanes;
    __m512 bias = _mm512_setzero_ps();
    if (epilogue == Epilogue::kBias || epilogue == Epilogue::kBiasRelu) {
      bias = load<Masked>(g.bias + i, mask[v]);
    }
#pragma GCC unroll 16
    for (int j = 0; j < NR; ++j) {
      __m512 x = acc[v][j];
      if (epilogue == Epilogue::kBias) {
        x = _mm512_add_ps(x, bias);
      } else if (epilogue == Epilogue::kBiasRelu) {
        x = _mm512_add_ps(x, bias);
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

void gemm_columns_avx512(const Gemm& g, int j_begin, int j_end, float* pack) {
  int j = j_begin;
  for (; j + 12 <= j_end; j += 12) block<2, 12>(g, j, pack);
  // The last columns: fewer columns, more rows per tile, so the chains stay independent.
  switch (j_end - j) {
    case 11:
      block<2, 11>(g, j, pack);
      break;
    case 10:
      block<2, 10>(g, j, pack);
      break;
    case 9:
      block<2, 9>(g, j, pack);
      break;
    case 8:
      block<2, 8>(g, j, pack);
      break;
    case 7:
      block<2, 7>(g, j, pack);
      break;
    case 6:
      block<2, 6>(g, j, pack);
      break;
    case 5:
      block<4, 5>(g, j, pack);
      break;
    case 4:
      block<4, 4>(g, j, pack);
      break;
    case 3:
      block<4, 3>(g, j, pack);
      break;
    case 2:
      block<4, 2>(g, j, pack);
      break;
    case 1:
      block<16, 1>(g, j, pack);
      break;  // a whole 256-wide layer per sweep
    default:
      break;
  }
}

void row_sums_avx512(int m, int n, const float* a, int lda, float* out) {
  int i0 = 0;
  // 256 rows per sweep (a 256-row column is read contiguously), then 16 at a time.
  constexpr int kV = 16;
  for (; i0 + kV * kLanes <= m; i0 += kV * kLanes) {
    __m512 s[kV];
#pragma GCC unroll 16
    for (int v = 0; v < kV; ++v) s[v] = _mm512_setzero_ps();
    for (int j = 0; j < n; ++j) {
      const float* col = a + static_cast<long>(j) * lda + i0;
#pragma GCC unroll 16
      for (int v = 0; v < kV; ++v) s[v] = _mm512_add_ps(s[v], _mm512_loadu_ps(col + v * kLanes));
    }
#pragma GCC unroll 16
    for (int v = 0; v < kV; ++v) _mm512_storeu_ps(out + i0 + v * kLanes, s[v]);
  }
  for (; i0 < m; i0 += kLanes) {
    const __mmask16 mask = lanes(m - i0);
    __m512 s = _mm512_setzero_ps();
    for (int j = 0; j < n; ++j) {
      s = _mm512_add_ps(s, _mm512_maskz_loadu_ps(mask, a + static_cast<long>(j) * lda + i0));
    }
    _mm512_mask_storeu_ps(out + i0, mask, s);
  }
}

void adam_avx512(int n, float* p, const float* g, float* m, float* v, const AdamStep& s) {
  const __m512 b1 = _mm512_set1_ps(s.beta1);
  const __m512 b2 = _mm512_set1_ps(s.beta2);
  const __m512 one_minus_b1 = _mm512_set1_ps(1.0f - s.beta1);
  const __m512 one_minus_b2 = _mm512_set1_ps(1.0f - s.beta2);
  const __m512 step_size = _mm512_set1_ps(s.step_size);
  const __m512 inv_sqrt_c2 = _mm512_set1_ps(s.inv_sqrt_c2);
  const __m512 eps = _mm512_set1_ps(s.epsilon);
  for (int i = 0; i < n; i += kLanes) {
    const __mmask16 mask = lanes(n - i);
    const __m512 gi = _mm512_maskz_loadu_ps(mask, g + i);
    const __m512 mi = _mm512_add_ps(_mm512_mul_ps(b1, _mm512_maskz_loadu_ps(mask, m + i)),
                                    _mm512_mul_ps(one_minus_b1, gi));
    const __m512 vi = _mm512_add_ps(_mm512_mul_ps(b2, _mm512_maskz_loadu_ps(mask, v + i)),
                                    _mm512_mul_ps(one_minus_b2, _mm512_mul_ps(gi, gi)));
    const __m512 step = _mm512_div_ps(
        _mm512_mul_ps(step_size, mi),
        _mm512_add_ps(_mm512_mul_ps(_mm512_maskz_sqrt_ps(mask, vi), inv_sqrt_c2), eps));
    _mm512_mask_storeu_ps(m + i, mask, mi);
    _mm512_mask_storeu_ps(v + i, mask, vi);
    _mm512_mask_storeu_ps(p + i, mask, _mm512_sub_ps(_mm512_maskz_loadu_ps(mask, p + i), step));
  }
}

}  // namespace tsd::learning::kernels::detail
