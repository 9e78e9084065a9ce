// C-simulation testbench of the hw integrate (src/kernels/integrate/integrate_hw.hpp) against ref:
// real frames of the lr2-trajectory synthetic sequence (noise-free and noisy, the raw mm2m depth
// the pipeline integrates) fused into the same starting 256^3 / 8 m volume by both schedules, and
// a fronto-parallel plane checked against the TSDF definition.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "eval/kernel_error.hpp"
#include "hlsfusion/config.hpp"
#include "kernels/hw.hpp"
#include "kernels/kernel_test_util.hpp"
#include "kernels/ref.hpp"
#include "support/depth_sequence.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf::test {
namespace {

constexpr int kRes = 256;
constexpr float kSize = 8.0f;
constexpr int kFrames = 3;
constexpr int kFrameStride = 8;  // frames 0, 8, 16: ~0.15 m of real camera motion


DepthSequence make_sequence(bool noisy) { return make_depth_sequence(noisy, kFrames, kFrameStride, kSize); }

class IntegrateHwOnRealFrames : public ::testing::TestWithParam<bool> {};

// Target: mean relative tsdf error over voxels ref has seen <= 0.32 % (the thesis's). Measured
// after 3 frames: clean 0.0032 % (max abs 0.18, 19 weight mismatches of 745758 voxels), noisy
// 0.12 % (max abs 0.59, 96 of 709820). Of the noisy mean, 94 % comes from 39 voxels whose centre
// projects within ~1e-4 px of a pixel boundary (ref's float position is off by up to ~1e-5 m):
// ref and hw read neighbouring depth pixels, and where |tsdf| < 1e-2 the noise between them is
// a large relative error; the weight mismatches are the same boundary voxels and voxels with
// sdf at -mu. Bounds: the target, then the measured values with a 2-3x margin.
TEST_P(IntegrateHwOnRealFrames, MatchesRef) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const bool noisy = GetParam();
  const DepthSequence seq = make_sequence(noisy);
  Volume by_ref(kRes, kSize), by_hw(kRes, kSize);
  double ref_ms = 0, hw_ms = 0;
  const hw::HwCounters before = ctx.counters;
  for (int i = 0; i < kFrames; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    ref::integrate(by_ref, seq.depth[i], seq.K, seq.pose[i], IntegrateParams{});
    auto t1 = std::chrono::steady_clock::now();
    hw::integrate(ctx, by_hw, seq.depth[i], seq.K, seq.pose[i], IntegrateParams{});
    auto t2 = std::chrono::steady_clock::now();
    ref_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    hw_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
  }
  const uint64_t visited = ctx.counters.integrate_voxels - before.integrate_voxels;
  EXPECT_EQ(ctx.counters.calls[static_cast<int>(Kernel::integrate)] -
                before.calls[static_cast<int>(Kernel::integrate)],
            static_cast<uint64_t>(kFrames));
  EXPECT_GT(visited, 0u);
  EXPECT_LT(visited, uint64_t(kFrames) * kRes * kRes * kRes);
  const eval::KernelError e = eval::compare_volume(by_ref, by_hw);
  std::printf("[ integrate hw ] %s: mean rel %.3g %%, max abs %.3g, weight mismatches %llu of %llu voxels; box %.1f %% "
              "of the volume; ref %.0f ms/frame, hw %.0f ms/frame\n",
              noisy ? "noisy" : "clean", e.mean_rel_error_pct, e.max_abs_error,
              static_cast<unsigned long long>(e.validity_mismatches), static_cast<unsigned long long>(e.elements),
              100.0 * visited / (double(kFrames) * kRes * kRes * kRes), ref_ms / kFrames, hw_ms / kFrames);
  EXPECT_GT(e.elements, 100000u);
  EXPECT_LE(e.mean_rel_error_pct, 0.32);
  EXPECT_LE(e.mean_rel_error_pct, noisy ? 0.25 : 0.01);
  EXPECT_LE(e.max_abs_error, noisy ? 1.2 : 0.5);
  EXPECT_LE(e.validity_mismatches, noisy ? 250u : 50u);
}

INSTANTIATE_TEST_SUITE_P(Noise, IntegrateHwOnRealFrames, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "noisy" : "clean"; });

// A plane 2 m in front of a camera at the centre of a 128^3 / 4 m volume's z = 0 face, looking
// along +z: every voxel the hw updates carries weight 1 and tsdf = clamp(min(1, sdf / mu)) with
// sdf = (2 - z) sqrt(1 + (x/z)^2 + (y/z)^2), within the packing step; no voxel behind 2 m + mu
// or outside the field of view is touched, and the weights equal ref's everywhere.
TEST(IntegrateHw, PlaneMatchesTheTsdfDefinition) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const int n = 128;
  const float size = 4.0f;
  Volume vol(n, size), by_ref(n, size);
  const Intrinsics K = k320();
  const Image<float> depth(kW, kH, 2.0f);
  Pose pose = Pose::Identity();
  pose(0, 3) = pose(1, 3) = 2.0f;
  const IntegrateParams p{};
  hw::integrate(ctx, vol, depth, K, pose, p);
  ref::integrate(by_ref, depth, K, pose, p);
  const float vs = size / n;
  size_t updated = 0;
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const Voxel& v = vol.at(x, y, z);
        ASSERT_EQ(v.weight, by_ref.at(x, y, z).weight) << x << " " << y << " " << z;
        if (v.weight == 0) continue;
        ASSERT_EQ(v.weight, 1);
        ++updated;
        const double cx = (x + 0.5) * vs - 2.0, cy = (y + 0.5) * vs - 2.0, cz = (z + 0.5) * vs;
        ASSERT_LT(cz, 2.0 + p.mu_m + 1e-6);
        const double sdf = (2.0 - cz) * std::sqrt(1 + (cx / cz) * (cx / cz) + (cy / cz) * (cy / cz));
        const double want = std::max(-1.0, std::min(1.0, sdf / p.mu_m));
        ASSERT_NEAR(v.tsdf_float(), want, 1e-4) << x << " " << y << " " << z;
      }
    }
  }
  EXPECT_GT(updated, size_t(n) * n);
}

TEST(IntegrateHw, RejectsSizesBeyondTheDesign) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Volume ok(8, 1.0f);
  const Image<float> wide(641, 2, 1.0f), tall(2, 481, 1.0f);
  EXPECT_THROW(hw::integrate(ctx, ok, tall, k320(), Pose::Identity(), IntegrateParams{}), InputError);
  EXPECT_THROW(hw::integrate(ctx, ok, wide, k320(), Pose::Identity(), IntegrateParams{}), InputError);
}

}  // namespace
}  // namespace hf::test
