// Our ap_int / ap_uint (src/hw/csim/ap_int.h) against hand-computed values: wrap-around,
// Vitis's result widths, division, bitwise operators, shifts, bit and range access including
// the 8 x uint16 packing of one ap_uint<128> word.
#include <ap_int.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <type_traits>

namespace {

TEST(ApIntTypes, ResultWidthsFollowVitis) {
  static_assert(std::is_same_v<decltype(ap_int<8>() + ap_uint<8>()), ap_int<10>>);
  static_assert(std::is_same_v<decltype(ap_int<8>() + ap_int<8>()), ap_int<9>>);
  static_assert(std::is_same_v<decltype(ap_uint<8>() + ap_uint<8>()), ap_uint<9>>);
  static_assert(std::is_same_v<decltype(ap_uint<8>() - ap_uint<8>()), ap_int<9>>);
  static_assert(std::is_same_v<decltype(ap_uint<8>() * ap_uint<8>()), ap_uint<16>>);
  static_assert(std::is_same_v<decltype(ap_int<8>() * ap_uint<4>()), ap_int<12>>);
  static_assert(std::is_same_v<decltype(ap_int<8>() / ap_int<8>()), ap_int<9>>);
  static_assert(std::is_same_v<decltype(ap_uint<8>() / ap_int<8>()), ap_int<9>>);
  static_assert(std::is_same_v<decltype(ap_int<8>() / ap_uint<8>()), ap_int<8>>);
  static_assert(std::is_same_v<decltype(ap_int<16>() % ap_int<8>()), ap_int<8>>);
  static_assert(std::is_same_v<decltype(ap_int<16>() % ap_uint<8>()), ap_int<9>>);
  static_assert(std::is_same_v<decltype(ap_uint<16>() % ap_int<8>()), ap_uint<8>>);
  static_assert(std::is_same_v<decltype(ap_int<8>() & ap_uint<8>()), ap_int<9>>);
  static_assert(std::is_same_v<decltype(ap_uint<8>() | ap_uint<4>()), ap_uint<8>>);
  static_assert(std::is_same_v<decltype(-ap_uint<8>()), ap_int<9>>);
  static_assert(std::is_same_v<decltype(~ap_uint<8>()), ap_uint<8>>);
  // A C int is an ap_int<32>, unsigned an ap_uint<32>, long long an ap_int<64>, bool ap_uint<1>.
  static_assert(std::is_same_v<decltype(ap_int<8>() + 1), ap_int<33>>);
  static_assert(std::is_same_v<decltype(1 + ap_uint<8>()), ap_int<33>>);
  static_assert(std::is_same_v<decltype(ap_uint<8>() + 1u), ap_uint<33>>);
  static_assert(std::is_same_v<decltype(ap_uint<8>() * 2LL), ap_int<72>>);
  static_assert(std::is_same_v<decltype(ap_uint<8>() + true), ap_uint<9>>);
  // Shifts keep the left operand's type.
  static_assert(std::is_same_v<decltype(ap_uint<8>() << 3), ap_uint<8>>);
  static_assert(std::is_same_v<decltype(ap_int<8>() >> ap_uint<3>()), ap_int<8>>);
  // Implicit conversion to the smallest C type holding W bits.
  static_assert(std::is_same_v<ap_int<8>::RetType, signed char>);
  static_assert(std::is_same_v<ap_uint<16>::RetType, unsigned short>);
  static_assert(std::is_same_v<ap_int<17>::RetType, int>);
  static_assert(std::is_same_v<ap_uint<33>::RetType, unsigned long long>);
  SUCCEED();
}

TEST(ApIntArith, WrapOnAssignment) {
  EXPECT_EQ(ap_int<8>(200).to_int(), -56);
  EXPECT_EQ(ap_uint<8>(-1).to_int(), 255);
  EXPECT_EQ(ap_int<1>(1).to_int(), -1);
  EXPECT_EQ(ap_uint<4>(ap_int<8>(-3)).to_int(), 13);
  EXPECT_EQ(ap_int<4>(ap_uint<8>(0xfe)).to_int(), -2);
  const ap_int<8> x = 100, y = 100;
  EXPECT_EQ((x + y).to_int(), 200);  // full precision
  const ap_int<8> z = x + y;
  EXPECT_EQ(z.to_int(), -56);        // wraps on assignment
  EXPECT_EQ((x * 3).to_int(), 300);
  EXPECT_TRUE(x * 3 == 300);
  ap_int<4> c = 7;
  c += 1;
  EXPECT_EQ(c.to_int(), -8);
  ++c;
  EXPECT_EQ(c.to_int(), -7);
  c -= 2;
  c--;
  EXPECT_EQ(c.to_int(), 6);  // -10 wraps to 6
  ap_uint<4> u = 0;
  --u;
  EXPECT_EQ(u.to_int(), 15);
  u *= 3;  // 45 -> 13
  EXPECT_EQ(u.to_int(), 13);
  EXPECT_EQ((ap_uint<8>(3) - ap_uint<8>(5)).to_int(), -2);
  EXPECT_EQ((-ap_uint<8>(255)).to_int(), -255);
  EXPECT_EQ((~ap_uint<8>(0x0f)).to_int(), 0xf0);
  EXPECT_EQ((~ap_int<8>(0x0f)).to_int(), -16);
  EXPECT_EQ(ap_int<8>(3.9).to_int(), 3);    // from double: toward zero
  EXPECT_EQ(ap_int<8>(-3.9).to_int(), -3);
  EXPECT_EQ(ap_uint<8>(300.5).to_int(), 44);
}

TEST(ApIntArith, DivisionAndRemainderTruncateTowardZero) {
  EXPECT_EQ((ap_int<8>(-7) / ap_int<8>(2)).to_int(), -3);
  EXPECT_EQ((ap_int<8>(-7) % ap_int<8>(2)).to_int(), -1);
  EXPECT_EQ((ap_int<8>(7) % ap_int<8>(-2)).to_int(), 1);
  EXPECT_EQ((ap_int<8>(-128) / ap_int<8>(-1)).to_int(), 128);  // the 9-bit result holds it
  EXPECT_EQ((ap_uint<8>(200) / ap_int<8>(-3)).to_int(), -66);
  EXPECT_EQ((ap_uint<8>(200) % 7).to_int(), 4);
  EXPECT_EQ((ap_uint<8>(200) / 7u).to_int(), 28);
  ap_int<8> a = -100;
  a /= 3;
  EXPECT_EQ(a.to_int(), -33);
  a %= 5;
  EXPECT_EQ(a.to_int(), -3);
}

TEST(ApIntArith, BitwiseShiftsCompare) {
  EXPECT_EQ((ap_uint<8>(0xf0) & ap_uint<8>(0x3c)).to_int(), 0x30);
  EXPECT_EQ((ap_uint<8>(0xf0) | 0x0f).to_int(), 0xff);
  EXPECT_EQ((ap_uint<8>(0xf0) ^ ap_uint<8>(0xff)).to_int(), 0x0f);
  EXPECT_EQ((ap_int<8>(-1) & ap_uint<8>(0x80)).to_int(), 0x80);  // 9-bit signed result
  EXPECT_EQ((ap_uint<8>(0x81) << 1).to_int(), 0x02);
  EXPECT_EQ((ap_int<8>(-128) >> 7).to_int(), -1);
  EXPECT_EQ((ap_uint<8>(0x80) >> 7).to_int(), 1);
  EXPECT_EQ((ap_uint<8>(1) << 8).to_int(), 0);
  EXPECT_EQ((ap_int<8>(-4) >> 100).to_int(), -1);
  EXPECT_EQ((ap_uint<8>(4) << -1).to_int(), 2);
  ap_uint<8> s = 1;
  s <<= 3;
  s |= 1;
  EXPECT_EQ(s.to_int(), 9);
  EXPECT_TRUE(ap_int<8>(-1) < ap_uint<8>(0));
  EXPECT_TRUE(ap_uint<8>(255) > ap_int<8>(-1));
  EXPECT_TRUE(ap_uint<8>(255) == 255);
  EXPECT_TRUE(ap_int<8>(-1) == -1);
  EXPECT_TRUE(ap_uint<64>(~0ull) > 0);
  EXPECT_TRUE(ap_uint<64>(~0ull) > ap_int<64>(-1));
  EXPECT_TRUE(ap_int<8>(3) < 3.5);
  EXPECT_EQ(ap_int<8>(3) * 0.5, 1.5);
  // Implicit conversion to C integers.
  const int i = ap_int<8>(-5);
  const unsigned char uc = ap_uint<8>(200);
  int arr[4] = {0, 1, 2, 3};
  EXPECT_EQ(i, -5);
  EXPECT_EQ(uc, 200);
  EXPECT_EQ(arr[ap_uint<2>(3)], 3);
  EXPECT_EQ(1 << ap_uint<4>(3), 8);
}

TEST(ApIntBits, BitAndRangeAccess) {
  ap_uint<8> a = 0xa5;
  EXPECT_TRUE(a[0]);
  EXPECT_FALSE(a[1]);
  EXPECT_EQ(a.range(7, 4).to_uint(), 0xau);
  EXPECT_EQ(a(3, 0).to_uint(), 0x5u);
  EXPECT_EQ(a.range().to_uint(), 0xa5u);
  EXPECT_EQ(a.range(0, 7).to_uint(), 0xa5u);  // reversed: 1010 0101 -> 1010 0101
  EXPECT_EQ(a.range(1, 4).to_uint(), 0x4u);   // bits 4,3,2,1 (0,0,1,0) from bit 0 up: 0100
  a[1] = 1;
  a[7] = false;
  EXPECT_EQ(a.to_int(), 0x27);
  a.range(7, 4) = 0xc;
  EXPECT_EQ(a.to_int(), 0xc7);
  a.range(3, 0) = ap_uint<8>(0xff);  // keeps the low 4 bits of the value
  EXPECT_EQ(a.to_int(), 0xcf);
  ap_int<8> s = 0;
  s.range(7, 4) = 0xf;  // writes the sign bit: -16
  EXPECT_EQ(s.to_int(), -16);
  s[7] = 0;
  EXPECT_EQ(s.to_int(), 0x70);
  const ap_uint<16> h = a.range(7, 0);
  EXPECT_EQ(h.to_int(), 0xcf);
  unsigned v = a.range(7, 4);
  EXPECT_EQ(v, 0xcu);
  EXPECT_TRUE(a.range(7, 4) == 0xc);
  EXPECT_EQ(a.range(7, 4).length(), 4);
  EXPECT_TRUE(ap_uint<4>(0xf).and_reduce());
  EXPECT_FALSE(ap_uint<4>(0x7).and_reduce());
  EXPECT_TRUE(ap_int<4>(-1).and_reduce());
  EXPECT_TRUE(ap_uint<4>(0x7).xor_reduce());
  EXPECT_EQ(ap_uint<16>(1).countLeadingZeros(), 15);
  EXPECT_EQ(ap_int<8>(-1).countLeadingZeros(), 0);
  a.set(0);
  a.clear(7);
  a.set_bit(4, true);
  EXPECT_EQ(a.to_int(), 0x5f);
  EXPECT_TRUE(a.test(4));
}

TEST(ApIntBits, Uint128PacksEightUint16) {
  ap_uint<128> w = 0;
  const uint16_t vals[8] = {1, 0xffff, 0x8000, 1234, 0, 42, 0x7fff, 0xbeef};
  for (int i = 0; i < 8; ++i) w.range(16 * i + 15, 16 * i) = vals[i];
  EXPECT_EQ(w.to_string(16), "0xbeef7fff002a000004d28000ffff0001");
  for (int i = 0; i < 8; ++i) {
    const uint16_t got = w.range(16 * i + 15, 16 * i);
    EXPECT_EQ(got, vals[i]) << i;
    EXPECT_EQ((ap_uint<16>(w.range(16 * i + 15, 16 * i))).to_uint(), vals[i]);
    EXPECT_EQ((ap_uint<16>(w >> (16 * i))).to_uint(), vals[i]);
  }
  // Packing with shifts and or.
  ap_uint<128> p = 0;
  for (int i = 0; i < 8; ++i) p |= ap_uint<128>(vals[i]) << (16 * i);
  EXPECT_TRUE(p == w);
  EXPECT_TRUE((ap_uint<128>(1) << 127) > (ap_uint<128>(1) << 126));
  EXPECT_EQ(((ap_uint<128>(1) << 127) >> 127).to_int(), 1);
  EXPECT_EQ(w.range(127, 64).to_uint64(), 0xbeef7fff002a0000ull);
  EXPECT_EQ(w.to_uint64(), 0x04d28000ffff0001ull);
  // 64 x 64 -> 128 bits.
  const auto sq = ap_uint<64>(~0ull) * ap_uint<64>(~0ull);
  static_assert(std::is_same_v<decltype(sq), const ap_uint<128>>);
  EXPECT_EQ(sq.to_string(16), "0xfffffffffffffffe0000000000000001");
  EXPECT_EQ((ap_int<128>(-1) >> 127).to_int(), -1);
  ap_uint<128> c = ~ap_uint<128>(0);
  ++c;  // wraps to 0 (the sum's 130-bit type would not exist; ++ is modular)
  EXPECT_TRUE(c == 0);
  c += ap_uint<128>(5);
  EXPECT_EQ(c.to_int(), 5);
}

TEST(ApIntConvert, ToCTypesAndText) {
  const ap_int<40> a = -5000000000LL;
  EXPECT_EQ(a.to_int64(), -5000000000LL);
  EXPECT_EQ(a.to_long(), -5000000000L);
  EXPECT_EQ(a.to_int(), int(int64_t(-5000000000LL)));  // low 32 bits
  EXPECT_EQ(a.to_uint64(), uint64_t(-5000000000LL));
  EXPECT_EQ(a.to_double(), -5e9);
  EXPECT_EQ(ap_uint<8>(200).to_uint(), 200u);
  EXPECT_EQ(ap_uint<8>(200).to_string(10), "200");
  EXPECT_EQ(ap_int<8>(-56).to_string(10), "-56");
  EXPECT_EQ(ap_int<8>(-56).to_string(2), "0b11001000");
  EXPECT_EQ(ap_int<128>(-1).to_string(10), "-1");
  EXPECT_EQ((ap_uint<128>(1) << 100).to_string(10), "1267650600228229401496703205376");
  std::ostringstream os;
  os << ap_int<8>(-3) << ' ' << ap_uint<4>(9);
  EXPECT_EQ(os.str(), "-3 9");
}

}  // namespace
