#pragma once
// Our C-simulation ap_fixed<W, I, Q, O> / ap_ufixed<W, I, Q, O> (docs/csim.md), API-compatible
// with the subset of Vitis HLS's ap_fixed.h the hlsfusion kernels use, W <= 128.
//
// W bits in all, I of them integer bits (I may be < 0 or > W); the value is V * 2^-(W - I).
// Arithmetic is exact at full precision with Vitis's result types (ap_fixed<W1,I1> *
// ap_fixed<W2,I2> is an ap_fixed<W1+W2, I1+I2>; + and - take I = max(I1,I2)+1 and
// F = max(F1,F2)); the target's quantisation Q and overflow O modes apply only when a value is
// assigned, constructed or converted into a type. ap_int<W> operands act as ap_fixed<W, W>, C
// integers as ap_fixed of their width (int: ap_fixed<32, 32>).
#include <cstdio>
#include <ostream>

#include "ap_int.h"

namespace hf {
namespace csim {

/// What an operand of an ap_fixed operator is as a fixed-point value: W, I, S and raw bits.
/// ap_int<W> (and bit / range views) is ap_fixed<W, W>; a C integer of n bits is ap_fixed<n, n>.
template <class T, class = void>
struct fixed_operand {
  static constexpr bool ok = false;
  static constexpr bool fx = false;
};
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
struct fixed_operand<ap_fixed_base<W, I, S, Q, O, N>> {
  static constexpr bool ok = true, fx = true;
  static constexpr int w = W, i = I;
  static constexpr bool s = S;
  static storage_t<W, S> raw(const ap_fixed_base<W, I, S, Q, O, N>& x) { return x.V; }
};
template <class T>
struct fixed_operand<T, std::enable_if_t<int_operand<T>::ok>> {
  static constexpr bool ok = true, fx = false;
  static constexpr int w = int_operand<T>::w, i = int_operand<T>::w;
  static constexpr bool s = int_operand<T>::s;
  static auto raw(const T& x) { return int_operand<T>::raw(x); }
};

/// Vitis's result types for two fixed-point operands (ap_fixed_base RType).
template <int W1, int I1, bool S1, int W2, int I2, bool S2>
struct fixed_rtype {
  static constexpr int F1 = W1 - I1, F2 = W2 - I2;
  static constexpr int logic_i = max_i(I1 + (S2 && !S1), I2 + (S1 && !S2));
  static constexpr int logic_f = max_i(F1, F2);
  static constexpr bool any_s = S1 || S2;
  using mult = ap_fixed_base<W1 + W2, I1 + I2, any_s, AP_TRN, AP_WRAP, 0>;
  using plus = ap_fixed_base<logic_i + 1 + logic_f, logic_i + 1, any_s, AP_TRN, AP_WRAP, 0>;
  using minus = ap_fixed_base<logic_i + 1 + logic_f, logic_i + 1, true, AP_TRN, AP_WRAP, 0>;
  using div = ap_fixed_base<S2 + W1 + max_i(F2, 0), S2 + I1 + F2, any_s, AP_TRN, AP_WRAP, 0>;
  /// Width holding both operands aligned to logic_f fractional bits (comparisons).
  static constexpr int cmp_w = logic_i + logic_f;
  using cmp_bool = bool;  // the comparisons' return type, SFINAE-selected like the others
  /// Width holding the shifted dividend, the divisor, and -min of either (division).
  static constexpr int div_work_w =
      min_i(128, max_i(W1 + max_i(F2, 0) + (S2 && !S1), W2 + (S1 && !S2)) + (any_s ? 1 : 0));
};

/// Result types of A op B when the fixed-point operators apply: both fixed-like, one an ap_fixed.
template <class A, class B, class = void>
struct fixed_result {};
template <class A, class B>
struct fixed_result<A, B,
                    std::enable_if_t<fixed_operand<A>::ok && fixed_operand<B>::ok &&
                                     (fixed_operand<A>::fx || fixed_operand<B>::fx)>>
    : fixed_rtype<fixed_operand<A>::w, fixed_operand<A>::i, fixed_operand<A>::s, fixed_operand<B>::w,
                  fixed_operand<B>::i, fixed_operand<B>::s> {};

/// x converted to RT and multiplied by 2^sh (sh >= 0, the result fits RT by construction).
template <class RT, class X>
constexpr RT shl_to(X x, int sh) {
  using U = typename raw_info<RT>::U;
  return RT(U(U(RT(x)) << sh));
}

}  // namespace csim
}  // namespace hf

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
struct ap_fixed_base {
  static_assert(N == 0, "hlsfusion csim: ap_fixed saturation bits N != 0 are unsupported");
  static_assert(O != AP_WRAP_SM, "hlsfusion csim: AP_WRAP_SM is unsupported");

  using raw_type = hf::csim::storage_t<W, S>;
  static constexpr int width = W;
  static constexpr int iwidth = I;
  static constexpr int fwidth = W - I;
  static constexpr bool sign_flag = S;
  static constexpr ap_q_mode qmode = Q;
  static constexpr ap_o_mode omode = O;

  raw_type V;  // the value is V * 2^-(W - I) (public as in Vitis; kernels should not need it)

  // ---- construction: quantise with Q, then fit with O ---------------------------------------
  constexpr ap_fixed_base() : V(0) {}
  template <class T, std::enable_if_t<hf::csim::is_c_int<T>::value, int> = 0>
  ap_fixed_base(T v) : V(hf::csim::quantize<W, S, Q, O>(typename hf::csim::c_int_info<T>::raw(v), W - I)) {}
  ap_fixed_base(double d) : V(hf::csim::from_double<W, W - I, S, Q, O>(d)) {}
  ap_fixed_base(float f) : V(hf::csim::from_double<W, W - I, S, Q, O>(double(f))) {}
  /// long double goes through double (53-bit mantissa).
  ap_fixed_base(long double d) : V(hf::csim::from_double<W, W - I, S, Q, O>(double(d))) {}
  template <int W2, bool S2>
  ap_fixed_base(const ap_int_base<W2, S2>& o) : V(hf::csim::quantize<W, S, Q, O>(o.V, W - I)) {}
  template <int W2, int I2, bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
  ap_fixed_base(const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& o)
      : V(hf::csim::quantize<W, S, Q, O>(o.V, (W - I) - (W2 - I2))) {}
  template <class Ow>
  ap_fixed_base(const hf::csim::range_ref<Ow>& r) : ap_fixed_base(r.get()) {}
  template <class Ow>
  ap_fixed_base(const hf::csim::bit_ref<Ow>& b) : ap_fixed_base(ap_int_base<1, false>(b.get())) {}

  // ---- conversion ----------------------------------------------------------------------------
  double to_double() const { return hf::csim::to_double<W - I>(V); }
  float to_float() const { return hf::csim::to_float<W - I>(V); }
  /// Integer conversions round toward zero like a C cast, then keep the type's low bits.
  int to_int() const { return int(hf::csim::int_part<W - I>(V)); }
  unsigned to_uint() const { return unsigned(hf::csim::int_part<W - I>(V)); }
  long to_long() const { return long(hf::csim::int_part<W - I>(V)); }
  unsigned long to_ulong() const { return static_cast<unsigned long>(hf::csim::int_part<W - I>(V)); }
  ap_slong to_int64() const { return ap_slong(hf::csim::int_part<W - I>(V)); }
  ap_ulong to_uint64() const { return ap_ulong(hf::csim::int_part<W - I>(V)); }
  char to_char() const { return char(to_int()); }
  short to_short() const { return short(to_int()); }
  bool to_bool() const { return V != 0; }
  /// Vitis converts an ap_fixed implicitly to every C arithmetic type.
  operator long double() const { return to_double(); }
  operator double() const { return to_double(); }
  operator float() const { return to_float(); }
  operator bool() const { return V != 0; }
  operator char() const { return char(to_int()); }
  operator signed char() const { return static_cast<signed char>(to_int()); }
  operator unsigned char() const { return static_cast<unsigned char>(to_int()); }
  operator short() const { return short(to_int()); }
  operator unsigned short() const { return static_cast<unsigned short>(to_int()); }
  operator int() const { return to_int(); }
  operator unsigned() const { return to_uint(); }
  operator long() const { return to_long(); }
  operator unsigned long() const { return to_ulong(); }
  operator long long() const { return to_int64(); }
  operator unsigned long long() const { return to_uint64(); }

  int length() const { return W; }
  bool is_neg() const { return hf::csim::is_neg(V); }
  bool iszero() const { return V == 0; }
  /// Radix 10: the exact decimal value; 2, 8, 16: the raw W bits with a prefix.
  std::string to_string(int radix = 10) const;

  // ---- raw bit access (the W bits of V) ----------------------------------------------------
  hf::csim::range_ref<ap_fixed_base> range(int hi, int lo) { return hf::csim::range_ref<ap_fixed_base>(*this, hi, lo); }
  hf::csim::range_ref<ap_fixed_base> range() { return range(W - 1, 0); }
  ap_int_base<W, false> range(int hi, int lo) const {
    ap_fixed_base copy = *this;
    return copy.range(hi, lo).get();
  }
  ap_int_base<W, false> range() const { return range(W - 1, 0); }
  hf::csim::range_ref<ap_fixed_base> operator()(int hi, int lo) { return range(hi, lo); }
  ap_int_base<W, false> operator()(int hi, int lo) const { return range(hi, lo); }
  hf::csim::bit_ref<ap_fixed_base> operator[](int i) { return hf::csim::bit_ref<ap_fixed_base>(*this, i); }
  bool operator[](int i) const { return ((hf::csim::u128(V) >> i) & 1u) != 0; }
  hf::csim::bit_ref<ap_fixed_base> bit(int i) { return (*this)[i]; }
  bool bit(int i) const { return (*this)[i]; }
  /// A value with the given raw bit pattern (the low W bits of bits).
  static ap_fixed_base from_raw(raw_type bits) {
    ap_fixed_base r;
    r.V = hf::csim::wrap_bits<W, S>(typename hf::csim::raw_info<raw_type>::U(bits));
    return r;
  }

  // ---- unary ----------------------------------------------------------------------------------
  ap_fixed_base operator+() const { return *this; }
  /// Vitis: -x is an ap_fixed<W + 1, I + 1> (signed), so -min is exact.
  ap_fixed_base<W + 1, I + 1, true, AP_TRN, AP_WRAP, 0> operator-() const {
    ap_fixed_base<W + 1, I + 1, true, AP_TRN, AP_WRAP, 0> r;
    using RT = hf::csim::storage_t<W + 1, true>;
    r.V = RT(RT(0) - RT(V));
    return r;
  }
  bool operator!() const { return V == 0; }

  // ---- shifts: same type, the raw bits move (Vitis; no quantisation or saturation) ------------
  ap_fixed_base shl(long long sh) const {
    if (sh < 0) return shr(-sh);
    using U = typename hf::csim::raw_info<raw_type>::U;
    return from_raw(sh >= W ? raw_type(0) : raw_type(U(U(V) << sh)));
  }
  ap_fixed_base shr(long long sh) const {
    if (sh < 0) return shl(-sh);
    constexpr int B = hf::csim::raw_info<raw_type>::bits;
    ap_fixed_base r;
    r.V = (!S && sh >= B) ? raw_type(0) : raw_type(V >> (sh >= B ? B - 1 : sh));
    return r;
  }
  template <class T, std::enable_if_t<hf::csim::is_c_int<T>::value, int> = 0>
  ap_fixed_base operator<<(T sh) const {
    return shl((long long)sh);
  }
  template <class T, std::enable_if_t<hf::csim::is_c_int<T>::value, int> = 0>
  ap_fixed_base operator>>(T sh) const {
    return shr((long long)sh);
  }
  template <int W2, bool S2>
  ap_fixed_base operator<<(const ap_int_base<W2, S2>& sh) const {
    return shl((long long)sh.V);
  }
  template <int W2, bool S2>
  ap_fixed_base operator>>(const ap_int_base<W2, S2>& sh) const {
    return shr((long long)sh.V);
  }
  template <class T>
  ap_fixed_base& operator<<=(const T& sh) {
    return *this = *this << sh;
  }
  template <class T>
  ap_fixed_base& operator>>=(const T& sh) {
    return *this = *this >> sh;
  }

  // ---- compound assignment: the full-precision result quantised into this type --------------
  template <class B>
  ap_fixed_base& operator+=(const B& b) {
    return add_assign<false>(b);
  }
  template <class B>
  ap_fixed_base& operator-=(const B& b) {
    return add_assign<true>(b);
  }
  template <class B>
  ap_fixed_base& operator*=(const B& b);
  template <class B>
  ap_fixed_base& operator/=(const B& b);
  ap_fixed_base& operator++() { return *this += ap_int_base<2, true>(1); }
  ap_fixed_base& operator--() { return *this -= ap_int_base<2, true>(1); }

 private:
  /// *this = Q,O(*this +- b), the value Vitis's *this = *this +- b gives, without the
  /// full-precision sum. *this is a whole number A of LSBs, so with b = (q + r) LSBs (q integer,
  /// 0 <= r < 1) the exact sum is (A + q) + r: its floor is A + q, its sign that of A + q, and
  /// only r decides the rounding (ties to even look at A + q). That needs a work type just wider
  /// than this type and b's part above our LSB, often one machine word where the sum's Vitis type
  /// (I = max + 1, F = max(F, Fb)) needs two or more than 128 bits.
  template <bool SUB, class B>
  ap_fixed_base& add_assign(const B& b) {
    using TB = hf::csim::fixed_operand<B>;
    static_assert(TB::ok, "ap_fixed +=: operand must be an ap_fixed, ap_int or C integer");
    constexpr int d = (TB::w - TB::i) - (W - I);  // b's bits below our LSB
    constexpr int bw = TB::w + (SUB ? 1 : 0);     // width of +-b (negation needs one more bit)
    constexpr bool bs = SUB || TB::s;
    constexpr int aw = d > 0 ? hf::csim::max_i(bw - d, 1) : bw - d;  // width of b's integer part
    constexpr int ww = hf::csim::max_i(W + (S ? 0 : 1), aw + (bs ? 0 : 1)) + 2;  // sum, carry
    HF_CSIM_IF_CONSTEXPR(ww > 128 || bw > 128) {
      return *this = ap_fixed_base(SUB ? ap_fixed_base(*this - b) : ap_fixed_base(*this + b));
    } else {
      using WT = hf::csim::storage_t<ww, true>;
      using RB = hf::csim::storage_t<bw, bs>;
      RB bv = RB(TB::raw(b));
      HF_CSIM_IF_CONSTEXPR(SUB) bv = RB(RB(0) - bv);
      hf::csim::shr_parts<WT> parts{WT(0), true, -1};
      HF_CSIM_IF_CONSTEXPR(d > 0) {
        const hf::csim::shr_parts<RB> p = hf::csim::shr_split(bv, d);
        parts = {WT(WT(V) + WT(p.q)), p.exact, p.half_cmp};
      } else {
        parts.q = WT(WT(V) + hf::csim::shl_to<WT>(bv, -d));
      }
      const WT q = WT(parts.q + hf::csim::round_inc<Q>(parts, parts.q < 0));
      V = hf::csim::quantize<W, S, Q, O>(q, 0);
      return *this;
    }
  }

 public:
  ap_fixed_base operator++(int) {
    ap_fixed_base t = *this;
    ++*this;
    return t;
  }
  ap_fixed_base operator--(int) {
    ap_fixed_base t = *this;
    --*this;
    return t;
  }
};

template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using ap_fixed = ap_fixed_base<W, I, true, Q, O, N>;
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using ap_ufixed = ap_fixed_base<W, I, false, Q, O, N>;

// ap_int from ap_fixed (declared in ap_int.h): integer part toward zero, then the low W bits.
template <int W, bool S>
template <int W2, int I2, bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
ap_int_base<W, S>::ap_int_base(const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& f)
    : V(hf::csim::resize<W, S>(hf::csim::int_part<W2 - I2>(f.V))) {}


// ---- binary operators --------------------------------------------------------------------------

/// Sum and difference: both operands aligned to max(F1, F2) fractional bits; exact.
#define HF_AP_FIXED_ADD(OP, KIND)                                                                  \
  template <class A, class B>                                                                      \
  inline typename hf::csim::fixed_result<A, B>::KIND operator OP(const A& a, const B& b) {         \
    using R = typename hf::csim::fixed_result<A, B>::KIND;                                         \
    using TA = hf::csim::fixed_operand<A>;                                                         \
    using TB = hf::csim::fixed_operand<B>;                                                         \
    using RT = typename R::raw_type;                                                               \
    constexpr int FR = R::fwidth;                                                                  \
    R r;                                                                                           \
    r.V = RT(hf::csim::shl_to<RT>(TA::raw(a), FR - (TA::w - TA::i))                                \
                 OP hf::csim::shl_to<RT>(TB::raw(b), FR - (TB::w - TB::i)));                       \
    return r;                                                                                      \
  }
HF_AP_FIXED_ADD(+, plus)
HF_AP_FIXED_ADD(-, minus)
#undef HF_AP_FIXED_ADD

/// Product: raw times raw, F1 + F2 fractional bits; exact.
template <class A, class B>
inline typename hf::csim::fixed_result<A, B>::mult operator*(const A& a, const B& b) {
  using R = typename hf::csim::fixed_result<A, B>::mult;
  using RT = typename R::raw_type;
  R r;
  r.V = RT(RT(hf::csim::fixed_operand<A>::raw(a)) * RT(hf::csim::fixed_operand<B>::raw(b)));
  return r;
}

/// Quotient as Vitis computes it: (V1 << max(F2, 0)) / V2 truncated toward zero, so the result
/// keeps F1 fractional bits (F1 - F2 when F2 < 0). Division by zero is undefined, as in Vitis.
template <class A, class B>
inline typename hf::csim::fixed_result<A, B>::div operator/(const A& a, const B& b) {
  using R = typename hf::csim::fixed_result<A, B>::div;
  using TA = hf::csim::fixed_operand<A>;
  using TB = hf::csim::fixed_operand<B>;
  constexpr int F2 = TB::w - TB::i;
  using WT = hf::csim::storage_t<hf::csim::fixed_result<A, B>::div_work_w, (TA::s || TB::s)>;
  R r;
  r.V = typename R::raw_type(hf::csim::shl_to<WT>(TA::raw(a), F2 > 0 ? F2 : 0) / WT(TB::raw(b)));
  return r;
}

/// Comparisons by exact value.
#define HF_AP_FIXED_CMP(OP)                                                                        \
  template <class A, class B>                                                                      \
  inline typename hf::csim::fixed_result<A, B>::cmp_bool operator OP(const A& a, const B& b) {     \
    constexpr int CW = hf::csim::fixed_result<A, B>::cmp_w;                                        \
    using TA = hf::csim::fixed_operand<A>;                                                         \
    using TB = hf::csim::fixed_operand<B>;                                                         \
    using WT = hf::csim::storage_t<CW, (TA::s || TB::s)>;                                          \
    constexpr int FR = hf::csim::fixed_result<A, B>::logic_f;                                      \
    return hf::csim::shl_to<WT>(TA::raw(a), FR - (TA::w - TA::i))                                  \
        OP hf::csim::shl_to<WT>(TB::raw(b), FR - (TB::w - TB::i));                                 \
  }
HF_AP_FIXED_CMP(==)
HF_AP_FIXED_CMP(!=)
HF_AP_FIXED_CMP(<)
HF_AP_FIXED_CMP(<=)
HF_AP_FIXED_CMP(>)
HF_AP_FIXED_CMP(>=)
#undef HF_AP_FIXED_CMP

/// Comparisons with float / double compare to_double() with the floating value (Vitis). There
/// is no ap_fixed + double arithmetic in Vitis either (it is ambiguous): convert one side.
#define HF_AP_FIXED_FLOAT_CMP(OP)                                                                  \
  template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N, class F,                        \
            std::enable_if_t<std::is_floating_point<F>::value, int> = 0>                               \
  inline bool operator OP(const ap_fixed_base<W, I, S, Q, O, N>& a, F f) {                         \
    return a.to_double() OP double(f);                                                             \
  }                                                                                                \
  template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N, class F,                        \
            std::enable_if_t<std::is_floating_point<F>::value, int> = 0>                               \
  inline bool operator OP(F f, const ap_fixed_base<W, I, S, Q, O, N>& a) {                         \
    return double(f) OP a.to_double();                                                             \
  }
HF_AP_FIXED_FLOAT_CMP(==)
HF_AP_FIXED_FLOAT_CMP(!=)
HF_AP_FIXED_FLOAT_CMP(<)
HF_AP_FIXED_FLOAT_CMP(<=)
HF_AP_FIXED_FLOAT_CMP(>)
HF_AP_FIXED_FLOAT_CMP(>=)
#undef HF_AP_FIXED_FLOAT_CMP

#define HF_AP_FIXED_COMPOUND(OP)                                                                   \
  template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>                                 \
  template <class B>                                                                               \
  ap_fixed_base<W, I, S, Q, O, N>& ap_fixed_base<W, I, S, Q, O, N>::operator OP##=(const B& b) {   \
    return *this = ap_fixed_base(*this OP b);                                                      \
  }
HF_AP_FIXED_COMPOUND(*)
HF_AP_FIXED_COMPOUND(/)
#undef HF_AP_FIXED_COMPOUND

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
std::string ap_fixed_base<W, I, S, Q, O, N>::to_string(int radix) const {
  using namespace hf::csim;
  if (radix != 10) return to_radix(u128(V) & (~u128(0) >> (128 - W)), W, radix);
  constexpr int F = W - I;
  HF_CSIM_IF_CONSTEXPR(F <= 0) {
    HF_CSIM_IF_CONSTEXPR(-F + W <= 127)
      return to_dec(i128(u128(V) << -F));
    else {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", to_double());
      return buf;
    }
  } else HF_CSIM_IF_CONSTEXPR(F > 124) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", to_double());
    return buf;
  } else {
    const bool neg = hf::csim::is_neg(V);
    const u128 mag = neg ? u128(0) - u128(V) : u128(V);
    const u128 one = u128(1) << F;
    std::string s = (neg ? "-" : "") + to_dec(mag >> F);
    u128 frac = mag & (one - 1);
    if (frac != 0) {
      s += '.';
      while (frac != 0) {  // F digits at most: each step is exact
        frac *= 10;
        s += char('0' + int(frac >> F));
        frac &= one - 1;
      }
    }
    return s;
  }
}

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
inline std::ostream& operator<<(std::ostream& os, const ap_fixed_base<W, I, S, Q, O, N>& x) {
  return os << x.to_double();
}
