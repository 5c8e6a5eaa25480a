#pragma once
// The learner's numeric kernels: matrix products with a fused epilogue, row sums, transposes.
//
// Every result element is computed in one fixed order whatever the CPU and the thread count:
// C(i, j) is a chain of fused multiply-adds over p = 0, 1, …, k − 1 starting from zero, then the
// epilogue. The kernels vectorise across independent outputs (rows of C) and never across the
// sum, so the AVX-512, AVX2+FMA and scalar paths give the same bits, and so does any split of
// the columns over threads. That is what makes training reproducible bit for bit across
// machines (docs/performance.md, "Vector units").

#include <cstdint>

namespace tsd::learning::kernels {

/// Instruction sets with a kernel, chosen at run time from what the CPU reports.
enum class Isa : std::uint8_t { kScalar, kAvx2, kAvx512 };

/// The best set this CPU runs ("TSD_ISA=scalar|avx2|avx512" in the environment lowers it).
Isa detected_isa();
/// The set the kernels use now (initially detected_isa()).
Isa active_isa();
/// Uses `isa` from now on (tests and benchmarks compare the paths). Precondition: isa ≤
/// detected_isa(). Not thread-safe against running kernels.
void use_isa(Isa isa);
/// "scalar", "avx2" or "avx512".
const char* isa_name(Isa isa);

/// What is done to each accumulated element before it is stored.
enum class Epilogue : std::uint8_t {
  kStore,     ///< C = acc
  kBias,      ///< C = acc + bias(i)
  kBiasRelu,  ///< C = max(acc + bias(i), 0), as (x > 0 ? x : 0)
  kMask,      ///< C = mask(i, j) > 0 ? acc : 0 (ReLU's gradient gate)
};

/// C[m × n] = A[m × k] · op(B)[k × n], every matrix column-major. op(B)(p, j) is b[p + j·ldb]
/// or, when b_transposed, b[j + p·ldb]. Preconditions: m, n ≥ 1, k ≥ 0, C does not overlap an
/// input, bias has m entries (kBias, kBiasRelu), mask is m × n with leading dimension ldmask.
struct Gemm {
  int m = 0;
  int n = 0;
  int k = 0;
  const float* a = nullptr;
  int lda = 0;
  const float* b = nullptr;
  int ldb = 0;
  bool b_transposed = false;
  float* c = nullptr;
  int ldc = 0;
  Epilogue epilogue = Epilogue::kStore;
  const float* bias = nullptr;
  const float* mask = nullptr;
  int ldmask = 0;
};

/// Runs `g`, its column blocks shared by up to `threads` threads (team.hpp) when it is large
/// enough to gain; the result does not depend on `threads`.
void gemm(const Gemm& g, int threads = 1);

/// out(i) = Σ_j a(i, j) for a column-major [m × n] matrix, summed in order j = 0, 1, ….
void row_sums(int m, int n, const float* a, int lda, float* out);

/// out[n × m] = a[m × n]ᵀ, both column-major (out's leading dimension n).
void transpose(int m, int n, const float* a, int lda, float* out);

/// One Adam step's constants, its bias corrections folded into two numbers: the step
/// size lr / (1 − β₁ᵗ) and 1 / √(1 − β₂ᵗ).
struct AdamStep {
  float beta1;
  float beta2;
  float step_size;    ///< lr / (1 − β₁ᵗ)
  float inv_sqrt_c2;  ///< 1 / √(1 − β₂ᵗ)
  float epsilon;
};
/// For every i < n, in this order of rounded operations:
/// m = β₁·m + (1 − β₁)·g; v = β₂·v + (1 − β₂)·(g·g); p = p − (step·m) / (√v · inv_sqrt_c2 + ε).
/// (One division and one square root per parameter: they, not memory, bound the step.)
/// Split over up to `threads` threads for large n; the result does not depend on `threads`.
void adam(int n, float* p, const float* g, float* m, float* v, const AdamStep& s, int threads = 1);

/// x = (1 − τ)·x + τ·y for i < n, as rounded operations in this order (a moving average of
/// weights), split over up to `threads` threads for large n.
void blend(int n, float* x, const float* y, float tau, int threads = 1);

/// While alive, this thread's float arithmetic treats subnormal inputs and results as zero
/// (x86 MXCSR DAZ and FTZ; nothing elsewhere). Adam's moments of a parameter whose gradient is 0
/// (a dead ReLU unit) decay through the subnormal range for thousands of steps, where every
/// operation on them costs about a hundred times more.
class FlushSubnormals {
 public:
  FlushSubnormals();
  ~FlushSubnormals();
  FlushSubnormals(const FlushSubnormals&) = delete;
  FlushSubnormals& operator=(const FlushSubnormals&) = delete;

 private:
  unsigned saved_ = 0;
};

namespace detail {
/// One instruction set's product of columns [j_begin, j_end) of `g`; `pack` holds k × 16
/// floats.
using GemmColumns = void (*)(const Gemm& g, int j_begin, int j_end, float* pack);
using RowSums = void (*)(int m, int n, const float* a, int lda, float* out);
using Adam = void (*)(int n, float* p, const float* g, float* m, float* v, const AdamStep& s);
void gemm_columns_scalar(const Gemm& g, int j_begin, int j_end, float* pack);
void row_sums_scalar(int m, int n, const float* a, int lda, float* out);
void adam_scalar(int n, float* p, const float* g, float* m, float* v, const AdamStep& s);
#if defined(__x86_64__)
void gemm_columns_avx2(const Gemm& g, int j_begin, int j_end, float* pack);
void row_sums_avx2(int m, int n, const float* a, int lda, float* out);
void adam_avx2(int n, float* p, const float* g, float* m, float* v, const AdamStep& s);
void gemm_columns_avx512(const Gemm& g, int j_begin, int j_end, float* pack);
void row_sums_avx512(int m, int n, const float* a, int lda, float* out);
void adam_avx512(int n, float* p, const float* g, float* m, float* v, const AdamStep& s);
#endif
}  // namespace detail

}  // namespace tsd::learning::kernels
