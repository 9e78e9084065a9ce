// Our hls_math.h (src/hw/csim/hls_math.h): the float / double functions and hls::sqrt of
// ap_fixed / ap_ufixed, the true root truncated to the argument type's resolution.
#include <hls_math.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>

namespace {

TEST(HlsMath, FloatAndDouble) {
  EXPECT_EQ(hls::sqrt(2.0f), std::sqrt(2.0f));
  EXPECT_EQ(hls::sqrt(2.0), std::sqrt(2.0));
  EXPECT_EQ(hls::exp(-0.5f), std::exp(-0.5f));
  EXPECT_EQ(hls::exp(-0.5), std::exp(-0.5));
  EXPECT_EQ(hls::fabs(-1.5f), 1.5f);
  EXPECT_EQ(hls::fabs(-1.5), 1.5);
  EXPECT_EQ(hls::abs(-2.5), 2.5);
  EXPECT_EQ(hls::abs(-3), 3);
  EXPECT_EQ(hls::floor(-1.5f), -2.0f);
  EXPECT_EQ(hls::floor(2.5), 2.0);
  static_assert(std::is_same_v<decltype(hls::sqrt(1.0f)), float>);
}

TEST(HlsMath, FixedSqrtTruncatesAtTheTypeResolution) {
  // sqrt(2) = 1.41421356 -> floor(1.41421356 * 256) / 256 = 362 / 256.
  const auto r = hls::sqrt(ap_ufixed<16, 8>(2.0));
  static_assert(std::is_same_v<std::remove_const_t<decltype(r)>, ap_ufixed<16, 8>>);
  EXPECT_EQ(r.to_double(), 362.0 / 256);
  EXPECT_EQ(hls::sqrt(ap_fixed<32, 16>(9.0)).to_double(), 3.0);
  EXPECT_EQ(hls::sqrt(ap_fixed<32, 16>(0.25)).to_double(), 0.5);
  EXPECT_EQ(hls::sqrt(ap_fixed<32, 16>(-4.0)).to_double(), 0.0);
  EXPECT_EQ(hls::sqrt(ap_fixed<32, 16>(0.0)).to_double(), 0.0);
  // I > W: steps of 16 up to 4080; sqrt(1024) = 32; sqrt(160) = 12.6 truncates to 0.
  EXPECT_EQ(hls::sqrt(ap_ufixed<8, 12>(1024)).to_double(), 32.0);
  EXPECT_EQ(hls::sqrt(ap_ufixed<8, 12>(160)).to_double(), 0.0);
  // I < 0: sqrt(2^-8) = 2^-4 exactly.
  EXPECT_EQ(hls::sqrt(ap_ufixed<8, -2>(0x1p-8)).to_double(), 0x1p-4);
  // Against the definition: raw r with r^2 <= V 2^F < (r + 1)^2, on random values.
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    ap_ufixed<48, 20> x;
    x.V = rng() >> 16;
    const uint64_t r2 = hls::sqrt(x).V;
    const hf::csim::u128 n = hf::csim::u128(x.V) << 28;
    ASSERT_LE(hf::csim::u128(r2) * r2, n);
    ASSERT_GT(hf::csim::u128(r2 + 1) * (r2 + 1), n);
  }
  const ap_ufixed<64, 0> big = ap_ufixed<64, 0>::from_raw(~0ull);  // just below 1
  EXPECT_EQ(hls::sqrt(big).V, ~0ull);                              // floor(sqrt(2^128 - 2^64)) = 2^64 - 1
}

TEST(HlsMath, FixedAbs) {
  EXPECT_EQ(hls::abs(ap_fixed<8, 4>(-2.5)).to_double(), 2.5);
  EXPECT_EQ(hls::fabs(ap_fixed<8, 4>(2.5)).to_double(), 2.5);
  EXPECT_EQ(hls::abs(ap_fixed<8, 4>(-8.0)).to_double(), -8.0);  // AP_WRAP: -min wraps
  EXPECT_EQ((hls::abs(ap_fixed<8, 4, AP_TRN, AP_SAT>(-8.0)).to_double()), 7.9375);
}

}  // namespace
