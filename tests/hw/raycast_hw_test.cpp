// C-simulation testbench of the hw raycast (src/kernels/raycast/raycast_hw.hpp) against ref:
// real volumes (ref integrate of frames of the synthetic room along the ICL-NUIM lr2 trajectory,
// noisy and noise-free, 256^3 over 8 m as the thesis runs) cast from real poses, and an analytic
// plane. The design samples where ref does (ref's float t and positions) and interpolates in
// fixed point, so its march decisions are ref's and the maps differ only by rounding.
// Stream hygiene: the driver checks after every call that the top left no stream with data
// (StreamHygiene) and throws otherwise, failing the test.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "eval/hw_cost_model.hpp"
#include "eval/kernel_error.hpp"
#include "hlsfusion/config.hpp"  // synthetic_fixture.hpp uses Config
#include "hlsfusion/kernels.hpp"
#include "kernels/hw.hpp"
#include "kernels/ref.hpp"
#include "kernels/kernel_test_util.hpp"
#include "support/depth_sequence.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf::test {
namespace {

// The march evaluates ref's float position expressions; where they round alike in both schedules
// the maps differ only by the fixed-point interpolation's rounding.
constexpr bool kSameFloat = kFloatExprsRoundAlike;

constexpr int kW = 320, kH = 240;
constexpr int kVolumeRes = 256;
constexpr float kVolumeSize = 8.0f;
constexpr int kVolumeFrames = 4;
constexpr int kVolumeFrameStride = 8;  // frames 0, 8, 16, 24: ~0.25 m of real camera motion

/// A volume integrated by ref from real frames, and the frames' poses (volume frame).
struct RealVolume {
  Intrinsics K;
  std::vector<Pose> pose;
  std::unique_ptr<Volume> vol;
};

RealVolume make_volume(bool noise) {
  const DepthSequence seq = make_depth_sequence(noise, kVolumeFrames, kVolumeFrameStride, kVolumeSize);
  RealVolume r;
  r.K = seq.K;
  r.pose = seq.pose;
  r.vol = std::make_unique<Volume>(kVolumeRes, kVolumeSize);
  for (int i = 0; i < kVolumeFrames; ++i) ref::integrate(*r.vol, seq.depth[i], r.K, r.pose[i], {});
  return r;
}

const RealVolume& real_volume(bool noise) {
  static const RealVolume noisy = make_volume(true), clean = make_volume(false);
  return noise ? noisy : clean;
}

struct RaycastMaps {
  Image<Vec3f> vertex, normal;
};

RaycastMaps cast_ref(const Volume& vol, const Intrinsics& K, const Pose& pose, int w = kW, int h = kH) {
  RaycastMaps m;
  ref::raycast(m.vertex, m.normal, w, h, vol, K, pose, {});
  return m;
}

RaycastMaps cast_hw(hw::HwContext& ctx, const Volume& vol, const Intrinsics& K, const Pose& pose, int w = kW, int h = kH) {
  RaycastMaps m;
  hw::raycast(ctx, m.vertex, m.normal, w, h, vol, K, pose, {});
  return m;
}

/// The same in a context of its own, for tests that read no counts.
RaycastMaps cast_hw(const Volume& vol, const Intrinsics& K, const Pose& pose, int w = kW, int h = kH) {
  hw::HwContext ctx;
  return cast_hw(ctx, vol, K, pose, w, h);
}

/// Pixels with a valid normal; every other pixel must hold vertex 0 (ref's miss), except a hit
/// whose gradient vanished (ref keeps its vertex too: compare_vertex checks those against ref).
int count_hits(const RaycastMaps& m, int* nonzero_misses = nullptr) {
  int hits = 0, odd = 0;
  for (size_t i = 0; i < m.vertex.size(); ++i) {
    const Vec3f& v = m.vertex.data[i];
    if (valid_normal(m.normal.data[i]))
      ++hits;
    else
      odd += v.x != 0 || v.y != 0 || v.z != 0;
  }
  if (nonzero_misses) *nonzero_misses = odd;
  return hits;
}

class RaycastHwReal : public ::testing::TestWithParam<bool> {};

// Measured (4 frames into 256^3 over 8 m, poses of frames 0 and 24, 320x240): see the bounds.
TEST_P(RaycastHwReal, MatchesRefFromRealPoses) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const RealVolume& rv = real_volume(GetParam());
  for (int f : {0, kVolumeFrames - 1}) {
    SCOPED_TRACE("pose of frame " + std::to_string(f * kVolumeFrameStride));
    const RaycastMaps ref = cast_ref(*rv.vol, rv.K, rv.pose[f]);
    ctx.reset_counters();
    const RaycastMaps hw = cast_hw(ctx, *rv.vol, rv.K, rv.pose[f]);
    int ref_odd = 0, hw_odd = 0;
    const int ref_hits = count_hits(ref, &ref_odd), hw_hits = count_hits(hw, &hw_odd);
    EXPECT_EQ(hw_odd, ref_odd) << "invalid normals with a vertex (vanished gradients)";
    ASSERT_GT(ref_hits, kW * kH / 2) << "the pose must see the reconstruction";
    const eval::KernelError ev = eval::compare_vertex(ref.vertex, hw.vertex);
    const eval::KernelError en = eval::compare_normal(ref.normal, hw.normal);
    std::printf("[ raycast hw ] %s pose %d: vertex mean rel %.3g %% max abs %.3g m mismatches %llu of %llu; "
                "normal mean rel %.3g %% max abs %.3g mismatches %llu of %llu; steps %llu fetches %llu\n",
                GetParam() ? "noisy" : "clean", f * kVolumeFrameStride, ev.mean_rel_error_pct, ev.max_abs_error,
                static_cast<unsigned long long>(ev.validity_mismatches), static_cast<unsigned long long>(ev.elements),
                en.mean_rel_error_pct, en.max_abs_error, static_cast<unsigned long long>(en.validity_mismatches),
                static_cast<unsigned long long>(en.elements),
                static_cast<unsigned long long>(ctx.counters.raycast_steps),
                static_cast<unsigned long long>(ctx.counters.raycast_brick_fetches));
    EXPECT_GT(ev.elements, static_cast<uint64_t>(kW * kH / 2));
    EXPECT_LT(ev.mean_rel_error_pct, 1e-6);  // measured <= 2.0e-8 %
    EXPECT_LT(en.mean_rel_error_pct, 1e-4);  // measured <= 9.4e-6 %
    if (kSameFloat) {
      EXPECT_LT(ev.max_abs_error, 1e-5);        // measured 8.3e-7 m
      EXPECT_LT(en.max_abs_error, 5e-3);        // measured 1.3e-4
      EXPECT_LE(ev.validity_mismatches, 2u);    // measured 0
      EXPECT_LE(en.validity_mismatches, 2u);    // measured 0
      EXPECT_NEAR(hw_hits, ref_hits, 2);
    } else {
      // A contraction placed differently may move a sample by an ulp and, rarely, a crossing.
      EXPECT_LE(ev.validity_mismatches, static_cast<uint64_t>(kW * kH / 1000));
      EXPECT_LE(en.validity_mismatches, static_cast<uint64_t>(kW * kH / 1000));
    }
    // The counters the cost model reads.
    EXPECT_EQ(ctx.counters.calls[static_cast<int>(Kernel::raycast)], 1u);
    EXPECT_GT(ctx.counters.raycast_steps, static_cast<uint64_t>(kW * kH));
    EXPECT_GT(ctx.counters.raycast_brick_fetches, 100u);  // measured 1567-1739 per frame
  }
}

INSTANTIATE_TEST_SUITE_P(Noise, RaycastHwReal, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "noisy" : "clean"; });

/// A fronto-parallel wall at depth D, integrated from the start pose: hw recovers it.
TEST(RaycastHw, RecoversIntegratedPlane) {
  constexpr int res = 128;
  constexpr float size = 4.0f, D = 1.5f;
  const Intrinsics K{240.0f, 240.0f, 159.5f, 119.5f};
  Volume vol(res, size);
  Image<float> depth(kW, kH, D);  // z-depth of a wall z = D seen along +z
  Pose cam = Pose::Identity();
  cam(0, 3) = 2;
  cam(1, 3) = 2;
  for (int i = 0; i < 3; ++i) ref::integrate(vol, depth, K, cam, {});
  const RaycastMaps hw = cast_hw(vol, K, cam);
  int checked = 0;
  for (int y = 16; y < kH - 16; ++y) {
    for (int x = 16; x < kW - 16; ++x) {
      ASSERT_TRUE(valid_normal(hw.normal(x, y))) << "interior miss at (" << x << ", " << y << ")";
      const Vec3f v = hw.vertex(x, y), n = hw.normal(x, y);
      ASSERT_NEAR(v.z, D, 1e-3) << "at (" << x << ", " << y << ")";  // ref's bound (measured 2e-5)
      EXPECT_NEAR(v.x, 2 + (x - K.cx) / K.fx * v.z, 1e-4);
      ASSERT_NEAR(n.z, -1.0f, 1e-4) << "normal at (" << x << ", " << y << ")";
      ++checked;
    }
  }
  EXPECT_GT(checked, 50000);
  // And it is ref's plane, to rounding.
  const RaycastMaps ref = cast_ref(vol, K, cam);
  const eval::KernelError ev = eval::compare_vertex(ref.vertex, hw.vertex);
  EXPECT_EQ(ev.validity_mismatches, 0u);
  EXPECT_LT(ev.max_abs_error, 5e-5);  // measured 1.1e-5 m
}

/// A resolution that is not a multiple of the 8-voxel brick (partial edge bricks, clamped aprons)
/// and a camera outside the volume (rays enter through the box face, t_near from the box).
TEST(RaycastHw, MatchesRefOnPartialBricksFromOutside) {
  constexpr int res = 100;
  constexpr float size = 4.0f;
  const Intrinsics K{240.0f, 240.0f, 159.5f, 119.5f};
  Volume vol(res, size);
  Pose cam = Pose::Identity();
  cam(0, 3) = 2;
  cam(1, 3) = 2;
  for (int i = 0; i < 2; ++i) ref::integrate(vol, Image<float>(kW, kH, 1.7f), K, cam, {});
  for (float z0 : {0.0f, -1.0f}) {
    SCOPED_TRACE("camera z " + std::to_string(z0));
    Pose from = cam;
    from(0, 3) = 2.3f;  // off-axis, so that rays cross the volume's side faces too
    from(2, 3) = z0;
    const RaycastMaps ref = cast_ref(vol, K, from), hw = cast_hw(vol, K, from);
    ASSERT_GT(count_hits(ref), kW * kH / 4);
    const eval::KernelError ev = eval::compare_vertex(ref.vertex, hw.vertex);
    const eval::KernelError en = eval::compare_normal(ref.normal, hw.normal);
    EXPECT_EQ(ev.validity_mismatches, 0u);
    EXPECT_EQ(en.validity_mismatches, 0u);
    EXPECT_LT(ev.max_abs_error, 1e-5);  // measured 9.9e-7 m
    EXPECT_LT(en.max_abs_error, 1e-3);  // measured 3.5e-5
    std::printf("[ raycast hw ] res 100, camera z %g: vertex max abs %.3g m, normal max abs %.3g\n", z0,
                ev.max_abs_error, en.max_abs_error);
  }
}

TEST(RaycastHw, EmptyVolumeGivesNoHits) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const Volume vol(64, 4.0f);
  Pose cam = Pose::Identity();
  cam(0, 3) = 2;
  cam(1, 3) = 2;
  ctx.reset_counters();
  const RaycastMaps hw = cast_hw(ctx, vol, {240.0f, 240.0f, 159.5f, 119.5f}, cam);
  int odd = 0;
  EXPECT_EQ(count_hits(hw, &odd), 0);
  EXPECT_EQ(odd, 0) << "misses are vertex 0";
  EXPECT_EQ(ctx.counters.raycast_brick_fetches, 0u) << "every brick is empty: nothing to fetch";
}

TEST(RaycastHw, RejectsSizesBeyondTheDesign) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const Volume vol(16, 1.0f);
  Image<Vec3f> v, n;
  EXPECT_THROW(hw::raycast(ctx, v, n, 641, 10, vol, {240, 240, 320, 5}, Pose::Identity(), {}), InputError);
  EXPECT_THROW(hw::raycast(ctx, v, n, 10, 481, vol, {240, 240, 5, 240}, Pose::Identity(), {}), InputError);
}

/// C-sim time against ref on the thesis's frame (printed; bounded loosely so a slow machine passes).
TEST(RaycastHw, CsimTimeAgainstRef) {
  const RealVolume& rv = real_volume(true);
  const auto t0 = std::chrono::steady_clock::now();
  const RaycastMaps ref = cast_ref(*rv.vol, rv.K, rv.pose.back());
  const auto t1 = std::chrono::steady_clock::now();
  const RaycastMaps hw = cast_hw(*rv.vol, rv.K, rv.pose.back());
  const auto t2 = std::chrono::steady_clock::now();
  const double ref_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double hw_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  std::printf("[ raycast hw ] 320x240 at 256^3: ref %.1f ms, hw C-sim %.1f ms (%.2fx)\n", ref_ms, hw_ms,
              hw_ms / ref_ms);
  EXPECT_LT(hw_ms, 20 * ref_ms + 1000);
}

/// The cost model from the C-simulation's counts of a real frame (thesis configuration).
TEST(RaycastHw, CostModelFromCsimCounts) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const RealVolume& rv = real_volume(true);
  ctx.reset_counters();
  cast_hw(ctx, *rv.vol, rv.K, rv.pose.back());
  eval::HwCostInputs in;  // 640x480 / 2, 256^3
  in.raycast_steps_per_frame = static_cast<double>(ctx.counters.raycast_steps);
  in.raycast_brick_fetches_per_frame = static_cast<double>(ctx.counters.raycast_brick_fetches);
  const eval::HwCostEstimate e = eval::hw_cost_raycast(in);
  std::printf("[ raycast hw ] cost: %.0f cycles = %.1f ms at 100 MHz; %s\n", e.cycles, e.ms, e.formula.c_str());
  EXPECT_EQ(e.kernel, "raycast");
  EXPECT_EQ(e.thesis_ms, -1);
  // Iterations with the refills overlapped (measured 2.72M cycles, 27 ms); a single refill engine
  // bounds them from below by 761 cycles per refill.
  EXPECT_GT(e.cycles, in.raycast_steps_per_frame);
  EXPECT_GT(in.raycast_steps_per_frame, 761 * in.raycast_brick_fetches_per_frame);
  EXPECT_GT(e.ms, 15);
  EXPECT_LT(e.ms, 45);
  EXPECT_NE(e.formula.find("C-sim count"), std::string::npos);
  // Without counts the model's typical figures give the same order.
  const eval::HwCostEstimate typical = eval::hw_cost_raycast(eval::HwCostInputs{});
  EXPECT_NEAR(typical.ms, e.ms, 0.2 * e.ms);
}

}  // namespace
}  // namespace hf::test
