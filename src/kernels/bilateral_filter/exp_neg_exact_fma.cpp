// exp_neg_exact_fma: exp_neg_exact's AVX2 loop with the double exp's multiply-adds fused (FMA3).
// The results are the others' (exp_neg_exact.hpp): a double within 2^-33.5 of exp rounds the
// same way whatever its last bits, and fusing only drops roundings. Only the functions here are
// compiled for FMA (HF_TARGET_AVX2_FMA); the project forbids contraction everywhere else.
#include "kernels/bilateral_filter/exp_neg_exact.hpp"

#include "kernels/bilateral_filter/exp_neg_detail.hpp"

#if HF_EXP_NEG_VECTOR
#include "kernels/simd_dispatch.hpp"
#define HF_EXP_NEG_CHUNKS_TARGET HF_TARGET_AVX2_FMA
#define HF_EXP_NEG_CHUNKS_NAME exp_neg_chunks_fma
#include "kernels/bilateral_filter/exp_neg_avx2_chunks.hpp"

namespace hf::fast {
namespace exp_neg_detail {
namespace {

/// exp_double with every multiply-add fused (FMA3): the same reduction, polynomial and scaling,
/// each a * b + c rounded once instead of twice, so within the same bound of exp(x). Written
/// with intrinsics rather than by passing a fused multiply-add into exp_double: code compiled
/// for FMA cannot be inlined into that template, which is compiled for the baseline target.
HF_TARGET_AVX2_FMA __attribute__((always_inline)) inline __m256d exp_double_fma(const __m256d& x) {
  const __m256d shift = _mm256_set1_pd(kRoundShift);
  const __m256d shifted = _mm256_fmadd_pd(x, _mm256_set1_pd(kLog2e), shift);
  const __m256d k = _mm256_sub_pd(shifted, shift);
  const __m256d r = _mm256_fnmadd_pd(k, _mm256_set1_pd(kLn2Lo), _mm256_fnmadd_pd(k, _mm256_set1_pd(kLn2Hi), x));
  const __m256d r2 = _mm256_mul_pd(r, r), r4 = _mm256_mul_pd(r2, r2);
#define HF_EXP_LINE(i) _mm256_fmadd_pd(r, _mm256_set1_pd(kExpPoly[i + 1]), _mm256_set1_pd(kExpPoly[i]))
  const __m256d p01 = HF_EXP_LINE(0), p23 = HF_EXP_LINE(2), p45 = HF_EXP_LINE(4), p67 = HF_EXP_LINE(6);
#undef HF_EXP_LINE
  const __m256d p = _mm256_fmadd_pd(_mm256_fmadd_pd(p67, r2, p45), r4, _mm256_fmadd_pd(p23, r2, p01));
  const __m256i bits = _mm256_slli_epi64(_mm256_add_epi64(_mm256_castpd_si256(shifted), _mm256_set1_epi64x(1023)), 52);
  return _mm256_mul_pd(p, _mm256_castsi256_pd(bits));
}

struct FusedExp {
  HF_TARGET_AVX2_FMA __attribute__((always_inline)) __m256d operator()(const __m256d& x) const { return exp_double_fma(x); }
};

}  // namespace
}  // namespace exp_neg_detail

HF_TARGET_AVX2_FMA void exp_neg_exact_fma(const float* u, float* out, int n) {
  exp_neg_detail::exp_neg_chunks_fma(u, out, n, exp_neg_detail::FusedExp{});
}

}  // namespace hf::fast

#else

namespace hf::fast {
void exp_neg_exact_fma(const float* u, float* out, int n) { exp_neg_exact(u, out, n); }
}  // namespace hf::fast

#endif
