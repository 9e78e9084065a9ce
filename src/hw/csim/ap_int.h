#pragma once
// Our C-simulation ap_int<W> / ap_uint<W> (docs/csim.md), API-compatible with the subset of
// Vitis HLS's ap_int.h the hlsfusion kernels use, W <= 128. Result widths of + - * / % and the
// bitwise operators follow Vitis (full precision: an ap_int<8> + ap_uint<8> is an ap_int<10>);
// assigning into a narrower type keeps the low bits (wrap). A C integer operand acts as an
// ap_int of its own width and signedness (int: ap_int<32>, bool: ap_uint<1>).
#include <ostream>

#include "hf_ap_common.h"

/// The one ap_int class; ap_int<W> and ap_uint<W> are aliases of it, so template code can deduce
/// W from either spelling.
template <int W, bool S>
struct ap_int_base {
  using raw_type = hf::csim::storage_t<W, S>;
  static constexpr int width = W;
  static constexpr bool sign_flag = S;
  /// Vitis converts an ap_int implicitly to the smallest C integer type holding W bits
  /// (64-bit for W > 32; wider values keep their low 64 bits).
  using RetType = std::conditional_t<
      (W <= 8), std::conditional_t<S, signed char, unsigned char>,
      std::conditional_t<(W <= 16), std::conditional_t<S, short, unsigned short>,
                         std::conditional_t<(W <= 32), std::conditional_t<S, int, unsigned>,
                                            std::conditional_t<S, long long, unsigned long long>>>>;

  raw_type V;  // canonical raw value (public as in Vitis; kernels should not need it)

  // ---- construction: every source is converted to W bits keeping the low bits ------------------
  constexpr ap_int_base() : V(0) {}
  template <class T, std::enable_if_t<hf::csim::is_c_int<T>::value, int> = 0>
  constexpr ap_int_base(T v) : V(hf::csim::resize<W, S>(typename hf::csim::c_int_info<T>::raw(v))) {}
  /// From floating point: truncated toward zero like a C cast, then the low W bits.
  ap_int_base(double d) : V(hf::csim::from_double<W, 0, S, AP_TRN_ZERO, AP_WRAP>(d)) {}
  ap_int_base(float f) : V(hf::csim::from_double<W, 0, S, AP_TRN_ZERO, AP_WRAP>(f)) {}
  ap_int_base(long double d) : V(hf::csim::from_double<W, 0, S, AP_TRN_ZERO, AP_WRAP>(double(d))) {}
  template <int W2, bool S2>
  constexpr ap_int_base(const ap_int_base<W2, S2>& o) : V(hf::csim::resize<W, S>(o.V)) {}
  /// From ap_fixed: integer part toward zero (as Vitis's to_ap_int_base), then the low W bits.
  template <int W2, int I2, bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
  ap_int_base(const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& f);
  template <class O>
  ap_int_base(const hf::csim::range_ref<O>& r);
  template <class O>
  ap_int_base(const hf::csim::bit_ref<O>& b);

  // ---- conversion ---------------------------------------------------------------------------
  operator RetType() const { return RetType(V); }
  bool to_bool() const { return V != 0; }
  char to_char() const { return char(V); }
  signed char to_schar() const { return static_cast<signed char>(V); }
  unsigned char to_uchar() const { return static_cast<unsigned char>(V); }
  short to_short() const { return short(V); }
  unsigned short to_ushort() const { return static_cast<unsigned short>(V); }
  int to_int() const { return int(V); }
  unsigned to_uint() const { return unsigned(V); }
  long to_long() const { return long(V); }
  unsigned long to_ulong() const { return static_cast<unsigned long>(V); }
  ap_slong to_int64() const { return ap_slong(V); }
  ap_ulong to_uint64() const { return ap_ulong(V); }
  double to_double() const { return double(V); }
  float to_float() const { return float(V); }
  int length() const { return W; }
  /// Text in radix 2, 8, 16 (with 0b / 0o / 0x prefix, W bits) or 10.
  std::string to_string(int radix = 2) const {
    if (radix == 10) return hf::csim::to_dec(V);
    return hf::csim::to_radix(hf::csim::u128(V) & (~hf::csim::u128(0) >> (128 - W)), W, radix);
  }

  // ---- bit access -----------------------------------------------------------------------------
  hf::csim::range_ref<ap_int_base> range(int hi, int lo);
  hf::csim::range_ref<ap_int_base> range() { return range(W - 1, 0); }
  ap_int_base<W, false> range(int hi, int lo) const;
  ap_int_base<W, false> range() const { return range(W - 1, 0); }
  hf::csim::range_ref<ap_int_base> operator()(int hi, int lo) { return range(hi, lo); }
  ap_int_base<W, false> operator()(int hi, int lo) const { return range(hi, lo); }
  hf::csim::bit_ref<ap_int_base> operator[](int i);
  bool operator[](int i) const { return test(i); }
  hf::csim::bit_ref<ap_int_base> bit(int i) { return (*this)[i]; }
  bool bit(int i) const { return test(i); }
  bool test(int i) const { return ((hf::csim::u128(V) >> i) & 1u) != 0; }
  bool get_bit(int i) const { return test(i); }
  void set_bit(int i, bool b) {
    using U = typename hf::csim::raw_info<raw_type>::U;
    const U m = U(1) << i;
    V = hf::csim::wrap_bits<W, S>(b ? U(U(V) | m) : U(U(V) & ~m));
  }
  void set(int i) { set_bit(i, true); }
  void clear(int i) { set_bit(i, false); }
  bool iszero() const { return V == 0; }
  bool is_zero() const { return V == 0; }
  bool sign() const { return hf::csim::is_neg(V); }
  bool and_reduce() const { return hf::csim::u128(V) << (128 - W) == ~hf::csim::u128(0) << (128 - W); }
  bool or_reduce() const { return V != 0; }
  bool xor_reduce() const {
    const hf::csim::u128 u = hf::csim::u128(V) & (~hf::csim::u128(0) >> (128 - W));
    return (__builtin_popcountll(uint64_t(u)) + __builtin_popcountll(uint64_t(u >> 64))) & 1;
  }
  /// Number of leading zero bits within the W bits.
  int countLeadingZeros() const {
    const hf::csim::u128 u = hf::csim::u128(V) & (~hf::csim::u128(0) >> (128 - W));
    const uint64_t hi = uint64_t(u >> 64), lo = uint64_t(u);
    const int lz = hi ? __builtin_clzll(hi) : (lo ? 64 + __builtin_clzll(lo) : 128);
    return lz - (128 - W);
  }

  // ---- unary ----------------------------------------------------------------------------------
  ap_int_base operator+() const { return *this; }
  /// Vitis: -x widens by one bit and is signed (-ap_uint<8> is an ap_int<9>).
  ap_int_base<W + 1, true> operator-() const {
    ap_int_base<W + 1, true> r;
    r.V = hf::csim::storage_t<W + 1, true>(0) - hf::csim::storage_t<W + 1, true>(V);
    return r;
  }
  ap_int_base operator~() const {
    ap_int_base r;
    r.V = hf::csim::wrap_bits<W, S>(~typename hf::csim::raw_info<raw_type>::U(V));
    return r;
  }
  bool operator!() const { return V == 0; }

  // ---- shifts: same type as the left operand, bits shifted out are lost (Vitis) ---------------
  /// A negative amount shifts the other way, as Vitis's signed shift amounts do.
  ap_int_base shl(long long sh) const {
    if (sh < 0) return shr(-sh);
    ap_int_base r;
    using U = typename hf::csim::raw_info<raw_type>::U;
    r.V = sh >= W ? raw_type(0) : hf::csim::wrap_bits<W, S>(U(U(V) << sh));
    return r;
  }
  ap_int_base shr(long long sh) const {
    if (sh < 0) return shl(-sh);
    ap_int_base r;
    constexpr int B = hf::csim::raw_info<raw_type>::bits;
    r.V = raw_type(V >> (sh >= B ? B - 1 : sh));  // arithmetic when signed: sign fill
    if (!S && sh >= B) r.V = 0;
    return r;
  }
  template <class T, std::enable_if_t<hf::csim::is_c_int<T>::value, int> = 0>
  ap_int_base operator<<(T sh) const {
    return shl((long long)sh);
  }
  template <class T, std::enable_if_t<hf::csim::is_c_int<T>::value, int> = 0>
  ap_int_base operator>>(T sh) const {
    return shr((long long)sh);
  }
  template <int W2, bool S2>
  ap_int_base operator<<(const ap_int_base<W2, S2>& sh) const {
    return shl((long long)sh.V);
  }
  template <int W2, bool S2>
  ap_int_base operator>>(const ap_int_base<W2, S2>& sh) const {
    return shr((long long)sh.V);
  }

  // ---- compound assignment: the full-precision result, then the low W bits --------------------
  template <class B>
  ap_int_base& operator+=(const B& b);
  template <class B>
  ap_int_base& operator-=(const B& b);
  template <class B>
  ap_int_base& operator*=(const B& b);
  template <class B>
  ap_int_base& operator/=(const B& b);
  template <class B>
  ap_int_base& operator%=(const B& b);
  template <class B>
  ap_int_base& operator&=(const B& b);
  template <class B>
  ap_int_base& operator|=(const B& b);
  template <class B>
  ap_int_base& operator^=(const B& b);
  template <class T>
  ap_int_base& operator<<=(const T& sh) {
    return *this = *this << sh;
  }
  template <class T>
  ap_int_base& operator>>=(const T& sh) {
    return *this = *this >> sh;
  }
  ap_int_base& operator++() {
    V = hf::csim::wrap_bits<W, S>(typename hf::csim::raw_info<raw_type>::U(V) + 1u);
    return *this;
  }
  ap_int_base& operator--() {
    V = hf::csim::wrap_bits<W, S>(typename hf::csim::raw_info<raw_type>::U(V) - 1u);
    return *this;
  }
  ap_int_base operator++(int) {
    ap_int_base t = *this;
    ++*this;
    return t;
  }
  ap_int_base operator--(int) {
    ap_int_base t = *this;
    --*this;
    return t;
  }
};

template <int W>
using ap_int = ap_int_base<W, true>;
template <int W>
using ap_uint = ap_int_base<W, false>;

namespace hf {
namespace csim {

/// A writable view of bits hi..lo of an ap_int or ap_fixed (Vitis's ap_range_ref); reads as an
/// ap_uint of the owner's width. hi < lo reads and writes the bits reversed, as in Vitis.
template <class O>
class range_ref {
 public:
  static constexpr int owner_width = O::width;
  using U = typename raw_info<storage_t<O::width, false>>::U;

  range_ref(O& o, int hi, int lo) : o_(o), hi_(hi), lo_(lo) {}
  range_ref(const range_ref&) = default;

  /// The selected bits as an unsigned integer, bit lo at position 0.
  U get_raw() const {
    const U all = U(o_.V);
    if (hi_ >= lo_) return U(all >> lo_) & mask(hi_ - lo_ + 1);
    U r = 0;
    for (int i = lo_, j = 0; i >= hi_; --i, ++j) r |= U((all >> i) & 1u) << j;
    return r;
  }
  range_ref& set_raw(U v) {
    using T = typename O::raw_type;
    U all = U(o_.V);
    if (hi_ >= lo_) {
      const U m = U(mask(hi_ - lo_ + 1) << lo_);
      all = U((all & ~m) | (U(v << lo_) & m));
    } else {
      for (int i = lo_, j = 0; i >= hi_; --i, ++j) {
        const U b = U(1) << i;
        all = ((v >> j) & 1u) ? U(all | b) : U(all & ~b);
      }
    }
    o_.V = T(wrap_bits<O::width, raw_info<T>::sgn>(all));
    return *this;
  }

  ap_int_base<O::width, false> get() const {
    ap_int_base<O::width, false> r;
    r.V = get_raw();
    return r;
  }
  operator ap_ulong() const { return ap_ulong(get_raw()); }
  int length() const { return (hi_ >= lo_ ? hi_ - lo_ : lo_ - hi_) + 1; }
  bool to_bool() const { return get_raw() != 0; }
  int to_int() const { return int(get_raw()); }
  unsigned to_uint() const { return unsigned(get_raw()); }
  long to_long() const { return long(get_raw()); }
  unsigned long to_ulong() const { return static_cast<unsigned long>(get_raw()); }
  ap_slong to_int64() const { return ap_slong(get_raw()); }
  ap_ulong to_uint64() const { return ap_ulong(get_raw()); }
  double to_double() const { return double(get_raw()); }
  std::string to_string(int radix = 2) const { return get().to_string(radix); }

  /// Writing keeps the low length() bits of the value.
  range_ref& operator=(const range_ref& r) { return set_raw(r.get_raw()); }
  template <class O2>
  range_ref& operator=(const range_ref<O2>& r) {
    return set_raw(U(r.get_raw()));
  }
  template <class T, std::enable_if_t<is_c_int<T>::value, int> = 0>
  range_ref& operator=(T v) {
    return set_raw(U(typename c_int_info<T>::raw(v)));
  }
  template <int W2, bool S2>
  range_ref& operator=(const ap_int_base<W2, S2>& v) {
    return set_raw(U(v.V));
  }
  /// Bit patterns of ap_fixed values are copied raw (Vitis's range assignment does the same).
  template <int W2, int I2, bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
  range_ref& operator=(const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& v) {
    return set_raw(U(v.V));
  }

 private:
  static U mask(int n) { return n >= raw_info<U>::bits ? ~U(0) : U(~U(0) >> (raw_info<U>::bits - n)); }
  O& o_;
  int hi_, lo_;
};

/// A writable view of one bit (Vitis's ap_bit_ref).
template <class O>
class bit_ref {
 public:
  bit_ref(O& o, int i) : o_(o), i_(i) {}
  bit_ref(const bit_ref&) = default;
  bool get() const { return ((u128(o_.V) >> i_) & 1u) != 0; }
  operator bool() const { return get(); }
  bool to_bool() const { return get(); }
  bool operator~() const { return !get(); }
  bool operator!() const { return !get(); }
  int length() const { return 1; }
  /// Any non-zero value sets the bit.
  template <class T, std::enable_if_t<is_c_int<T>::value, int> = 0>
  bit_ref& operator=(T v) {
    return set(v != 0);
  }
  bit_ref& operator=(const bit_ref& b) { return set(b.get()); }
  template <class O2>
  bit_ref& operator=(const bit_ref<O2>& b) {
    return set(b.get());
  }
  template <int W2, bool S2>
  bit_ref& operator=(const ap_int_base<W2, S2>& v) {
    return set(v.V != 0);
  }
  bit_ref& set(bool b) {
    using T = typename O::raw_type;
    using U = typename raw_info<T>::U;
    const U m = U(1) << i_;
    o_.V = wrap_bits<O::width, raw_info<T>::sgn>(b ? U(U(o_.V) | m) : U(U(o_.V) & ~m));
    return *this;
  }

 private:
  O& o_;
  int i_;
};

// ---- operand traits of the integer operators ------------------------------------------------

/// What an operand of an ap_int operator is as an ap_int: width, signedness, raw value.
template <class T, class = void>
struct int_operand {
  static constexpr bool ok = false;
  static constexpr bool ap = false;
};
template <int W, bool S>
struct int_operand<ap_int_base<W, S>> {
  static constexpr bool ok = true, ap = true;
  static constexpr int w = W;
  static constexpr bool s = S;
  static storage_t<W, S> raw(const ap_int_base<W, S>& x) { return x.V; }
};
template <class T>
struct int_operand<T, std::enable_if_t<is_c_int<T>::value>> {
  static constexpr bool ok = true, ap = false;
  static constexpr int w = c_int_info<T>::bits;
  static constexpr bool s = c_int_info<T>::sgn;
  static typename c_int_info<T>::raw raw(T x) { return typename c_int_info<T>::raw(x); }
};
template <class O>
struct int_operand<range_ref<O>> {
  static constexpr bool ok = true, ap = true;
  static constexpr int w = O::width;
  static constexpr bool s = false;
  static storage_t<O::width, false> raw(const range_ref<O>& x) { return storage_t<O::width, false>(x.get_raw()); }
};
template <class O>
struct int_operand<bit_ref<O>> {
  static constexpr bool ok = true, ap = true;
  static constexpr int w = 1;
  static constexpr bool s = false;
  static uint64_t raw(const bit_ref<O>& x) { return x.get(); }
};

template <class T>
struct is_fixed : std::false_type {};
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
struct is_fixed<ap_fixed_base<W, I, S, Q, O, N>> : std::true_type {};

/// Vitis's result widths for two ap_int operands (ap_int_base RType).
template <int W1, bool S1, int W2, bool S2>
struct int_rtype {
  static constexpr int logic_w = max_i(W1 + (S2 && !S1), W2 + (S1 && !S2));
  static constexpr bool any_s = S1 || S2;
  using mult = ap_int_base<W1 + W2, any_s>;
  using plus = ap_int_base<logic_w + 1, any_s>;
  using minus = ap_int_base<logic_w + 1, true>;
  using div = ap_int_base<W1 + S2, any_s>;
  using mod = ap_int_base<min_i(W1, W2 + (!S2 && S1)), S1>;
  using logic = ap_int_base<logic_w, any_s>;
  using cmp_bool = bool;  // the comparisons' return type, SFINAE-selected like the others
  /// Division and remainder run in a type that holds both operands (and -min).
  using work = storage_t<min_i(128, logic_w + (any_s ? 1 : 0)), any_s>;
};

/// Result types of A op B when the integer operators apply: both integer-like, one an ap_int
/// (or a bit/range view) and neither an ap_fixed (those use the fixed-point operators).
template <class A, class B, class = void>
struct int_result {};
template <class A, class B>
struct int_result<A, B,
                  std::enable_if_t<int_operand<A>::ok && int_operand<B>::ok &&
                                   (int_operand<A>::ap || int_operand<B>::ap)>>
    : int_rtype<int_operand<A>::w, int_operand<A>::s, int_operand<B>::w, int_operand<B>::s> {};

/// -1, 0, 1 comparing two raw integers of any of the four raw types by value.
template <class A, class B>
constexpr int cmp_raw(A a, B b) {
  HF_CSIM_IF_CONSTEXPR(raw_info<A>::sgn == raw_info<B>::sgn && raw_info<A>::bits == raw_info<B>::bits) {
    return a < b ? -1 : (a > b ? 1 : 0);
  } else {
    const bool na = is_neg(a), nb = is_neg(b);
    if (na != nb) return na ? -1 : 1;
    if (na) {
      const i128 x = i128(a), y = i128(b);
      return x < y ? -1 : (x > y ? 1 : 0);
    }
    const u128 x = u128(a), y = u128(b);
    return x < y ? -1 : (x > y ? 1 : 0);
  }
}

}  // namespace csim
}  // namespace hf

// ---- out-of-class members of ap_int_base ------------------------------------------------------

template <int W, bool S>
template <class O>
ap_int_base<W, S>::ap_int_base(const hf::csim::range_ref<O>& r) : V(hf::csim::resize<W, S>(r.get_raw())) {}
template <int W, bool S>
template <class O>
ap_int_base<W, S>::ap_int_base(const hf::csim::bit_ref<O>& b) : V(hf::csim::resize<W, S>(uint64_t(b.get()))) {}

template <int W, bool S>
hf::csim::range_ref<ap_int_base<W, S>> ap_int_base<W, S>::range(int hi, int lo) {
  return hf::csim::range_ref<ap_int_base>(*this, hi, lo);
}
template <int W, bool S>
ap_int_base<W, false> ap_int_base<W, S>::range(int hi, int lo) const {
  ap_int_base copy = *this;
  return hf::csim::range_ref<ap_int_base>(copy, hi, lo).get();
}
template <int W, bool S>
hf::csim::bit_ref<ap_int_base<W, S>> ap_int_base<W, S>::operator[](int i) {
  return hf::csim::bit_ref<ap_int_base>(*this, i);
}

// ---- binary operators: full-precision results (Vitis widths) ---------------------------------

#define HF_AP_INT_ARITH(OP, KIND)                                                                  \
  template <class A, class B>                                                                      \
  inline typename hf::csim::int_result<A, B>::KIND operator OP(const A& a, const B& b) {           \
    using R = typename hf::csim::int_result<A, B>::KIND;                                           \
    using RT = typename R::raw_type;                                                               \
    R r;                                                                                           \
    r.V = RT(RT(hf::csim::int_operand<A>::raw(a)) OP RT(hf::csim::int_operand<B>::raw(b)));        \
    return r;                                                                                      \
  }
// Both operands fit the result type, so the operation there is exact (no C overflow).
HF_AP_INT_ARITH(+, plus)
HF_AP_INT_ARITH(-, minus)
HF_AP_INT_ARITH(*, mult)
HF_AP_INT_ARITH(&, logic)
HF_AP_INT_ARITH(|, logic)
HF_AP_INT_ARITH(^, logic)
#undef HF_AP_INT_ARITH

/// Quotient truncated toward zero (C semantics). Division by zero is undefined, as in Vitis.
template <class A, class B>
inline typename hf::csim::int_result<A, B>::div operator/(const A& a, const B& b) {
  using R = typename hf::csim::int_result<A, B>::div;
  using WT = typename hf::csim::int_result<A, B>::work;
  R r;
  r.V = typename R::raw_type(WT(hf::csim::int_operand<A>::raw(a)) / WT(hf::csim::int_operand<B>::raw(b)));
  return r;
}
/// Remainder with the sign of the dividend (C semantics).
template <class A, class B>
inline typename hf::csim::int_result<A, B>::mod operator%(const A& a, const B& b) {
  using R = typename hf::csim::int_result<A, B>::mod;
  using WT = typename hf::csim::int_result<A, B>::work;
  R r;
  r.V = typename R::raw_type(WT(hf::csim::int_operand<A>::raw(a)) % WT(hf::csim::int_operand<B>::raw(b)));
  return r;
}

#define HF_AP_INT_CMP(OP)                                                                          \
  template <class A, class B>                                                                      \
  inline typename hf::csim::int_result<A, B>::cmp_bool operator OP(const A& a, const B& b) {       \
    return hf::csim::cmp_raw(hf::csim::int_operand<A>::raw(a), hf::csim::int_operand<B>::raw(b)) OP 0; \
  }
HF_AP_INT_CMP(==)
HF_AP_INT_CMP(!=)
HF_AP_INT_CMP(<)
HF_AP_INT_CMP(<=)
HF_AP_INT_CMP(>)
HF_AP_INT_CMP(>=)
#undef HF_AP_INT_CMP

// With a float or double the ap_int converts to that type and C arithmetic applies (Vitis).
#define HF_AP_INT_FLOAT_OP(OP, RET)                                                                \
  template <int W, bool S, class F, std::enable_if_t<std::is_floating_point<F>::value, int> = 0>       \
  inline RET operator OP(const ap_int_base<W, S>& a, F f) {                                        \
    return F(a.V) OP f;                                                                            \
  }                                                                                                \
  template <int W, bool S, class F, std::enable_if_t<std::is_floating_point<F>::value, int> = 0>       \
  inline RET operator OP(F f, const ap_int_base<W, S>& a) {                                        \
    return f OP F(a.V);                                                                            \
  }
HF_AP_INT_FLOAT_OP(+, F)
HF_AP_INT_FLOAT_OP(-, F)
HF_AP_INT_FLOAT_OP(*, F)
HF_AP_INT_FLOAT_OP(/, F)
HF_AP_INT_FLOAT_OP(==, bool)
HF_AP_INT_FLOAT_OP(!=, bool)
HF_AP_INT_FLOAT_OP(<, bool)
HF_AP_INT_FLOAT_OP(<=, bool)
HF_AP_INT_FLOAT_OP(>, bool)
HF_AP_INT_FLOAT_OP(>=, bool)
#undef HF_AP_INT_FLOAT_OP

// + - * & | ^ only need the low W bits of each operand, so they run modulo 2^W in one or two
// machine words (also when the full-precision result would exceed 128 bits); / and % need the
// exact quotient and go through the full-precision operators.
#define HF_AP_INT_COMPOUND_MOD(OP)                                                                 \
  template <int W, bool S>                                                                         \
  template <class B>                                                                               \
  ap_int_base<W, S>& ap_int_base<W, S>::operator OP##=(const B& b) {                               \
    using RB = decltype(hf::csim::int_operand<B>::raw(b));                                         \
    using U = hf::csim::wide_u_t<raw_type, RB>;                                                    \
    V = hf::csim::wrap_bits<W, S>(U(U(V) OP U(hf::csim::int_operand<B>::raw(b))));                 \
    return *this;                                                                                  \
  }
HF_AP_INT_COMPOUND_MOD(+)
HF_AP_INT_COMPOUND_MOD(-)
HF_AP_INT_COMPOUND_MOD(*)
HF_AP_INT_COMPOUND_MOD(&)
HF_AP_INT_COMPOUND_MOD(|)
HF_AP_INT_COMPOUND_MOD(^)
#undef HF_AP_INT_COMPOUND_MOD
#define HF_AP_INT_COMPOUND(OP)                                                                     \
  template <int W, bool S>                                                                         \
  template <class B>                                                                               \
  ap_int_base<W, S>& ap_int_base<W, S>::operator OP##=(const B& b) {                               \
    return *this = ap_int_base(*this OP b);                                                        \
  }
HF_AP_INT_COMPOUND(/)
HF_AP_INT_COMPOUND(%)
#undef HF_AP_INT_COMPOUND

template <int W, bool S>
inline std::ostream& operator<<(std::ostream& os, const ap_int_base<W, S>& x) {
  return os << hf::csim::to_dec(x.V);
}
