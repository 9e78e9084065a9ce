#pragma once
// Shared core of our C-simulation ap_int / ap_fixed (src/hw/csim, docs/csim.md): the mode enums
// Vitis declares, the raw storage of a W-bit value, and the one quantise + overflow routine every
// conversion goes through. Everything is plain integer arithmetic on int64_t / __int128 so that
// C-simulating a frame costs about what the same arithmetic on C integers costs.
//
// A value of ap_fixed<W, I> is the integer V (W bits, two's complement when signed) times
// 2^-(W - I). Every conversion into a type (W, F = W - I, S, Q, O) is "multiply the exact
// source value by 2^F, quantise to an integer with Q, then fit into W bits with O"; the source
// is always an integer r times a power of two, so that is a shift by k = F_dst - F_src.
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

// `if constexpr` where the build is C++17 (our CMake build: a discarded branch is not even
// instantiated, which keeps -Wextra quiet about e.g. `unsigned < 0` on the branch a type never
// takes), a plain `if` on the same constant under C++14 (Vitis's front end): every branch here is
// well-formed for every type, so both mean the same.
#if __cplusplus >= 201703L
#define HF_CSIM_IF_CONSTEXPR(...) if constexpr (__VA_ARGS__)
#else
#define HF_CSIM_IF_CONSTEXPR(...) if (__VA_ARGS__)
#endif

// Quantisation and overflow modes, spelled and ordered as Vitis declares them (global namespace).
enum ap_q_mode { AP_RND, AP_RND_ZERO, AP_RND_MIN_INF, AP_RND_INF, AP_RND_CONV, AP_TRN, AP_TRN_ZERO };
enum ap_o_mode { AP_SAT, AP_SAT_ZERO, AP_SAT_SYM, AP_WRAP, AP_WRAP_SM };

typedef long long ap_slong;
typedef unsigned long long ap_ulong;

template <int W, bool S>
struct ap_int_base;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
struct ap_fixed_base;

namespace hf {
namespace csim {

__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

/// Bits, signedness and signed/unsigned twins of the four raw storage types.
template <class T>
struct raw_info;
template <>
struct raw_info<int64_t> {
  static constexpr int bits = 64;
  static constexpr bool sgn = true;
  using U = uint64_t;
  using S = int64_t;
};
template <>
struct raw_info<uint64_t> {
  static constexpr int bits = 64;
  static constexpr bool sgn = false;
  using U = uint64_t;
  using S = int64_t;
};
template <>
struct raw_info<i128> {
  static constexpr int bits = 128;
  static constexpr bool sgn = true;
  using U = u128;
  using S = i128;
};
template <>
struct raw_info<u128> {
  static constexpr int bits = 128;
  static constexpr bool sgn = false;
  using U = u128;
  using S = i128;
};

/// Raw storage of a W-bit value: one machine word up to 64 bits, two up to 128. The value is kept
/// canonical (sign-extended when signed, zero-extended when not), so raw values of different
/// types compare and convert as C integers.
template <int W, bool S>
struct storage {
  static_assert(W >= 1, "hlsfusion csim: bit width W must be >= 1");
  static_assert(W <= 128, "hlsfusion csim supports W <= 128");
  using type = std::conditional_t<(W <= 64), std::conditional_t<S, int64_t, uint64_t>,
                                  std::conditional_t<S, i128, u128>>;
};
template <int W, bool S>
using storage_t = typename storage<W, S>::type;

/// The unsigned raw type wide enough for both A and B (the work type of a conversion).
template <class A, class B>
using wide_u_t = std::conditional_t<(raw_info<A>::bits > 64 || raw_info<B>::bits > 64), u128, uint64_t>;

template <class R>
constexpr bool is_neg(R r) {
  HF_CSIM_IF_CONSTEXPR(raw_info<R>::sgn)
    return r < 0;
  else
    return (void)r, false;
}

constexpr int max_i(int a, int b) { return a > b ? a : b; }
constexpr int min_i(int a, int b) { return a < b ? a : b; }

/// 2^e as a double, exact for e in [-1074, 1023]; constexpr so scale factors fold.
constexpr double pow2(int e) {
  double r = 1.0;
  for (; e > 0; --e) r *= 2.0;
  for (; e < 0; ++e) r *= 0.5;
  return r;
}

// ---- C integer types: an int acts as ap_int<32>, a bool as ap_uint<1> (Vitis) ----------------

template <class T>
struct is_c_int : std::integral_constant<bool, std::is_integral<T>::value && sizeof(T) <= 8> {};

template <class T>
struct c_int_info {
  static constexpr int bits = std::is_same<T, bool>::value ? 1 : int(sizeof(T) * 8);
  static constexpr bool sgn = std::is_signed<T>::value;
  using raw = std::conditional_t<sgn, int64_t, uint64_t>;
};

// ---- bit-level helpers -------------------------------------------------------------------------

/// Low W bits of u as a canonical raw value of a (W, S) type. U is unsigned with >= W bits.
template <int W, bool S, class U>
constexpr storage_t<W, S> wrap_bits(U u) {
  constexpr int B = raw_info<U>::bits;
  static_assert(W <= B, "wrap_bits: work type narrower than the target");
  using T = storage_t<W, S>;
  HF_CSIM_IF_CONSTEXPR(S) {
    using SU = typename raw_info<U>::S;
    HF_CSIM_IF_CONSTEXPR(W == B)
      return T(SU(u));
    else
      return T(SU(u << (B - W)) >> (B - W));  // arithmetic shift re-extends the sign (GCC/Clang)
  } else {
    HF_CSIM_IF_CONSTEXPR(W == B)
      return T(u);
    else
      return T(u & (~U(0) >> (B - W)));
  }
}

/// Re-sizes a raw value into (W, S) keeping the low W bits (C integer conversion semantics).
template <int W, bool S, class R>
constexpr storage_t<W, S> resize(R r) {
  using U = wide_u_t<R, storage_t<W, S>>;
  return wrap_bits<W, S>(U(r));
}

template <int W, bool S>
constexpr storage_t<W, S> max_raw() {
  using T = storage_t<W, S>;
  using U = typename raw_info<T>::U;
  constexpr int B = raw_info<T>::bits;
  HF_CSIM_IF_CONSTEXPR(S && W == 1)
    return T(0);
  else
    return T(~U(0) >> (B - W + (S ? 1 : 0)));
}
template <int W, bool S>
constexpr storage_t<W, S> min_raw() {
  HF_CSIM_IF_CONSTEXPR(S)
    return storage_t<W, S>(-max_raw<W, S>() - 1);
  else
    return storage_t<W, S>(0);
}

/// Whether the integer q fits in W bits of signedness S (W <= 0 holds only zero).
template <class R>
constexpr bool fits(R q, int W, bool S) {
  constexpr int RB = raw_info<R>::bits;
  using U = typename raw_info<R>::U;
  if (W <= 0) return q == 0;
  HF_CSIM_IF_CONSTEXPR(raw_info<R>::sgn) {
    if (q < 0) {
      if (!S) return false;
      if (W >= RB) return true;
      return (q >> (W - 1)) == R(-1);  // q >= -2^(W-1)
    }
  }
  const int pb = S ? W - 1 : W;
  if (pb >= RB) return true;
  return (U(q) >> pb) == 0;
}

/// floor(r / 2^d) for d >= 1 plus what rounding needs of the dropped bits: whether they are all
/// zero and how they compare with half an output LSB (-1 below, 0 a tie, 1 above).
template <class R>
struct shr_parts {
  R q;
  bool exact;
  int half_cmp;
};
template <class R>
constexpr shr_parts<R> shr_split(R r, int d) {
  constexpr int B = raw_info<R>::bits;
  using U = typename raw_info<R>::U;
  if (d < B) {
    const R q = R(r >> d);  // arithmetic shift for signed R: floor
    const U rem = U(r) & (~U(0) >> (B - d));
    const U half = U(1) << (d - 1);
    return {q, rem == 0, rem < half ? -1 : (rem == half ? 0 : 1)};
  }
  // |r / 2^d| < 1: the quotient is 0 or -1 and the remainder is r or 2^d + r.
  HF_CSIM_IF_CONSTEXPR(raw_info<R>::sgn) {
    if (r >= 0) return {R(0), r == 0, -1};
    const bool tie = d == B && r == R(U(1) << (B - 1));
    return {R(-1), false, tie ? 0 : 1};
  } else {
    if (d == B) {
      const U h = U(1) << (B - 1);
      return {R(0), r == 0, r < h ? -1 : (r == h ? 0 : 1)};
    }
    return {R(0), r == 0, -1};
  }
}

/// 0 or 1 to add to the floor for quantisation mode Q; neg is the sign of the exact value.
template <ap_q_mode Q, class R>
constexpr R round_inc(const shr_parts<R>& s, bool neg) {
  using U = typename raw_info<R>::U;
  switch (Q) {
    case AP_TRN: return R(0);
    case AP_TRN_ZERO: return R(neg && !s.exact);
    case AP_RND: return R(s.half_cmp >= 0);
    case AP_RND_ZERO: return R(s.half_cmp > 0 || (s.half_cmp == 0 && neg));
    case AP_RND_MIN_INF: return R(s.half_cmp > 0);
    case AP_RND_INF: return R(s.half_cmp > 0 || (s.half_cmp == 0 && !neg));
    case AP_RND_CONV: return R(s.half_cmp > 0 || (s.half_cmp == 0 && (U(s.q) & 1u)));
  }
  return R(0);
}

/// The value an overflowing result takes under saturating mode O.
template <int W, bool S, ap_o_mode O>
constexpr storage_t<W, S> sat_raw(bool neg) {
  using T = storage_t<W, S>;
  HF_CSIM_IF_CONSTEXPR(O == AP_SAT_ZERO)
    return T(0);
  else HF_CSIM_IF_CONSTEXPR(O == AP_SAT_SYM && S)
    return neg ? T(-max_raw<W, S>()) : max_raw<W, S>();
  else
    return neg ? min_raw<W, S>() : max_raw<W, S>();
}

template <int W, bool S, ap_q_mode Q, ap_o_mode O, class R>
inline storage_t<W, S> quantize_range(R r, int k);

/// The raw value of (W, S, Q, O) holding r * 2^k: quantised with Q when k < 0, then fitted into
/// W bits with O. k is a constant in every fixed-to-fixed conversion, so the branches fold.
/// AP_SAT_SYM's range is [-max, max] (as SystemC's SC_SAT_SYM): the most negative code, even
/// when reached exactly, becomes -max.
template <int W, bool S, ap_q_mode Q, ap_o_mode O, class R>
inline storage_t<W, S> quantize(R r, int k) {
  HF_CSIM_IF_CONSTEXPR(O == AP_SAT_SYM && S) {
    const storage_t<W, S> v = quantize_range<W, S, Q, O>(r, k);
    return v == min_raw<W, S>() ? storage_t<W, S>(-max_raw<W, S>()) : v;
  } else {
    return quantize_range<W, S, Q, O>(r, k);
  }
}

template <int W, bool S, ap_q_mode Q, ap_o_mode O, class R>
inline storage_t<W, S> quantize_range(R r, int k) {
  static_assert(O != AP_WRAP_SM, "hlsfusion csim: AP_WRAP_SM is unsupported");
  using U = wide_u_t<R, storage_t<W, S>>;
  const bool neg = is_neg(r);
  if (k >= 0) {
    HF_CSIM_IF_CONSTEXPR(O != AP_WRAP) {
      if (!fits(r, W - k, S)) return sat_raw<W, S, O>(neg);
    }
    if (k >= raw_info<U>::bits) return storage_t<W, S>(0);
    return wrap_bits<W, S>(U(U(r) << k));
  }
  const shr_parts<R> s = shr_split(r, -k);
  const R q = R(s.q + round_inc<Q>(s, neg));
  HF_CSIM_IF_CONSTEXPR(O != AP_WRAP) {
    if (!fits(q, W, S)) return sat_raw<W, S, O>(neg);
  }
  return wrap_bits<W, S>(U(q));
}

/// The raw value of (W, F, S, Q, O) nearest (per Q) to x * 2^F. NaN gives 0; +-inf overflows
/// (saturates, or wraps to 0 like any multiple of 2^W).
template <int W, int F, bool S, ap_q_mode Q, ap_o_mode O>
inline storage_t<W, S> from_double(double x) {
  using T = storage_t<W, S>;
  if (x != x) return T(0);
  // Fast path: x * 2^F is exact (a power-of-two scale, no underflow) and fits an int64, so the
  // floor, the "dropped bits are zero" test and the tie test are plain double compares.
  HF_CSIM_IF_CONSTEXPR(F >= -960 && F <= 960) {
    constexpr double scale = pow2(F);
    const double y = x * scale;
    // 2^62 and 2^-60 (hexadecimal float literals are C++17)
    constexpr double k2p62 = 4611686018427387904.0, k2m60 = pow2(-60);
    if (y > -k2p62 && y < k2p62 && (F >= 0 || x == 0.0 || std::fabs(x) >= k2m60)) {
      const int64_t t = int64_t(y);  // toward zero
      const int64_t fl = t - int64_t(y < double(t));
      const bool exact = y == double(fl);
      const double half = double(fl) + 0.5;  // exact: y is not an integer, so |fl| < 2^52
      shr_parts<int64_t> s{fl, exact, exact ? -1 : (y < half ? -1 : (y == half ? 0 : 1))};
      const int64_t q = fl + round_inc<Q>(s, y < 0);
      return quantize<W, S, Q, O>(q, 0);
    }
  }
  if (std::isinf(x)) {
    HF_CSIM_IF_CONSTEXPR(O == AP_WRAP) return T(0);
    return sat_raw<W, S, O>(x < 0);
  }
  int e = 0;
  const double m = std::frexp(x, &e);  // x = m * 2^e, 0.5 <= |m| < 1
  const int64_t mant = int64_t(std::ldexp(m, 53));
  return quantize<W, S, Q, O>(mant, e - 53 + F);
}

/// raw * 2^-F as a double (correctly rounded: one rounding of the integer, then an exact scale).
template <int F, class R>
inline double to_double(R raw) {
  HF_CSIM_IF_CONSTEXPR(F >= -1000 && F <= 1000)
    return double(raw) * pow2(-F);
  else
    return std::ldexp(double(raw), -F);
}

/// raw * 2^-F as a float, rounded once (a float built from a double could round twice).
template <int F, class R>
inline float to_float(R raw) {
  HF_CSIM_IF_CONSTEXPR(F >= -100 && F <= 100) {
    constexpr float scale = float(pow2(-F));
    return float(raw) * scale;
  } else {
    return float(to_double<F>(raw));
  }
}

/// Integer part of raw * 2^-F rounded toward zero, as C casts do, in a 128-bit integer.
template <int F, class R>
inline i128 int_part(R raw) {
  constexpr int B = raw_info<R>::bits;
  HF_CSIM_IF_CONSTEXPR(F <= 0) {
    HF_CSIM_IF_CONSTEXPR(-F >= 128)
      return 0;
    else
      return i128(u128(raw) << (-F));
  } else HF_CSIM_IF_CONSTEXPR(F >= B) {
    return 0;
  } else {
    R q = R(raw >> F);
    if (is_neg(raw) && (typename raw_info<R>::U(raw) & (~typename raw_info<R>::U(0) >> (B - F))) != 0) q = R(q + 1);
    return i128(q);
  }
}

/// Decimal text of a raw value (used by to_string and operator<<).
template <class R>
inline std::string to_dec(R v) {
  const bool neg = is_neg(v);
  u128 m = neg ? u128(0) - u128(v) : u128(v);
  char buf[48];
  int n = 0;
  do {
    buf[n++] = char('0' + int(m % 10));
    m /= 10;
  } while (m != 0);
  std::string s = neg ? "-" : "";
  while (n > 0) s += buf[--n];
  return s;
}

/// Digits of the low `bits` bits of u in radix 2, 8 or 16 with a 0b / 0o / 0x prefix.
inline std::string to_radix(u128 u, int bits, int radix) {
  const int step = radix == 16 ? 4 : (radix == 8 ? 3 : 1);
  const char* prefix = radix == 16 ? "0x" : (radix == 8 ? "0o" : "0b");
  std::string s;
  for (int b = ((bits + step - 1) / step - 1) * step; b >= 0; b -= step) {
    const unsigned d = unsigned((u >> b) & u128((1u << step) - 1));
    s += "0123456789abcdef"[d];
  }
  return prefix + s;
}

template <class O>
class range_ref;
template <class O>
class bit_ref;

}  // namespace csim
}  // namespace hf
