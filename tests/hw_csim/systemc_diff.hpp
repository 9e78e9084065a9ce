#pragma once
// Shared pieces of the differential tests of our ap_fixed / ap_int against SystemC's sc_fix /
// sc_signed (an independent implementation of the same quantisation, overflow and wrap rules):
// compile-time pseudo-random type configurations, random raw operands, exact SystemC values of
// our operands, and raw bit patterns of both sides.
#define SC_INCLUDE_FX
#include <ap_fixed.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <systemc>

namespace hf_test_sc {

using hf::csim::i128;
using hf::csim::u128;

constexpr uint64_t splitmix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

constexpr ap_q_mode kQ[7] = {AP_RND, AP_RND_ZERO, AP_RND_MIN_INF, AP_RND_INF, AP_RND_CONV, AP_TRN, AP_TRN_ZERO};
constexpr ap_o_mode kO[4] = {AP_WRAP, AP_SAT, AP_SAT_ZERO, AP_SAT_SYM};

/// The SystemC mode of each of ours: one to one.
inline sc_dt::sc_q_mode sc_q(ap_q_mode q) {
  switch (q) {
    case AP_RND: return sc_dt::SC_RND;
    case AP_RND_ZERO: return sc_dt::SC_RND_ZERO;
    case AP_RND_MIN_INF: return sc_dt::SC_RND_MIN_INF;
    case AP_RND_INF: return sc_dt::SC_RND_INF;
    case AP_RND_CONV: return sc_dt::SC_RND_CONV;
    case AP_TRN: return sc_dt::SC_TRN;
    case AP_TRN_ZERO: return sc_dt::SC_TRN_ZERO;
  }
  return sc_dt::SC_TRN;
}
inline sc_dt::sc_o_mode sc_o(ap_o_mode o) {
  switch (o) {
    case AP_SAT: return sc_dt::SC_SAT;
    case AP_SAT_ZERO: return sc_dt::SC_SAT_ZERO;
    case AP_SAT_SYM: return sc_dt::SC_SAT_SYM;
    case AP_WRAP: return sc_dt::SC_WRAP;
    case AP_WRAP_SM: return sc_dt::SC_WRAP_SM;
  }
  return sc_dt::SC_WRAP;
}
inline const char* q_name(ap_q_mode q) {
  static const char* n[] = {"AP_RND", "AP_RND_ZERO", "AP_RND_MIN_INF", "AP_RND_INF", "AP_RND_CONV", "AP_TRN", "AP_TRN_ZERO"};
  return n[q];
}
inline const char* o_name(ap_o_mode o) {
  static const char* n[] = {"AP_SAT", "AP_SAT_ZERO", "AP_SAT_SYM", "AP_WRAP", "AP_WRAP_SM"};
  return n[o];
}

/// Our fixed-point type's parameters at run time (the SystemC side is configured at run time).
struct FixedDesc {
  int w, i;
  bool s;
  ap_q_mode q;
  ap_o_mode o;
  int f() const { return w - i; }
  std::string name() const {
    std::ostringstream os;
    os << (s ? "ap_fixed<" : "ap_ufixed<") << w << "," << i << "," << q_name(q) << "," << o_name(o) << ">";
    return os.str();
  }
};
template <class T>
FixedDesc desc() {
  if constexpr (hf::csim::is_fixed<T>::value)
    return {T::width, T::iwidth, T::sign_flag, T::qmode, T::omode};
  else
    return {T::width, T::width, T::sign_flag, AP_TRN, AP_WRAP};
}

/// Target configuration K: widths 1..64 for K < kNarrow, 65..128 above; I from -8 to W + 8;
/// (Q, O) cycling through all 28 pairs.
constexpr int kNarrow = 224;
constexpr int kTargets = 256;
template <int K>
struct Target {
  static constexpr uint64_t h = splitmix(uint64_t(K) * 7919u + 1u);
  static constexpr int w = K < kNarrow ? 1 + int(h % 64) : 65 + int(h % 64);
  static constexpr int i = int((h >> 8) % uint64_t(w + 17)) - 8;
  static constexpr bool s = ((h >> 20) & 1u) != 0;
  static constexpr ap_q_mode q = kQ[K % 7];
  static constexpr ap_o_mode o = kO[(K / 7) % 4];
  using type = ap_fixed_base<w, i, s, q, o, 0>;
};

inline u128 mask(int w) { return ~u128(0) >> (128 - w); }
/// Two's complement value of w bits.
inline i128 sext(u128 b, int w) { return w == 128 ? i128(b) : i128(b << (128 - w)) >> (128 - w); }

/// The W raw bits of one of ours, zero-extended.
template <class T>
u128 bits(const T& x) {
  return u128(x.V) & mask(T::width);
}
/// One of ours holding the low W bits of b.
template <class T>
T from_bits(u128 b) {
  T x;
  x.V = hf::csim::wrap_bits<T::width, T::sign_flag>(b);
  return x;
}

/// The wl low bits of a SystemC fixed-point or integer value (via its bit range).
template <class X>
u128 sc_bits(const X& x, int wl) {
  if (wl <= 64) return u128(x.range(wl - 1, 0).to_uint64());
  return u128(x.range(63, 0).to_uint64()) | (u128(x.range(wl - 1, 64).to_uint64()) << 64);
}

inline std::string hex(u128 v) { return hf::csim::to_radix(v, 128, 16); }

/// Random raw bits of a w-bit type: the edge codes (0, +-1, min, max) one time in four, else
/// uniform bits or a small magnitude of either sign (values near zero are common).
inline u128 random_bits(std::mt19937_64& rng, int w, bool s) {
  const u128 r = (u128(rng()) << 64) | rng();
  const u128 m = mask(w);
  switch (rng() % 16) {
    case 0: return 0;
    case 1: return 1 & m;
    case 2: return m;
    case 3: return s ? (u128(1) << (w - 1)) : 0;             // min
    case 4: return s ? (m >> 1) : m;                         // max
    default: break;
  }
  const int keep = (rng() % 2) ? w : 1 + int(rng() % unsigned(w));
  u128 v = r >> (128 - keep);
  if (s && (rng() & 1)) v = ~v;
  return v & m;
}

/// The exact value of the w raw bits b (signed or not) times 2^-F, as a SystemC
/// arbitrary-precision value.
inline sc_dt::sc_fxval exact_value(u128 b, int w, bool s, int F) {
  const u128 x = s ? u128(sext(b, w)) : b;  // the value's two's complement in 128 bits
  sc_dt::sc_fxval v;
  if (s)
    v = sc_dt::sc_fxval(sc_dt::int64(i128(x) >> 64));
  else
    v = sc_dt::sc_fxval(sc_dt::uint64(x >> 64));
  v = (v << 64) + sc_dt::sc_fxval(sc_dt::uint64(x));
  return F >= 0 ? (v >> F) : (v << -F);
}
inline sc_dt::sc_fxval exact_value(u128 b, const FixedDesc& d) { return exact_value(b, d.w, d.s, d.f()); }

/// Quantises a SystemC value into the SystemC twin of the type d and returns its raw bits.
template <class V>
u128 sc_assign_bits(const FixedDesc& d, const V& v) {
  if (d.s) {
    sc_dt::sc_fix t(d.w, d.i, sc_q(d.q), sc_o(d.o));
    t = v;
    return sc_bits(t, d.w);
  }
  sc_dt::sc_ufix t(d.w, d.i, sc_q(d.q), sc_o(d.o));
  t = v;
  return sc_bits(t, d.w);
}

/// Counts comparisons and reports the first few mismatches of one test.
struct Tally {
  long long cases = 0;
  int failures = 0;
  void check(u128 ours, u128 theirs, const std::string& what) {
    ++cases;
    if (ours != theirs && ++failures <= 20)
      ADD_FAILURE() << what << ": ours " << hex(ours) << " SystemC " << hex(theirs);
  }
};

}  // namespace hf_test_sc
