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

/// e^r ~ kExpPoly[0] + kExpPoly[1] r + ... + kExpPoly[7] r^7 on |r| <= 1.0001 ln2 / 2: the
/// degree-7 interpolant at the Chebyshev nodes of that interval, its coefficients rounded to
/// double, within 8.1e-11 (2^-33.5) relative by the interpolation error bound (5.5e-11 measured
/// over 8,001 points in 60-digit decimal arithmetic; both from scripts/exp_poly.py, which
/// computes the coefficients).
constexpr double kExpPoly[8] = {0x1.ffffffffa7011p-1, 0x1.fffffffff61ddp-1, 0x1.0000005c981fcp-1, 0x1.5555557e7777ep-3,
                                0x1.555464884204ep-5, 0x1.1110a6173845ep-7, 0x1.6da767a4988a9p-10, 0x1.a17e052cd2c8fp-13};

/// exp(x) in double for x in [-105, 0], within ~2^-33.5 relative: x = k ln2 + r, |r| <= ln2 / 2
/// (a little more at a tie), e^r by kExpPoly in Estrin's order (short dependency chains), 2^k
/// from the rounded value's low bits (k + 1023 in [871, 1023]).
/// D is __m128d or __m256d, passed by reference: compiled without AVX, this template may not take
/// or return an __m256d by value (clang refuses, GCC warns), and it is always inlined into the
/// entry points anyway.
template <class D>
__attribute__((always_inline)) inline void exp_double(const D& x, D& y) {
  typedef long long L __attribute__((vector_size(sizeof(D))));
  const double* c = kExpPoly;
  const D shifted = x * kLog2e + kRoundShift;
  const D k = shifted - kRoundShift;
  const D r = (x - k * kLn2Hi) - k * kLn2Lo;
  const D r2 = r * r, r4 = r2 * r2;
  const D p01 = r * c[1] + c[0], p23 = r * c[3] + c[2], p45 = r * c[5] + c[4], p67 = r * c[7] + c[6];
  const D p = (p67 * r2 + p45) * r4 + (p23 * r2 + p01);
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
