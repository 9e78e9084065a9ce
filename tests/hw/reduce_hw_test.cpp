// C-simulation testbench of the hw reduce (src/kernels/reduce/reduce_hw.hpp) against ref's double
// sums, on ref's track results of real frame pairs (noise-free and noisy, three levels, three
// poses), on an analytic input, and at the design's largest frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "eval/kernel_error.hpp"
#include "support/tracking_frames.hpp"
#include "kernels/hw.hpp"
#include "kernels/ref.hpp"

namespace hf::test {
namespace {

// Target: mean relative error of the 32 sums <= 0.47 % (the thesis's). Measured: worst call
// 4.1e-6 %, largest absolute difference 3.5e-7 (a (p x n)^2 sum of ~1e5: only the inputs'
// rounding to 5.8e-11 remains, the accumulation is exact); the four counts are exact.
// Bounds: 5e-5 % and 5e-6 absolute.
TEST(ReduceHw, MatchesRefOnRealFrames) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  double worst_mean = 0, worst_abs = 0;
  for (const TrackFramePair& p : track_pairs()) {
    for (int l = 0; l < 3; ++l) {
      for (const Pose& pose : p.poses()) {
        Image<TrackData> t;
        ref::track(t, p.level[l].vertex, p.level[l].normal, p.model_vertex, p.model_normal, pose, p.model_pose, p.K,
                   TrackParams{});
        ReduceSums want, got;
        ref::reduce(want, t);
        got.v.fill(-1.0);
        hw::reduce(ctx, got, t);
        const eval::KernelError e = eval::compare_reduce(want, got);
        EXPECT_LE(e.mean_rel_error_pct, 5e-5);
        EXPECT_LE(e.max_abs_error, 5e-6);
        for (int k = 28; k < 32; ++k) EXPECT_EQ(got.v[k], want.v[k]) << "count " << k;
        worst_mean = std::max(worst_mean, e.mean_rel_error_pct);
        worst_abs = std::max(worst_abs, e.max_abs_error);
      }
    }
  }
  std::printf("[ reduce hw ] worst call: mean rel %.3g %%, max abs %.3g\n", worst_mean, worst_abs);
}

// Analytic: n identical inliers (e = 0.05, J = (0.6, 0, -0.8, 3, -4, 12)) and one failure of each
// kind; the sums are n times the products, exactly representable up to the inputs' rounding.
TEST(ReduceHw, AnalyticSums) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<TrackData> t(64, 48);
  TrackData in;
  in.result = 1;
  in.error = 0.05f;
  const float J[6] = {0.6f, 0.0f, -0.8f, 3.0f, -4.0f, 12.0f};
  for (int k = 0; k < 6; ++k) in.J[k] = J[k];
  for (TrackData& d : t.data) d = in;
  t.data[0].result = -4;
  t.data[1].result = -5;
  t.data[2].result = -2;
  t.data[3].result = -1;
  ReduceSums got;
  hw::reduce(ctx, got, t);
  const double n = t.size() - 4;
  double a[7] = {in.error};
  for (int k = 0; k < 6; ++k) a[1 + k] = J[k];
  int k = 0;
  for (int r = 0; r < 7; ++r)
    for (int c = r; c < 7; ++c, ++k) EXPECT_NEAR(got.v[k], n * a[r] * a[c], 1e-6 * std::fabs(n * a[r] * a[c]) + 1e-9);
  EXPECT_EQ(got.v[28], n);
  EXPECT_EQ(got.v[29], 1);
  EXPECT_EQ(got.v[30], 1);
  EXPECT_EQ(got.v[31], 2);
}

// The widest sums of the design's largest frame (640x480, every pixel an inlier with |J| at the
// input range's edge, 16 m) do not overflow the accumulators (hw_types.hpp's derivation).
TEST(ReduceHw, LargestFrameDoesNotOverflow) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<TrackData> t(640, 480);
  TrackData in;
  in.result = 1;
  in.error = -0.1f;
  const float J[6] = {1.0f, -1.0f, 1.0f, 16.0f, -16.0f, 16.0f};
  for (int k = 0; k < 6; ++k) in.J[k] = J[k];
  for (TrackData& d : t.data) d = in;
  ReduceSums want, got;
  ref::reduce(want, t);
  hw::reduce(ctx, got, t);
  const eval::KernelError e = eval::compare_reduce(want, got);
  EXPECT_LE(e.mean_rel_error_pct, 1e-5);
  EXPECT_EQ(got.v[27], 640.0 * 480 * 256);
  EXPECT_EQ(got.v[28], 640.0 * 480);
}

}  // namespace
}  // namespace hf::test
