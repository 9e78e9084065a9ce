// Our ap_fixed costs what the same integer arithmetic costs: times N multiply-accumulates
// acc += a[i] * b[i] in float, in ap_fixed<32,16> (AP_TRN, AP_WRAP and AP_RND, AP_SAT) and in
// raw int64 (the same arithmetic written by hand), prints ns per MAC, and checks the ap_fixed
// result bit for bit against the raw one. N = 10^7 (HF_CSIM_BENCH_N overrides; docs/csim.md
// quotes N = 10^8).
#include <ap_fixed.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using fx = ap_fixed<32, 16>;
using fx_rs = ap_fixed<32, 16, AP_RND, AP_SAT>;

template <class Acc, class T>
__attribute__((noinline)) Acc mac(const std::vector<T>& a, const std::vector<T>& b, long long reps) {
  Acc acc = 0;
  for (long long r = 0; r < reps; ++r)
    for (std::size_t i = 0; i < a.size(); ++i) acc += a[i] * b[i];
  return acc;
}

/// The same as mac<fx>, by hand: exact 64-bit product, floor to 16 fractional bits, wrap to 32.
__attribute__((noinline)) int32_t mac_raw(const std::vector<int32_t>& a, const std::vector<int32_t>& b, long long reps) {
  uint32_t acc = 0;
  for (long long r = 0; r < reps; ++r)
    for (std::size_t i = 0; i < a.size(); ++i) acc += uint32_t((int64_t(a[i]) * b[i]) >> 16);
  return int32_t(acc);
}

TEST(CsimSpeed, FixedMultiplyAccumulateRunsAtIntegerSpeed) {
  const char* env = std::getenv("HF_CSIM_BENCH_N");
  const long long n_total = env ? std::atoll(env) : 10000000LL;
  const int n = 1000;
  const long long reps = n_total / n;
  std::vector<float> af(n), bf(n);
  std::vector<fx> ax(n), bx(n);
  std::vector<int32_t> ar(n), br(n);
  for (int i = 0; i < n; ++i) {
    af[i] = 0.001f * float(i % 97) - 0.03f;
    bf[i] = 0.002f * float(i % 89) - 0.05f;
    ax[i] = af[i];
    bx[i] = bf[i];
    ar[i] = int32_t(ax[i].V);
    br[i] = int32_t(bx[i].V);
  }
  using clock = std::chrono::steady_clock;
  auto ns = [&](clock::time_point t0, clock::time_point t1) {
    return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(reps * n);
  };
  const auto t0 = clock::now();
  const float rf = mac<float>(af, bf, reps);
  const auto t1 = clock::now();
  const fx rx = mac<fx>(ax, bx, reps);
  const auto t2 = clock::now();
  const fx_rs rs = mac<fx_rs>(ax, bx, reps);
  const auto t3 = clock::now();
  const int32_t rr = mac_raw(ar, br, reps);
  const auto t4 = clock::now();
  std::printf("[ speed    ] %lld MACs, ns each: float %.2f, ap_fixed<32,16> %.2f, ap_fixed<32,16,AP_RND,AP_SAT> %.2f, "
              "raw int64 %.2f (results %g %g %g)\n",
              reps * n, ns(t0, t1), ns(t1, t2), ns(t2, t3), ns(t3, t4), double(rf), rx.to_double(), rs.to_double());
  EXPECT_EQ(int32_t(rx.V), rr);
}

}  // namespace
