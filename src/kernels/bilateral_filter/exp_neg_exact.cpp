// exp(-u) equal to std::exp(float), several arguments per instruction (exp_neg_exact.hpp says
// why the results are the library's). The double-precision exp is written once, on GCC's vector
// types (__m128d and __m256d take + - * directly), and runs two vectors at a time: SSE2 four
// arguments per step, AVX2 eight. Lanes whose float rounding is not certain are recomputed by
// std::exp after each chunk, outside the vector loop.
#include "kernels/bilateral_filter/exp_neg_exact.hpp"

#include <cmath>
#include <cstdint>

#include "kernels/bilateral_filter/exp_neg_detail.hpp"
#include "kernels/simd_dispatch.hpp"

#if HF_EXP_NEG_VECTOR

namespace hf::fast {

void exp_neg_exact(const float* u, float* out, int n) {
  using namespace exp_neg_detail;
  const __m128d min_x = _mm_set1_pd(-kMaxU);
  for (int c = 0; c < n; c += kChunk) {
    const int m = n - c < kChunk ? n - c : kChunk;
    uint32_t unsure[kChunk / 32] = {};
    int k = 0;
    for (; k + 4 <= m; k += 4) {
      const __m128 uf = _mm_loadu_ps(u + c + k);
      // max(-u, -105) in double; NaN becomes -105 here and is recomputed by std::exp below.
      const __m128d a = _mm_max_pd(-_mm_cvtps_pd(uf), min_x);
      const __m128d b = _mm_max_pd(-_mm_cvtps_pd(_mm_movehl_ps(uf, uf)), min_x);
      __m128d ya, yb, alo, ahi, blo, bhi;
      exp_double(a, ya);
      exp_double(b, yb);
      bracket(ya, alo, ahi);
      bracket(yb, blo, bhi);
      const __m128 lo = _mm_movelh_ps(_mm_cvtpd_ps(alo), _mm_cvtpd_ps(blo));
      const __m128 hi = _mm_movelh_ps(_mm_cvtpd_ps(ahi), _mm_cvtpd_ps(bhi));
      const int bad = _mm_movemask_ps(_mm_or_ps(_mm_cmpneq_ps(lo, hi), _mm_cmpunord_ps(uf, uf)));
      unsure[k >> 5] |= static_cast<uint32_t>(bad) << (k & 31);
      _mm_storeu_ps(out + c + k, lo);
    }
    for (; k < m; ++k) out[c + k] = std::exp(-u[c + k]);
    fix_unsure(u + c, out + c, unsure, m);
  }
}

}  // namespace hf::fast

// The AVX2 loop, compiled for AVX2 (no FMA: exp_neg_exact_fma.cpp is the fused twin).
#define HF_EXP_NEG_CHUNKS_TARGET HF_TARGET_AVX2
#define HF_EXP_NEG_CHUNKS_NAME exp_neg_chunks_avx2
#include "kernels/bilateral_filter/exp_neg_avx2_chunks.hpp"

namespace hf::fast {
namespace exp_neg_detail {
namespace {
struct PlainExp {
  HF_TARGET_AVX2 __attribute__((always_inline)) __m256d operator()(const __m256d& x) const {
    __m256d y;
    exp_double(x, y);
    return y;
  }
};
}  // namespace
}  // namespace exp_neg_detail

HF_TARGET_AVX2 void exp_neg_exact_avx2(const float* u, float* out, int n) {
  exp_neg_detail::exp_neg_chunks_avx2(u, out, n, exp_neg_detail::PlainExp{});
}

}  // namespace hf::fast

#else

namespace hf::fast {

void exp_neg_exact(const float* u, float* out, int n) {
  for (int k = 0; k < n; ++k) out[k] = std::exp(-u[k]);
}
void exp_neg_exact_avx2(const float* u, float* out, int n) { exp_neg_exact(u, out, n); }

}  // namespace hf::fast

#endif
