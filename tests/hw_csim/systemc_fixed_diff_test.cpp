// Differential test: our ap_fixed / ap_ufixed against SystemC's sc_fix / sc_ufix, bit for bit
// after each assignment. 256 target types (W 1..64, and 65..128 for 32 of them; I from -8 to
// W + 8; signed and unsigned; every quantisation x overflow pair) each receive random doubles
// (many exact ties and overflows), values of 12 other fixed / int types, and the + - * (and +=)
// results of two of those, computed by us at Vitis's full-precision result types and by SystemC
// as exact arbitrary-precision values. Fixed seeds.
//
// Only our side is compiled per type (tiny functions behind pointers); the loops, random inputs
// and SystemC's runtime-configured sc_fix run in ordinary code, which keeps this file's build
// time reasonable.
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "systemc_diff.hpp"

namespace {

using namespace hf_test_sc;

/// Source and operand types: narrow and wide, I < 0 and I > W, ap_int operands.
using Sources = std::tuple<ap_fixed<16, 8>, ap_fixed<32, 16>, ap_ufixed<24, 4>, ap_fixed<12, 20>,
                           ap_ufixed<10, -3>, ap_fixed<64, 32>, ap_ufixed<64, 60>, ap_fixed<40, -2>,
                           ap_int<32>, ap_uint<7>, ap_fixed<128, 64>, ap_ufixed<100, -10>>;
constexpr int kSources = std::tuple_size_v<Sources>;
constexpr int kOperands = 10;  // the first ten: products stay within 128 bits
template <int J>
using Src = std::tuple_element_t<J, Sources>;

// ---- our side, one small function per type -------------------------------------------------

using FromDouble = u128 (*)(double);
using FromBits = u128 (*)(u128);
/// sum, difference, product, and a += b, a -= b (a converted into the target first) of two
/// operands' raw bits.
using Ops = bool (*)(u128 a, u128 b, u128 out[5]);

template <class T>
u128 ours_from_double(double d) {
  return bits(T(d));
}
template <class T, class S>
u128 ours_from_bits(u128 b) {
  return bits(T(from_bits<S>(b)));
}
template <class T, class A, class B>
bool ours_ops(u128 ra, u128 rb, u128 out[5]) {
  const A a = from_bits<A>(ra);
  const B b = from_bits<B>(rb);
  out[0] = bits(T(a + b));
  out[1] = bits(T(a - b));
  out[2] = bits(T(a * b));
  // Compound assignment compiles where its work type (see ap_fixed_base::add_assign) or else the
  // full-precision T +- B fits 128 bits; of the targets here, only some 127- and 128-bit ones fail.
  constexpr int d = (B::width - hf::csim::fixed_operand<B>::i) - (T::width - T::iwidth);
  constexpr int aw = d > 0 ? hf::csim::max_i(B::width + 1 - d, 1) : B::width + 1 - d;
  constexpr bool narrow_work = hf::csim::max_i(T::width + !T::sign_flag, aw) + 2 <= 128;
  if constexpr (narrow_work ||
                hf::csim::fixed_result<T, B>::logic_i + 1 + hf::csim::fixed_result<T, B>::logic_f <= 128) {
    T acc = a;
    acc += b;
    out[3] = bits(acc);
    acc = a;
    acc -= b;
    out[4] = bits(acc);
    return true;
  }
  return false;
}

struct TargetFns {
  FixedDesc t;
  FromDouble from_double;
  std::vector<FromBits> from_src;  // one per source type
  FixedDesc a, b;                  // this target's two operand types
  Ops ops;
};

template <int K, int... J>
TargetFns target_fns(std::integer_sequence<int, J...>) {
  using T = typename Target<K>::type;
  using A = Src<K % kOperands>;
  using B = Src<(K * 7 + 3) % kOperands>;
  return {desc<T>(), &ours_from_double<T>, {&ours_from_bits<T, Src<J>>...}, desc<A>(), desc<B>(), &ours_ops<T, A, B>};
}
template <int... K>
std::vector<TargetFns> all_targets(std::integer_sequence<int, K...>) {
  return {target_fns<K>(std::make_integer_sequence<int, kSources>())...};
}
template <int... J>
std::vector<FixedDesc> all_sources(std::integer_sequence<int, J...>) {
  return {desc<Src<J>>()...};
}

// ---- inputs and the comparison (ordinary code) ------------------------------------------------

/// Doubles around the target's range and resolution: exact multiples of 2^-(F + e) (e = 1 gives
/// ties, larger e near-ties), values past both ends, tiny and huge magnitudes, signed zero.
double random_double(std::mt19937_64& rng, const FixedDesc& t) {
  const int kind = int(rng() % 8);
  if (kind == 0) {
    const double m = std::ldexp(double(int64_t(rng() >> 11)), -52) * ((rng() & 1) ? 1 : -1);
    return std::ldexp(m, int(rng() % 2000) - 1000);  // finite (SystemC rejects inf and NaN)
  }
  if (kind == 1) return (rng() & 1) ? 0.0 : -0.0;
  const int e = kind == 2 ? 1 : int(rng() % 12);
  const int mag = int(rng() % unsigned(t.w + 4));  // up to 4 bits past the range
  const int64_t k = mag >= 62 ? int64_t(rng() >> 2) : int64_t(rng() % (uint64_t(1) << mag)) + 1;
  const double v = std::ldexp(double(k), -t.f() - e + (mag >= 62 ? mag - 61 : 0));
  return (rng() & 1) ? v : -v;
}

TEST(SystemCDiff, FixedConversionsAndArithmeticBitForBit) {
  const std::vector<TargetFns> targets = all_targets(std::make_integer_sequence<int, kTargets>());
  const std::vector<FixedDesc> sources = all_sources(std::make_integer_sequence<int, kSources>());
  Tally conv, src, arith;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const TargetFns& T = targets[k];
    const std::string tn = T.t.name();
    std::mt19937_64 rng(1000 + k);
    for (int n = 0; n < 300; ++n) {
      const double d = random_double(rng, T.t);
      std::ostringstream what;
      what.precision(17);
      what << tn << " = " << d;
      conv.check(T.from_double(d), sc_assign_bits(T.t, d), what.str());
    }
    for (int j = 0; j < kSources; ++j) {
      for (int n = 0; n < 40; ++n) {
        const u128 b = random_bits(rng, sources[j].w, sources[j].s);
        src.check(T.from_src[j](b), sc_assign_bits(T.t, exact_value(b, sources[j])),
                  tn + " = " + sources[j].name() + " raw " + hex(b));
      }
    }
    for (int n = 0; n < 60; ++n) {
      const u128 a = random_bits(rng, T.a.w, T.a.s), b = random_bits(rng, T.b.w, T.b.s);
      const sc_dt::sc_fxval va = exact_value(a, T.a), vb = exact_value(b, T.b);
      const std::string args =
          " of " + T.a.name() + " raw " + hex(a) + " and " + T.b.name() + " raw " + hex(b);
      u128 out[5];
      const bool has_acc = T.ops(a, b, out);
      arith.check(out[0], sc_assign_bits(T.t, va + vb), tn + " = +" + args);
      arith.check(out[1], sc_assign_bits(T.t, va - vb), tn + " = -" + args);
      arith.check(out[2], sc_assign_bits(T.t, va * vb), tn + " = *" + args);
      if (has_acc) {
        // a quantised into T first, then the exact sum quantised again.
        sc_dt::sc_fxval ta;
        if (T.t.s) {
          sc_dt::sc_fix t(T.t.w, T.t.i, sc_q(T.t.q), sc_o(T.t.o));
          t = va;
          ta = t;
        } else {
          sc_dt::sc_ufix t(T.t.w, T.t.i, sc_q(T.t.q), sc_o(T.t.o));
          t = va;
          ta = t;
        }
        arith.check(out[3], sc_assign_bits(T.t, ta + vb), tn + " += " + args);
        arith.check(out[4], sc_assign_bits(T.t, ta - vb), tn + " -= " + args);
      }
    }
  }
  std::printf("[ sc diff  ] from double %lld, from other fixed/int types %lld, + - * += -= %lld cases\n",
              conv.cases, src.cases, arith.cases);
  EXPECT_EQ(conv.failures + src.failures + arith.failures, 0);
  EXPECT_GT(conv.cases + src.cases + arith.cases, 200000);
}

/// The exact-value builder itself: SystemC's value of a raw code equals to_double where the
/// double is exact.
TEST(SystemCDiff, ExactValueBuilderAgreesWithDoubles) {
  std::mt19937_64 rng(5);
  for (int n = 0; n < 1000; ++n) {
    using A = ap_fixed<40, -2>;
    using B = ap_ufixed<24, 30>;
    const u128 a = random_bits(rng, 40, true);
    ASSERT_EQ(exact_value(a, desc<A>()).to_double(), from_bits<A>(a).to_double());
    const u128 b = random_bits(rng, 24, false);
    ASSERT_EQ(exact_value(b, desc<B>()).to_double(), from_bits<B>(b).to_double());
  }
}

}  // namespace
