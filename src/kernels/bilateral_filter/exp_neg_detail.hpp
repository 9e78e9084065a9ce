#pragma once
// What the vector exp_neg_exact paths share (exp_neg_exact.cpp, exp_neg_exact_fma.cpp): the
// constants, the double-precision exp on GCC's vector types, the rounding bracket and the
// scalar fix-up of unsure lanes. Internal to those two files.
#include <cmath>
#include <cstdint>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define HF_EXP_NEG_VECTOR 1
#else
#define HF_EXP_NEG_VECTOR 0
#endif

#if HF_EXP_NEG_VECTOR
namespace hf::fast::exp_neg_detail {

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

}  // namespace hf::fast::exp_neg_detail
#endif
