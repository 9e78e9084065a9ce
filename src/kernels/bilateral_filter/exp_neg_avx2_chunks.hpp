// exp_neg_exact's AVX2 loop, eight arguments per step, around a four-double exp given by the
// caller. Included once per target, not guarded: the includer defines HF_EXP_NEG_CHUNKS_TARGET
// (HF_TARGET_AVX2, or HF_TARGET_AVX2_FMA) and HF_EXP_NEG_CHUNKS_NAME, and gets a loop of that
// name compiled for that target, which inlines its exp (the two can share a unity-build file).
#include "kernels/bilateral_filter/exp_neg_detail.hpp"

#if !defined(HF_EXP_NEG_CHUNKS_TARGET) || !defined(HF_EXP_NEG_CHUNKS_NAME)
#error "define HF_EXP_NEG_CHUNKS_TARGET and HF_EXP_NEG_CHUNKS_NAME before including exp_neg_avx2_chunks.hpp"
#endif

#if HF_EXP_NEG_VECTOR
namespace hf::fast::exp_neg_detail {
namespace {

/// out[k] = std::exp(-u[k]) for k < n (exp_neg_exact.hpp), exp4(x) the double exp of four lanes.
template <class Exp>
HF_EXP_NEG_CHUNKS_TARGET __attribute__((always_inline)) inline void HF_EXP_NEG_CHUNKS_NAME(const float* u, float* out, int n, Exp exp4) {
  const __m256d min_x = _mm256_set1_pd(-kMaxU);
  for (int c = 0; c < n; c += kChunk) {
    const int m = n - c < kChunk ? n - c : kChunk;
    uint32_t unsure[kChunk / 32] = {};
    int k = 0;
    for (; k + 8 <= m; k += 8) {
      const __m256 uf = _mm256_loadu_ps(u + c + k);
      // max(-u, -105) in double; NaN becomes -105 here and is recomputed by std::exp below.
      const __m256d a = _mm256_max_pd(-_mm256_cvtps_pd(_mm256_castps256_ps128(uf)), min_x);
      const __m256d b = _mm256_max_pd(-_mm256_cvtps_pd(_mm256_extractf128_ps(uf, 1)), min_x);
      const __m256d ya = exp4(a), yb = exp4(b);
      __m256d alo, ahi, blo, bhi;
      bracket(ya, alo, ahi);
      bracket(yb, blo, bhi);
      const __m256 lo = _mm256_set_m128(_mm256_cvtpd_ps(blo), _mm256_cvtpd_ps(alo));
      const __m256 hi = _mm256_set_m128(_mm256_cvtpd_ps(bhi), _mm256_cvtpd_ps(ahi));
      const int bad = _mm256_movemask_ps(
          _mm256_or_ps(_mm256_cmp_ps(lo, hi, _CMP_NEQ_UQ), _mm256_cmp_ps(uf, uf, _CMP_UNORD_Q)));
      unsure[k >> 5] |= static_cast<uint32_t>(bad) << (k & 31);
      _mm256_storeu_ps(out + c + k, lo);
    }
    for (; k < m; ++k) out[c + k] = std::exp(-u[c + k]);
    fix_unsure(u + c, out + c, unsure, m);
  }
}

}  // namespace
}  // namespace hf::fast::exp_neg_detail
#endif

#undef HF_EXP_NEG_CHUNKS_TARGET
#undef HF_EXP_NEG_CHUNKS_NAME
