#pragma once
// Our C-simulation hls_math.h (docs/csim.md): the hls:: math functions the kernels call. The
// float / double versions are the C library's (Vitis's C-simulation results can differ from
// them in the last ulp for exp). hls::sqrt of an ap_fixed / ap_ufixed returns the same type: the
// true square root truncated to that type's resolution (floor(sqrt(x) * 2^F) * 2^-F), 0 for a
// negative input.
#include <cmath>
#include <cstdlib>

#include "ap_fixed.h"

namespace hls {

inline float sqrt(float x) { return std::sqrt(x); }
inline double sqrt(double x) { return std::sqrt(x); }
inline float sqrtf(float x) { return std::sqrt(x); }
inline float exp(float x) { return std::exp(x); }
inline double exp(double x) { return std::exp(x); }
inline float expf(float x) { return std::exp(x); }
inline float fabs(float x) { return std::fabs(x); }
inline double fabs(double x) { return std::fabs(x); }
inline float fabsf(float x) { return std::fabs(x); }
inline float abs(float x) { return std::fabs(x); }
inline double abs(double x) { return std::fabs(x); }
inline int abs(int x) { return std::abs(x); }
inline float floor(float x) { return std::floor(x); }
inline double floor(double x) { return std::floor(x); }
inline float floorf(float x) { return std::floor(x); }
inline float ceil(float x) { return std::ceil(x); }
inline double ceil(double x) { return std::ceil(x); }

}  // namespace hls

namespace hf {
namespace csim {

/// floor(sqrt(n)) for a 128-bit n: a floating estimate, then exact integer correction.
inline hf::csim::u128 isqrt(hf::csim::u128 n) {
  using hf::csim::u128;
  if (n == 0) return 0;
  if ((n >> 64) == 0) {
    const uint64_t m = uint64_t(n);
    uint64_t r = uint64_t(std::sqrt(double(m)));
    while (r > 0 && u128(r) * r > m) --r;
    while (u128(r + 1) * (r + 1) <= m) ++r;
    return r;
  }
  u128 r = u128(std::sqrt(static_cast<long double>(n)));
  if (r > u128(UINT64_MAX)) r = UINT64_MAX;  // floor(sqrt(n)) < 2^64 for n < 2^128
  while (r * r > n) --r;
  while (r < u128(UINT64_MAX) && (r + 1) * (r + 1) <= n) ++r;
  return r;
}

}  // namespace csim
}  // namespace hf

namespace hls {

/// Square root in the argument's type, truncated to its resolution: raw = floor(sqrt(V * 2^F)).
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
ap_fixed_base<W, I, S, Q, O, N> sqrt(const ap_fixed_base<W, I, S, Q, O, N>& x) {
  constexpr int F = W - I;
  static_assert(W + (F > 0 ? F : 0) <= 128, "hlsfusion csim: hls::sqrt needs W + F <= 128");
  using hf::csim::u128;
  using T = ap_fixed_base<W, I, S, Q, O, N>;
  if (x.V <= 0) return T();
  u128 n = u128(x.V);
  HF_CSIM_IF_CONSTEXPR(F > 0)
    n <<= F;
  else HF_CSIM_IF_CONSTEXPR(F < 0)
    n = -F >= 128 ? u128(0) : u128(n >> -F);  // floor(sqrt(floor(y))) == floor(sqrt(y))
  // The root of a value that fits W bits fits W bits (sqrt(y) <= y for y >= 1, < 1 otherwise
  // with F >= 0), so setting the raw bits is exact.
  return T::from_raw(typename T::raw_type(hf::csim::isqrt(n)));
}

/// |x| in x's type (for the most negative value this is x's overflow mode applied to -x).
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
ap_fixed_base<W, I, S, Q, O, N> abs(const ap_fixed_base<W, I, S, Q, O, N>& x) {
  using T = ap_fixed_base<W, I, S, Q, O, N>;
  return x.is_neg() ? T(-x) : x;
}
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
ap_fixed_base<W, I, S, Q, O, N> fabs(const ap_fixed_base<W, I, S, Q, O, N>& x) {
  return hls::abs(x);
}

}  // namespace hls
