// Our ap_fixed / ap_ufixed (src/hw/csim/ap_fixed.h) against hand-computed values: every
// quantisation mode on positive and negative values and ties, every overflow mode at both ends,
// Vitis's result types, conversions and bit access.
#include <ap_fixed.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <type_traits>

namespace {

template <class T>
double q(double x) {
  return T(x).to_double();
}

// ---- quantisation: ap_fixed<8, 8> has resolution 1, so each result is an integer -----------

struct QCase {
  double x;
  double trn, trn_zero, rnd, rnd_zero, rnd_min_inf, rnd_inf, rnd_conv;
};
// Hand-computed: TRN floors, TRN_ZERO truncates toward 0, the RND modes round to nearest and
// break ties toward +inf (RND), 0 (RND_ZERO), -inf (RND_MIN_INF), away from 0 (RND_INF), even
// (RND_CONV).
const QCase kQCases[] = {
    {2.5, 2, 2, 3, 2, 2, 3, 2},        {-2.5, -3, -2, -2, -2, -3, -3, -2},
    {3.5, 3, 3, 4, 3, 3, 4, 4},        {-3.5, -4, -3, -3, -3, -4, -4, -4},
    {2.4, 2, 2, 2, 2, 2, 2, 2},        {-2.4, -3, -2, -2, -2, -2, -2, -2},
    {2.6, 2, 2, 3, 3, 3, 3, 3},        {-2.6, -3, -2, -3, -3, -3, -3, -3},
    {2.0, 2, 2, 2, 2, 2, 2, 2},        {-2.0, -2, -2, -2, -2, -2, -2, -2},
    {0.5, 0, 0, 1, 0, 0, 1, 0},        {-0.5, -1, 0, 0, 0, -1, -1, 0},
    {-0.25, -1, 0, 0, 0, 0, 0, 0},     {0.75, 0, 0, 1, 1, 1, 1, 1},
};

TEST(ApFixedQuantise, EveryModeFromDouble) {
  for (const QCase& c : kQCases) {
    SCOPED_TRACE(c.x);
    EXPECT_EQ((q<ap_fixed<8, 8, AP_TRN>>(c.x)), c.trn);
    EXPECT_EQ((q<ap_fixed<8, 8, AP_TRN_ZERO>>(c.x)), c.trn_zero);
    EXPECT_EQ((q<ap_fixed<8, 8, AP_RND>>(c.x)), c.rnd);
    EXPECT_EQ((q<ap_fixed<8, 8, AP_RND_ZERO>>(c.x)), c.rnd_zero);
    EXPECT_EQ((q<ap_fixed<8, 8, AP_RND_MIN_INF>>(c.x)), c.rnd_min_inf);
    EXPECT_EQ((q<ap_fixed<8, 8, AP_RND_INF>>(c.x)), c.rnd_inf);
    EXPECT_EQ((q<ap_fixed<8, 8, AP_RND_CONV>>(c.x)), c.rnd_conv);
  }
}

TEST(ApFixedQuantise, EveryModeBetweenFixedTypes) {
  // -2.5625 = -41/16 into steps of 1/4: -10.25 steps; -2.625 = -10.5 steps (a tie).
  const ap_fixed<8, 4> a = -2.5625, t = -2.625, p = 2.625;
  EXPECT_EQ((ap_fixed<6, 4, AP_TRN>(a).to_double()), -2.75);
  EXPECT_EQ((ap_fixed<6, 4, AP_TRN_ZERO>(a).to_double()), -2.5);
  EXPECT_EQ((ap_fixed<6, 4, AP_RND>(a).to_double()), -2.5);
  EXPECT_EQ((ap_fixed<6, 4, AP_RND>(t).to_double()), -2.5);
  EXPECT_EQ((ap_fixed<6, 4, AP_RND_ZERO>(t).to_double()), -2.5);
  EXPECT_EQ((ap_fixed<6, 4, AP_RND_MIN_INF>(t).to_double()), -2.75);
  EXPECT_EQ((ap_fixed<6, 4, AP_RND_INF>(t).to_double()), -2.75);
  EXPECT_EQ((ap_fixed<6, 4, AP_RND_CONV>(t).to_double()), -2.5);   // -10 is even
  EXPECT_EQ((ap_fixed<6, 4, AP_RND_CONV>(p).to_double()), 2.5);
  EXPECT_EQ((ap_fixed<6, 4, AP_RND_INF>(p).to_double()), 2.75);
  EXPECT_EQ((ap_fixed<6, 4, AP_TRN>(p).to_double()), 2.5);
  // Unsigned source into a signed target and back.
  const ap_ufixed<8, 4> u = 13.8125;  // 221 / 16
  EXPECT_EQ((ap_fixed<8, 6, AP_RND>(u).to_double()), 13.75);  // 55.25 quarter steps
  EXPECT_EQ((ap_ufixed<4, 4, AP_RND_CONV>(ap_fixed<8, 4>(-2.5)).to_double()), 14.0);  // -2 wraps
}

TEST(ApFixedQuantise, FromIntAndFloat) {
  EXPECT_EQ((ap_fixed<16, 8>(-3).to_double()), -3.0);
  EXPECT_EQ((ap_fixed<16, 8>(1.25f).to_double()), 1.25);
  EXPECT_EQ((ap_fixed<16, 8>(true).to_double()), 1.0);
  EXPECT_EQ((ap_fixed<16, 8>(ap_int<4>(-5)).to_double()), -5.0);
  EXPECT_EQ((ap_fixed<16, 8, AP_RND>(1.0 / 3).to_double()), 85.0 / 256);   // 85.33 -> 85
  EXPECT_EQ((ap_fixed<16, 8, AP_RND>(-1.0 / 3).to_double()), -85.0 / 256);
  EXPECT_EQ((ap_fixed<16, 8, AP_TRN>(-1.0 / 3).to_double()), -86.0 / 256);
  EXPECT_EQ((ap_fixed<16, 8>(0.0).V), 0);
  EXPECT_EQ((ap_fixed<16, 8>(std::nan("")).V), 0);
  EXPECT_EQ((ap_fixed<16, 8, AP_TRN, AP_SAT>(1.0 / 0.0).to_double()), 127.99609375);
  EXPECT_EQ((ap_fixed<16, 8, AP_TRN, AP_SAT>(-1.0 / 0.0).to_double()), -128.0);
  // Tiny values: far below the LSB.
  EXPECT_EQ((ap_fixed<16, 8, AP_TRN>(-1e-300).to_double()), -1.0 / 256);
  EXPECT_EQ((ap_fixed<16, 8, AP_RND>(-1e-300).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<16, 8, AP_TRN_ZERO>(-1e-300).to_double()), 0.0);
  // Huge values wrap to their low bits: 2^70 + 3 * 2^-8 is not a double, 2^70 is -> 0.
  EXPECT_EQ((ap_fixed<16, 8>(0x1p70).V), 0);
}

TEST(ApFixedQuantise, VitisUserGuideExamples) {
  // UG1399 "Quantization Modes" (1.25 is a tie between 1.0 and 1.5 at one fractional bit).
  EXPECT_EQ((ap_fixed<3, 2, AP_RND, AP_SAT>(1.25).to_double()), 1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND, AP_SAT>(-1.25).to_double()), -1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_ZERO, AP_SAT>(1.25).to_double()), 1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_ZERO, AP_SAT>(-1.25).to_double()), -1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_MIN_INF, AP_SAT>(1.25).to_double()), 1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_MIN_INF, AP_SAT>(-1.25).to_double()), -1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_INF, AP_SAT>(1.25).to_double()), 1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_INF, AP_SAT>(-1.25).to_double()), -1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_CONV, AP_SAT>(1.25).to_double()), 1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_CONV, AP_SAT>(-1.25).to_double()), -1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_TRN, AP_SAT>(1.25).to_double()), 1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_TRN, AP_SAT>(-1.25).to_double()), -1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_TRN_ZERO, AP_SAT>(1.25).to_double()), 1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_TRN_ZERO, AP_SAT>(-1.25).to_double()), -1.0);
  // UG1399 "Overflow Modes".
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT>(19.0).to_double()), 7.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT>(-19.0).to_double()), -8.0);
  EXPECT_EQ((ap_ufixed<4, 4, AP_RND, AP_SAT>(19.0).to_double()), 15.0);
  EXPECT_EQ((ap_ufixed<4, 4, AP_RND, AP_SAT>(-19.0).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT_ZERO>(19.0).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT_ZERO>(-19.0).to_double()), 0.0);
  EXPECT_EQ((ap_ufixed<4, 4, AP_RND, AP_SAT_ZERO>(19.0).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT_SYM>(19.0).to_double()), 7.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT_SYM>(-19.0).to_double()), -7.0);
  EXPECT_EQ((ap_ufixed<4, 4, AP_RND, AP_SAT_SYM>(-19.0).to_double()), 0.0);
  // UG1399 "Overview": 1.5 and -1.5 in ap_fixed<18, 6, AP_RND> are 0x01800 and 0x3e800.
  EXPECT_EQ((ap_fixed<18, 6, AP_RND>(1.5).range().to_uint()), 0x01800u);
  EXPECT_EQ((ap_fixed<18, 6, AP_RND>(-1.5).range().to_uint()), 0x3e800u);
  // UG1399 "Fixed-Point Identifier Summary": negative I.
  EXPECT_EQ((ap_fixed<2, 0>(-0.5).to_double()), -0.5);
  EXPECT_EQ((ap_ufixed<1, 0>(0.5).to_double()), 0.5);
  EXPECT_EQ((ap_ufixed<1, -1>(0.25).to_double()), 0.25);
}

// ---- overflow ------------------------------------------------------------------------------

TEST(ApFixedOverflow, SaturateBothEnds) {
  using S = ap_fixed<8, 4, AP_TRN, AP_SAT>;  // [-8, 7.9375]
  EXPECT_EQ((q<S>(100.0)), 7.9375);
  EXPECT_EQ((q<S>(-100.0)), -8.0);
  EXPECT_EQ((q<S>(7.9375)), 7.9375);
  EXPECT_EQ((q<S>(-8.0)), -8.0);
  using U = ap_ufixed<8, 4, AP_TRN, AP_SAT>;  // [0, 15.9375]
  EXPECT_EQ((q<U>(-1.0)), 0.0);
  EXPECT_EQ((q<U>(-0.01)), 0.0);
  EXPECT_EQ((q<U>(20.0)), 15.9375);
  EXPECT_EQ((ap_fixed<8, 4, AP_TRN, AP_SAT_ZERO>(100.0).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<8, 4, AP_TRN, AP_SAT_SYM>(-100.0).to_double()), -7.9375);
  EXPECT_EQ((ap_fixed<8, 4, AP_TRN, AP_SAT_SYM>(100.0).to_double()), 7.9375);
  // Rounding up into overflow saturates (7.99 * 16 = 127.84 rounds to 128).
  EXPECT_EQ((ap_fixed<8, 4, AP_RND, AP_SAT>(7.99).to_double()), 7.9375);
  EXPECT_EQ((ap_fixed<8, 4, AP_RND, AP_WRAP>(7.99).to_double()), -8.0);
  // Saturating from a wider fixed type and from an int.
  EXPECT_EQ((q<S>(ap_fixed<32, 16>(-9.5).to_double())), -8.0);
  EXPECT_EQ((S(ap_fixed<32, 16>(9.5)).to_double()), 7.9375);
  EXPECT_EQ((S(1000).to_double()), 7.9375);
  EXPECT_EQ((U(-1000).to_double()), 0.0);
  EXPECT_EQ((ap_ufixed<8, 4, AP_TRN, AP_SAT>(ap_fixed<8, 4>(-0.0625)).to_double()), 0.0);
}

TEST(ApFixedOverflow, WrapAround) {
  EXPECT_EQ((q<ap_fixed<8, 4>>(8.0)), -8.0);       // raw 128 -> -128
  EXPECT_EQ((q<ap_fixed<8, 4>>(9.5)), -6.5);       // raw 152 -> -104
  EXPECT_EQ((q<ap_fixed<8, 4>>(-8.0625)), 7.9375); // raw -129 -> 127
  EXPECT_EQ((q<ap_ufixed<8, 4>>(-1.0)), 15.0);     // raw -16 -> 240
  EXPECT_EQ((q<ap_ufixed<8, 4>>(16.5)), 0.5);
  ap_fixed<8, 4> a = 7.5;
  a += 1;  // 8.5 -> -7.5
  EXPECT_EQ(a.to_double(), -7.5);
  ap_fixed<8, 4, AP_TRN, AP_SAT> s = 7.5;
  s += 1;
  EXPECT_EQ(s.to_double(), 7.9375);
}

TEST(ApFixedOverflow, IntegerBitsOutsideZeroToW) {
  // I < 0: ap_fixed<4, -2> has F = 6, range [-0.125, 0.109375].
  EXPECT_EQ((q<ap_fixed<4, -2>>(0.05)), 3.0 / 64);
  EXPECT_EQ((q<ap_fixed<4, -2, AP_RND>>(0.05)), 3.0 / 64);
  EXPECT_EQ((q<ap_fixed<4, -2, AP_TRN, AP_SAT>>(1.0)), 7.0 / 64);
  EXPECT_EQ((q<ap_fixed<4, -2>>(0.125)), -0.125);  // raw 8 wraps to -8
  // I > W: ap_fixed<4, 8> has F = -4, steps of 16, range [-128, 112].
  EXPECT_EQ((q<ap_fixed<4, 8>>(100.0)), 96.0);
  EXPECT_EQ((q<ap_fixed<4, 8, AP_RND>>(104.0)), 112.0);
  EXPECT_EQ((q<ap_fixed<4, 8, AP_RND>>(120.0)), -128.0);  // 7.5 steps -> 8 -> wraps
  EXPECT_EQ((q<ap_fixed<4, 8, AP_RND, AP_SAT>>(120.0)), 112.0);
  EXPECT_EQ((ap_fixed<4, 8>(ap_fixed<16, 12>(-20.5)).to_double()), -32.0);
  // Product of the two keeps W1 + W2 bits and I1 + I2.
  const auto p = ap_fixed<4, -2>(0.0625) * ap_fixed<4, 8>(32.0);
  static_assert(std::is_same_v<decltype(p), const ap_fixed<8, 6>>);
  EXPECT_EQ(p.to_double(), 2.0);
}

// ---- result types (Vitis ap_fixed_base RType) ---------------------------------------------

TEST(ApFixedTypes, ResultWidthsFollowVitis) {
  using F32 = ap_fixed<32, 16>;
  using F16 = ap_fixed<16, 8>;
  using U16 = ap_ufixed<16, 8>;
  static_assert(std::is_same_v<decltype(F32() * F32()), ap_fixed<64, 32>>);
  static_assert(std::is_same_v<decltype(F32() + F32()), ap_fixed<33, 17>>);
  static_assert(std::is_same_v<decltype(F16() + ap_fixed<20, 4>()), ap_fixed<25, 9>>);
  static_assert(std::is_same_v<decltype(U16() + U16()), ap_ufixed<17, 9>>);
  static_assert(std::is_same_v<decltype(U16() - U16()), ap_fixed<17, 9>>);
  static_assert(std::is_same_v<decltype(F16() + U16()), ap_fixed<18, 10>>);
  static_assert(std::is_same_v<decltype(U16() * F16()), ap_fixed<32, 16>>);
  static_assert(std::is_same_v<decltype(F16() / F16()), ap_fixed<25, 17>>);
  static_assert(std::is_same_v<decltype(U16() / U16()), ap_ufixed<24, 16>>);
  static_assert(std::is_same_v<decltype(F16() / U16()), ap_fixed<24, 16>>);
  static_assert(std::is_same_v<decltype(-U16()), ap_fixed<17, 9>>);
  static_assert(std::is_same_v<decltype(-F16()), ap_fixed<17, 9>>);
  // An int is ap_fixed<32, 32>, an ap_int<W> is ap_fixed<W, W>, a bool ap_ufixed<1, 1>.
  static_assert(std::is_same_v<decltype(F16() * 2), ap_fixed<48, 40>>);
  static_assert(std::is_same_v<decltype(2 * F16()), ap_fixed<48, 40>>);
  static_assert(std::is_same_v<decltype(F16() + 1), ap_fixed<41, 33>>);
  static_assert(std::is_same_v<decltype(U16() + 1u), ap_ufixed<41, 33>>);
  static_assert(std::is_same_v<decltype(F16() * ap_int<8>()), ap_fixed<24, 16>>);
  static_assert(std::is_same_v<decltype(F16() * ap_uint<8>()), ap_fixed<24, 16>>);
  static_assert(std::is_same_v<decltype(F16() + ap_uint<8>()), ap_fixed<18, 10>>);
  // Modes of the operands do not carry into results (Vitis: results are AP_TRN, AP_WRAP).
  static_assert(std::is_same_v<decltype(ap_fixed<8, 4, AP_RND, AP_SAT>() * ap_fixed<8, 4, AP_RND, AP_SAT>()),
                               ap_fixed<16, 8>>);
  // Shifts keep the type.
  static_assert(std::is_same_v<decltype(F16() << 3), F16>);
  static_assert(std::is_same_v<decltype(U16() >> 3), U16>);
  SUCCEED();
}

TEST(ApFixedArith, FullPrecisionValues) {
  const ap_fixed<16, 8> a = 7.5, b = -2.25, c = 3.0;
  EXPECT_EQ((a * b).to_double(), -16.875);
  EXPECT_EQ((a + b).to_double(), 5.25);
  EXPECT_EQ((b - a).to_double(), -9.75);
  EXPECT_EQ((a / ap_fixed<16, 8>(2)).to_double(), 3.75);
  // (-7 * 256 << 8) / (3 * 256) = -597.33 -> -597 (toward zero), F = 8.
  EXPECT_EQ((ap_fixed<16, 8>(-7) / c).to_double(), -597.0 / 256);
  EXPECT_EQ((ap_ufixed<16, 8>(7) / ap_ufixed<16, 8>(3)).to_double(), 597.0 / 256);
  EXPECT_EQ((a * 2).to_double(), 15.0);
  EXPECT_EQ((a - 10).to_double(), -2.5);
  EXPECT_EQ((10 - a).to_double(), 2.5);
  EXPECT_EQ((a * ap_int<4>(-3)).to_double(), -22.5);
  // Unsigned minus unsigned is signed.
  EXPECT_EQ((ap_ufixed<8, 4>(1.0) - ap_ufixed<8, 4>(3.5)).to_double(), -2.5);
  // The most negative value negates exactly (one more bit).
  EXPECT_EQ((-ap_fixed<8, 4>(-8.0)).to_double(), 8.0);
  // Compound assignment quantises into the left type with its modes.
  ap_fixed<8, 4, AP_RND> r = 1.0;
  r *= ap_fixed<8, 4>(0.0625 * 3);  // 0.1875 exactly representable
  EXPECT_EQ(r.to_double(), 0.1875);
  r /= 2;  // the quotient keeps F = 4 and truncates toward zero: 3 / 2 LSB -> 1 LSB
  EXPECT_EQ(r.to_double(), 0.0625);
  ap_fixed<8, 4> t = 1.0;
  t /= 3;  // 0.3333: the quotient has F = 4 (truncated toward zero) -> 5/16
  EXPECT_EQ(t.to_double(), 0.3125);
  t -= ap_fixed<8, 4>(0.5);
  EXPECT_EQ(t.to_double(), -0.1875);
  ++t;
  EXPECT_EQ(t.to_double(), 0.8125);
  t--;
  EXPECT_EQ(t.to_double(), -0.1875);
  // acc += a * b, the kernels' multiply-accumulate.
  ap_fixed<32, 16> acc = 0;
  for (int i = 0; i < 10; ++i) acc += ap_fixed<32, 16>(0.1) * ap_fixed<32, 16>(-0.3);
  const double lsb = 1.0 / 65536;
  EXPECT_NEAR(acc.to_double(), -0.3, 10 * lsb);
}

TEST(ApFixedArith, CompoundAddRoundsTheExactSum) {
  // -2 + -0.5 = -2.5 and 3 + 0.5 = 3.5 exactly: each mode's tie rule on the sum's sign and parity.
  auto add = [](auto acc, double b) {
    acc += ap_fixed<8, 4>(b);
    return acc.to_double();
  };
  EXPECT_EQ(add(ap_fixed<8, 8, AP_TRN>(-2), -0.5), -3.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_TRN_ZERO>(-2), -0.5), -2.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND>(-2), -0.5), -2.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND_ZERO>(-2), -0.5), -2.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND_MIN_INF>(-2), -0.5), -3.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND_INF>(-2), -0.5), -3.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND_CONV>(-2), -0.5), -2.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND_CONV>(3), 0.5), 4.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND_CONV>(2), 0.5), 2.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_TRN_ZERO>(1), -1.25), 0.0);   // -0.25 toward zero
  EXPECT_EQ(add(ap_fixed<8, 8, AP_TRN_ZERO>(-1), 1.25), 0.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND_ZERO>(1), -1.5), 0.0);    // -0.5: tie toward zero
  EXPECT_EQ(add(ap_fixed<8, 8, AP_RND_INF>(1), -1.5), -1.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_TRN, AP_SAT>(127), 1.0), 127.0);
  EXPECT_EQ(add(ap_fixed<8, 8, AP_TRN, AP_SAT>(-128), -0.0625), -128.0);
  EXPECT_EQ(add(ap_ufixed<8, 8, AP_TRN, AP_SAT>(0), -0.0625), 0.0);
  EXPECT_EQ(add(ap_fixed<8, 8>(127), 1.0), -128.0);
  ap_fixed<8, 8, AP_RND> s = 5;
  s -= ap_fixed<8, 4>(2.5);  // 2.5: tie up
  EXPECT_EQ(s.to_double(), 3.0);
  s -= ap_fixed<8, 4>(-7.5);  // 10.5 -> 11
  EXPECT_EQ(s.to_double(), 11.0);
  ap_fixed<8, 8, AP_TRN, AP_SAT> m = -100;
  m -= ap_fixed<8, 8>(-128);  // +128 exactly: 28
  EXPECT_EQ(m.to_double(), 28.0);
  // Wide operands whose full-precision sum would exceed 128 bits still accumulate exactly.
  ap_fixed<64, 40, AP_RND> w = 1000;
  w += ap_fixed<120, 0>(0.25);  // Vitis's sum type would be ap_fixed<161, 41>
  EXPECT_EQ(w.to_double(), 1000.25);
  w -= ap_fixed<64, 64>(2000);
  EXPECT_EQ(w.to_double(), -999.75);
}

TEST(ApFixedQuantise, TieAtAShiftOfTheWholeWord) {
  // ap_fixed<64, 0>'s most negative value is -0.5: into ap_fixed<8, 8> the dropped bits are the
  // whole 64-bit word, and it is an exact tie.
  const ap_fixed<64, 0> h = ap_fixed<64, 0>::from_raw(INT64_MIN);
  EXPECT_EQ(h.to_double(), -0.5);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND>(h).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND_ZERO>(h).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND_MIN_INF>(h).to_double()), -1.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND_INF>(h).to_double()), -1.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND_CONV>(h).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_TRN>(h).to_double()), -1.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_TRN_ZERO>(h).to_double()), 0.0);
  const ap_ufixed<64, 0> u = ap_ufixed<64, 0>::from_raw(uint64_t(1) << 63);  // +0.5
  EXPECT_EQ((ap_fixed<8, 8, AP_RND>(u).to_double()), 1.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND_ZERO>(u).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND_CONV>(u).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND>(ap_fixed<128, 0>(-0.5)).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_RND_INF>(ap_fixed<128, 0>(-0.5)).to_double()), -1.0);
  // Shifted past the whole word: far below half an LSB.
  EXPECT_EQ((ap_fixed<8, 8, AP_RND_INF>(ap_fixed<64, -10>::from_raw(INT64_MIN)).to_double()), 0.0);
  EXPECT_EQ((ap_fixed<8, 8, AP_TRN>(ap_fixed<64, -10>::from_raw(INT64_MIN)).to_double()), -1.0);
}

TEST(ApFixedCompare, ByExactValue) {
  const ap_fixed<16, 8> a = 2.5;
  const ap_ufixed<8, 4> b = 2.5;
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a != b);
  EXPECT_TRUE((ap_fixed<16, 8>(-1) < ap_ufixed<8, 8>(255)));
  EXPECT_TRUE((ap_fixed<16, 8>(-0.5) < 0));
  EXPECT_TRUE((0 > ap_fixed<16, 8>(-0.5)));
  EXPECT_TRUE(a > 2);
  EXPECT_TRUE(a < 3u);
  EXPECT_TRUE(a == 2.5);
  EXPECT_TRUE(a < 2.6f);
  EXPECT_TRUE(2.4 < a);
  EXPECT_TRUE(a >= ap_int<4>(2));
  EXPECT_TRUE((ap_fixed<4, 8>(32) == ap_fixed<4, -2>(0) + 32));
  EXPECT_TRUE((ap_fixed<8, 4>(-1) <= ap_fixed<8, 4>(-1)));
}

// ---- conversions ----------------------------------------------------------------------------

TEST(ApFixedConvert, ToCTypes) {
  const ap_fixed<16, 8> n = -2.75, p = 2.75;
  EXPECT_EQ(n.to_int(), -2);  // toward zero, as a C cast
  EXPECT_EQ(p.to_int(), 2);
  EXPECT_EQ(n.to_long(), -2);
  EXPECT_EQ(n.to_int64(), -2);
  EXPECT_EQ(p.to_uint(), 2u);
  EXPECT_EQ(n.to_double(), -2.75);
  EXPECT_EQ(n.to_float(), -2.75f);
  EXPECT_EQ((ap_fixed<16, 8>(-0.5).to_int()), 0);
  EXPECT_EQ((ap_fixed<8, 12>(-32).to_int()), -32);
  EXPECT_EQ((ap_fixed<8, -2>(0.1).to_int()), 0);
  // Implicit conversions (Vitis converts to every C arithmetic type).
  const double d = n;
  const float f = p;
  const int i = n;
  const bool z = ap_fixed<8, 4>(0);
  EXPECT_EQ(d, -2.75);
  EXPECT_EQ(f, 2.75f);
  EXPECT_EQ(i, -2);
  EXPECT_FALSE(z);
  // ap_int from ap_fixed: toward zero, then the low bits.
  EXPECT_EQ((ap_int<8>(n).to_int()), -2);
  EXPECT_EQ((ap_uint<2>(ap_fixed<16, 8>(7.9)).to_int()), 3);
  // float rounds once from the exact value: 2^30 + 64 + 2^-31 is just above the midpoint of two
  // floats (2^30 and 2^30 + 128); through double it would first round to the midpoint, then to
  // the even 2^30.
  const ap_fixed<64, 32> w = ap_fixed<64, 32>(0x1p30 + 64) + ap_fixed<64, 32>(0x1p-31);
  EXPECT_EQ(w.to_float(), float(0x1p30) + 128.0f);
  EXPECT_EQ((ap_fixed<40, 8>(-1.0 / 3).to_string()), "-0.3333333334885537624359130859375");
  EXPECT_EQ((ap_fixed<16, 8>(-2.75).to_string()), "-2.75");
  EXPECT_EQ((ap_fixed<8, 4>(-2.75).to_string(16)), "0xd4");
  EXPECT_EQ((ap_fixed<8, 4>(-2.75).to_string(2)), "0b11010100");
}

TEST(ApFixedBits, RangeAndBitAccess) {
  ap_fixed<8, 4> a = -2.75;  // raw 0xd4
  EXPECT_EQ(a.range().to_uint(), 0xd4u);
  EXPECT_EQ(a.range(7, 4).to_uint(), 0xdu);
  EXPECT_TRUE(a[7]);
  EXPECT_FALSE(a[0]);
  static_assert(std::is_same_v<decltype(a.range(3, 0).get()), ap_uint<8>>);
  a.range(3, 0) = 0xf;  // raw 0xdf = -33 / 16
  EXPECT_EQ(a.to_double(), -33.0 / 16);
  a[7] = 0;  // raw 0x5f = 95 / 16
  EXPECT_EQ(a.to_double(), 95.0 / 16);
  ap_ufixed<16, 8> u;
  u.range(15, 0) = 0x0180;  // 1.5
  EXPECT_EQ(u.to_double(), 1.5);
  EXPECT_EQ((ap_fixed<8, 4>::from_raw(-1).to_double()), -0.0625);
  ap_uint<8> bits = ap_fixed<8, 4>(1.25).range();
  EXPECT_EQ(bits.to_uint(), 0x14u);
  // Shifts move raw bits within the type.
  EXPECT_EQ((ap_fixed<8, 4>(1.5) << 2).to_double(), 6.0);
  EXPECT_EQ((ap_fixed<8, 4>(1.5) << 3).to_double(), -4.0);  // 12 wraps
  EXPECT_EQ((ap_fixed<8, 4>(-1.5) >> 2).to_double(), -0.375);
  EXPECT_EQ((ap_fixed<8, 4>(-1.5) >> 5).to_double(), -0.0625);  // arithmetic: floor
  EXPECT_EQ((ap_ufixed<8, 4>(12.0) >> 3).to_double(), 1.5);
  EXPECT_EQ((ap_fixed<8, 4>(1.5) << -1).to_double(), 0.75);
  ap_fixed<8, 4> s = 1.0;
  s <<= 1;
  s >>= ap_uint<2>(2);
  EXPECT_EQ(s.to_double(), 0.5);
}

TEST(ApFixedWide, HundredTwentyEightBits) {
  // 64 x 64 bits is the widest product; a + of two 128-bit values (129 bits) does not compile.
  using W = ap_fixed<128, 64>;
  const auto p = ap_fixed<64, 32>(3.5) * ap_fixed<64, 32>(-2.0);
  static_assert(std::is_same_v<decltype(p), const W>);
  EXPECT_EQ(p.to_double(), -7.0);
  const ap_fixed<64, 32> big = ap_fixed<64, 32>::from_raw(INT64_MAX);  // 2^31 - 2^-32, not a double
  EXPECT_EQ((big + big).to_double(), 0x1p32 - 0x1p-31);
  EXPECT_EQ((big * big).to_double(), (0x1p31 - 0x1p-32) * (0x1p31 - 0x1p-32));
  const W a = -1.5, b = 0x1p62;
  EXPECT_TRUE(a < b);
  EXPECT_TRUE(b > 0);
  EXPECT_EQ(W(-0x1p63).to_int64(), INT64_MIN);
  EXPECT_EQ((ap_fixed<128, 64, AP_RND, AP_SAT>(0x1p70).to_double()), 0x1p63);
  EXPECT_EQ((ap_ufixed<128, 128>(0x1p127).to_double()), 0x1p127);
  EXPECT_EQ((ap_ufixed<128, 128>(0x1p127) >> 127).to_int(), 1);
}

}  // namespace
