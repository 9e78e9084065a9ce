// exp(-u) equal to std::exp(float), several arguments per instruction (exp_neg_exact.hpp says
// why the results are the library's). The double-precision exp is written once, on GCC's vector
// types (__m128d and __m256d take + - * directly), and runs two vectors at a time: SSE2 four
// arguments per step, AVX2 eight. Lanes whose float rounding is not certain are recomputed by
// std::exp after each chunk, outside the vector loop.
#include "kernels/bilateral_filter/exp_neg_exact.hpp"

#include <cmath>
#include <cstdint>

#include "kernels/simd_dispatch.hpp"

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define HF_EXP_NEG_VECTOR 1
#else
#define HF_EXP_NEG_VECTOR 0
#endif

namespace hf::fast {

#if HF_EXP_NEG_VECTOR
namespace exp_neg_detail {

constexpr double kLog2e = 1.4426950408889634;          // 1 / ln 2
constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2's leading 32 bits (fdlibm): k ln2_hi is exact
constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
constexpr double kRoundShift = 0x1.8p52;               // x + 1.5 2^52 - 1.5 2^52: x rounded to an integer
constexpr double kMaxU = 105.0;                        // exp(-105) < 2^-151 rounds to 0, as the library's does
constexpr double kMargin = 0x1p-30;                    // the library's double lies within this of exp (relative)
constexpr int kChunk = 256;                            // arguments per pass (the unsure bits fit on the stack)

/// exp(x) in double for x in [-105, 0], within ~2^-37 relative: x = k ln2 + r, |r| <= ln2 / 2
/// (a little more at a tie), e^r by Taylor to degree 9 (truncation < 7e-12) in Estrin's order
/// (short dependency chains), 2^k from the rounded value's low bits (k + 1023 in [871, 1023]).
/// D is __m128d or __m256d, passed by reference: compiled without AVX, this template may not take
/// or return an __m256d by value (clang refuses, GCC warns), and it is always inlined into the
/// entry points anyway.
template <class D>
__attribute__((always_inline)) inline void exp_double(const D& x, D& y) {
  typedef long long L __attribute__((vector_size(sizeof(D))));
  const D shifted = x * kLog2e + kRoundShift;
  const D k = shifted - kRoundShift;
  const D r = (x - k * kLn2Hi) - k * kLn2Lo;
  const D r2 = r * r, r4 = r2 * r2;
  const D p01 = r + 1.0, p23 = r * (1.0 / 6.0) + 0.5;
  const D p45 = r * (1.0 / 120.0) + 1.0 / 24.0, p67 = r * (1.0 / 5040.0) + 1.0 / 720.0;
  const D p89 = r * (1.0 / 362880.0) + 1.0 / 40320.0;
  const D p0_3 = p23 * r2 + p01, p4_7 = p67 * r2 + p45;
  const D p = (p89 * r4 + p4_7) * r4 + p0_3;
  const L bits = ((L)shifted + 1023) << 52;  // a vector cast: the same bits, as integers
  y = p * (D)bits;
}

/// The two ends of y (1 -+ kMargin), to be rounded to float: the lane is sure where both agree.
template <class D>
__attribute__((always_inline)) inline void bracket(const D& y, D& lo, D& hi) {
  lo = y - y * kMargin;
  hi = y + y * kMargin;
}

/// Recomputes the arguments whose bit is set in unsure (bit k: argument k of the chunk).
inline void fix_unsure(const float* u, float* out, const uint32_t* unsure, int m) {
  for (int w = 0; w * 32 < m; ++w)
    for (uint32_t bits = unsure[w]; bits != 0; bits &= bits - 1) {
      const int k = 32 * w + __builtin_ctz(bits);
      out[k] = std::exp(-u[k]);
    }
}

}  // namespace exp_neg_detail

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

HF_TARGET_AVX2 void exp_neg_exact_avx2(const float* u, float* out, int n) {
  using namespace exp_neg_detail;
  const __m256d min_x = _mm256_set1_pd(-kMaxU);
  for (int c = 0; c < n; c += kChunk) {
    const int m = n - c < kChunk ? n - c : kChunk;
    uint32_t unsure[kChunk / 32] = {};
    int k = 0;
    for (; k + 8 <= m; k += 8) {
      const __m256 uf = _mm256_loadu_ps(u + c + k);
      const __m256d a = _mm256_max_pd(-_mm256_cvtps_pd(_mm256_castps256_ps128(uf)), min_x);
      const __m256d b = _mm256_max_pd(-_mm256_cvtps_pd(_mm256_extractf128_ps(uf, 1)), min_x);
      __m256d ya, yb, alo, ahi, blo, bhi;
      exp_double(a, ya);
      exp_double(b, yb);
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

#else

void exp_neg_exact(const float* u, float* out, int n) {
  for (int k = 0; k < n; ++k) out[k] = std::exp(-u[k]);
}
void exp_neg_exact_avx2(const float* u, float* out, int n) { exp_neg_exact(u, out, n); }

#endif

}  // namespace hf::fast
