// fast::integrate's saturated bricks (src/kernels/integrate/integrate_saturation.hpp): bricks
// whose voxels all sit at the weight cap with a tsdf the free-space update leaves unchanged are
// skipped when the frame sees only free space beyond them. The tests run with a low weight cap so
// that a few frames saturate the free space, and demand ref's voxels bit for bit where the
// bricks are skipped, where a surface moves into saturated space, and after writes the cache did
// not see; and they check that bricks were in fact skipped and that every flag is true.
#include <gtest/gtest.h>

#include <iterator>
#include <string>
#include <random>
#include <vector>

#include <omp.h>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"
#include "kernels/fast.hpp"
#include "kernels/integrate/integrate_math.hpp"
#include "kernels/integrate/integrate_saturation.hpp"
#include "kernels/ref.hpp"
#include "kernels/simd_dispatch.hpp"
#include "support/depth_sequence.hpp"

namespace hf::test {
namespace {

constexpr bool kExact = kFloatExprsRoundAlike;

size_t voxel_differences(const Volume& a, const Volume& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.voxels.size(); ++i)
    n += a.voxels[i].tsdf != b.voxels[i].tsdf || a.voxels[i].weight != b.voxels[i].weight;
  return n;
}

/// Flags set on a brick holding a voxel that is not saturated (the invariant the skip relies on),
/// checked voxel by voxel against the update itself: f = 1 must leave the voxel as it is.
size_t false_flags(const Volume& vol, int max_weight) {
  const SaturatedBricks& sat = vol.saturated;
  const int n = vol.resolution, nb = sat.bricks;
  size_t wrong = 0;
  for (int bz = 0; bz < nb; ++bz)
    for (int by = 0; by < nb; ++by)
      for (int bx = 0; bx < nb; ++bx) {
        if (!sat.flags[(static_cast<size_t>(bz) * nb + by) * nb + bx]) continue;
        bool ok = true;
        for (int z = bz * 8; z < std::min(n, bz * 8 + 8); ++z)
          for (int y = by * 8; y < std::min(n, by * 8 + 8); ++y)
            for (int x = bx * 8; x < std::min(n, bx * 8 + 8); ++x) {
              const Voxel v = vol.voxels[vol.index(x, y, z)];
              float t = v.tsdf_float(), w = v.weight;
              integrate_voxel(t, w, 1.0f, 0.1f, static_cast<float>(max_weight));
              ok &= v.weight == max_weight && Voxel::pack(t) == v.tsdf && static_cast<int16_t>(w) == v.weight;
            }
        wrong += !ok;
      }
  return wrong;
}

size_t flagged(const Volume& vol) {
  size_t n = 0;
  for (uint8_t f : vol.saturated.flags) n += f;
  return n;
}

/// A wall facing the camera at `depth_m` everywhere (a constant depth image), a hole in its middle.
Image<float> wall(float depth_m) {
  Image<float> d(kW, kH, depth_m);
  for (int v = kH / 2 - 10; v < kH / 2 + 10; ++v)
    for (int u = kW / 2 - 10; u < kW / 2 + 10; ++u) d(u, v) = 0;
  return d;
}

TEST(IntegrateSaturation, FixedPointsAreTheFreeSpaceValuesAtTheCap) {
  const fast::FreeSpaceFixedPoints fixed(100);
  EXPECT_TRUE(fixed.voxel_saturated(Voxel{Voxel::pack(1.0f), 100})) << "+1 at the cap stays +1";
  EXPECT_FALSE(fixed.voxel_saturated(Voxel{Voxel::pack(1.0f), 99})) << "below the cap the weight grows";
  EXPECT_FALSE(fixed.voxel_saturated(Voxel{Voxel::pack(0.5f), 100})) << "0.5 moves towards +1";
  EXPECT_FALSE(fixed.voxel_saturated(Voxel{Voxel::pack(-1.0f), 100}));
  // (100 t + 1) / 101 - t = (1 - t) / 101: truncation returns a value to itself only while that
  // step is under one unit of the packing, so every fixed point lies within 101 units of +1.
  int count = 0;
  for (int t = -32768; t <= 32767; ++t)
    if (fixed.voxel_saturated(Voxel{static_cast<int16_t>(t), 100})) {
      ++count;
      EXPECT_GE(t, 32766 - 101) << t;
    }
  EXPECT_GE(count, 1);
}

TEST(IntegrateSaturation, SkippedBricksLeaveRefsVoxelsOnAWall) {
  // 128^3 over 4 m, the camera at the middle of one face looking in along +z.
  constexpr int kRes = 128;
  Pose pose = Pose::Identity();
  pose.topRightCorner<3, 1>() = Eigen::Vector3f(2.0f, 2.0f, 0.05f);
  const Intrinsics K = k320();
  IntegrateParams p;
  p.max_weight = 4;
  for (const bool avx2 : {true, false}) {
    if (avx2 && !fast::cpu_has_avx2()) continue;
    SCOPED_TRACE(avx2 ? "AVX2 rows" : "SSE / scalar rows");
    fast::set_avx2_allowed(avx2);
    Volume by_ref(kRes, 4.0f), by_fast(kRes, 4.0f);
    // A wall 3 m away saturates the free space before it within four frames (weight cap 4) and
    // keeps it so for eight more; then the wall moves to 1.5 m, into saturated bricks, and back
    // to 3 m, where part of the space is still saturated and part is not.
    const float walls[] = {3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 1.5f, 1.5f, 3.0f, 3.0f};
    long long skipped = 0;
    for (size_t i = 0; i < std::size(walls); ++i) {
      SCOPED_TRACE("frame " + std::to_string(i) + ", wall at " + std::to_string(walls[i]) + " m");
      const Image<float> d = wall(walls[i]);
      ref::integrate(by_ref, d, K, pose, p);
      fast::integrate(by_fast, d, K, pose, p);
      skipped += by_fast.saturated.skipped_last_call;
      if (i == 11) {
        EXPECT_GT(by_fast.saturated.skipped_last_call, 100) << "the saturated free space is skipped";
      }
      if (kExact) {
        EXPECT_EQ(voxel_differences(by_fast, by_ref), 0u);
      }
      ASSERT_TRUE(by_fast.saturated.valid);
      EXPECT_EQ(false_flags(by_fast, p.max_weight), 0u);
    }
    EXPECT_GT(flagged(by_fast), 100u);
    EXPECT_GT(skipped, 300);
  }
  fast::set_avx2_allowed(true);
}

TEST(IntegrateSaturation, MatchesRefOnANoisyRoomWithALowCap) {
  // The noisy synthetic room, frames 0, 3, ..., 33 and back: weight cap 3 saturates the free
  // space within the first frames, the camera motion then moves surfaces through it.
  const DepthSequence seq = make_depth_sequence(true, 12, 3, 8.0f);
  IntegrateParams p;
  p.max_weight = 3;
  Volume by_ref(256, 8.0f), by_fast(256, 8.0f);
  long long skipped = 0;
  for (int k = 0; k < 16; ++k) {
    const int i = k < 12 ? k : 22 - k;  // 0..11, then 10, 9, 8, 7
    SCOPED_TRACE("step " + std::to_string(k));
    ref::integrate(by_ref, seq.depth[i], seq.K, seq.pose[i], p);
    fast::integrate(by_fast, seq.depth[i], seq.K, seq.pose[i], p);
    skipped += by_fast.saturated.skipped_last_call;
    const size_t differ = voxel_differences(by_fast, by_ref);
    if (kExact) {
      EXPECT_EQ(differ, 0u);
    } else {
      EXPECT_LE(differ, 20u);
    }
  }
  EXPECT_GT(skipped, 1000) << "bricks must have been skipped";
  EXPECT_EQ(false_flags(by_fast, p.max_weight), 0u);
  // A write the cache did not see (through Volume::at) into a saturated brick: the next fast
  // integrate must rescan, not skip it.
  const SaturatedBricks& sat = by_fast.saturated;
  size_t b = 0;
  while (b < sat.flags.size() && !sat.flags[b]) ++b;
  ASSERT_LT(b, sat.flags.size());
  const int nb = sat.bricks, bx = static_cast<int>(b % nb), by = static_cast<int>(b / nb % nb),
            bz = static_cast<int>(b / nb / nb);
  by_fast.at(bx * 8 + 3, by * 8 + 3, bz * 8 + 3).weight = 1;
  by_ref.at(bx * 8 + 3, by * 8 + 3, bz * 8 + 3).weight = 1;
  EXPECT_FALSE(by_fast.saturated.valid);
  ref::integrate(by_ref, seq.depth[7], seq.K, seq.pose[7], p);
  fast::integrate(by_fast, seq.depth[7], seq.K, seq.pose[7], p);
  if (kExact) {
    EXPECT_EQ(voxel_differences(by_fast, by_ref), 0u);
  }
  EXPECT_TRUE(by_fast.saturated.valid);
  EXPECT_EQ(false_flags(by_fast, p.max_weight), 0u);
}

TEST(IntegrateSaturation, MatchesRefOnRandomScenesThatChange) {
  // A differential test over many frames: a scene of random rectangles (depths 0.2-3 m, holes)
  // that keeps still long enough to saturate (cap 3), then changes one rectangle per frame, seen
  // from slightly moving poses; one thread (blocks in order, so scratch state left by one block
  // meets the next) and two; 64^3 voxels over 2 m (ref is quick), and 60^3, whose last bricks
  // the volume's edge cuts.
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<float> depth_m(0.2f, 3.0f), unit(0.0f, 1.0f);
  struct Rect {
    int u0, v0, u1, v1;
    float d;
  };
  auto random_rect = [&] {
    Rect r;
    r.u0 = static_cast<int>(unit(rng) * kW), r.v0 = static_cast<int>(unit(rng) * kH);
    r.u1 = std::min(kW, r.u0 + 10 + static_cast<int>(unit(rng) * kW / 2));
    r.v1 = std::min(kH, r.v0 + 10 + static_cast<int>(unit(rng) * kH / 2));
    r.d = unit(rng) < 0.2f ? 0.0f : depth_m(rng);
    return r;
  };
  std::vector<Rect> scene(8);
  for (Rect& r : scene) r = random_rect();
  IntegrateParams p;
  p.max_weight = 3;
  const Intrinsics K = k320();
  const struct {
    int threads, resolution;
  } runs[] = {{1, 64}, {2, 64}, {2, 60}};
  for (const auto& run : runs) {
    SCOPED_TRACE(std::to_string(run.threads) + " thread(s), " + std::to_string(run.resolution) + "^3");
    const int before = omp_get_max_threads();
    omp_set_num_threads(run.threads);
    const float size_m = 2.0f * run.resolution / 64;
    Volume by_ref(run.resolution, size_m), by_fast(run.resolution, size_m);
    long long skipped = 0;
    for (int frame = 0; frame < 60; ++frame) {
      if (frame >= 6 && frame % 2 == 0) scene[static_cast<size_t>(frame / 2) % scene.size()] = random_rect();
      Image<float> d(kW, kH, 2.5f);
      for (const Rect& r : scene)
        for (int v = r.v0; v < r.v1; ++v)
          for (int u = r.u0; u < r.u1; ++u) d(u, v) = r.d;
      Pose pose = Pose::Identity();
      pose.topRightCorner<3, 1>() = Eigen::Vector3f(1.0f + 0.01f * (frame % 3), 1.0f, 0.02f + 0.01f * (frame % 2));
      ref::integrate(by_ref, d, K, pose, p);
      fast::integrate(by_fast, d, K, pose, p);
      skipped += by_fast.saturated.skipped_last_call;
      if (kExact) {
        ASSERT_EQ(voxel_differences(by_fast, by_ref), 0u) << "frame " << frame;
      }
    }
    omp_set_num_threads(before);
    EXPECT_GT(skipped, 500) << "bricks must have been skipped";
    EXPECT_EQ(false_flags(by_fast, p.max_weight), 0u);
  }
}

TEST(IntegrateSaturation, OtherWritersAndResetInvalidateTheFlags) {
  const DepthSequence seq = make_depth_sequence(false, 1, 1, 8.0f);
  IntegrateParams p;
  p.max_weight = 1;  // one frame saturates
  Volume vol(256, 8.0f);
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], p);
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], p);
  EXPECT_TRUE(vol.saturated.valid);
  EXPECT_GT(vol.saturated.skipped_last_call, 0) << "the second frame skips the space the first saturated";
  ref::integrate(vol, seq.depth[0], seq.K, seq.pose[0], p);
  EXPECT_FALSE(vol.saturated.valid) << "ref writes through Volume::at()";
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], p);
  EXPECT_TRUE(vol.saturated.valid);
  vol.invalidate_occupancy();
  EXPECT_FALSE(vol.saturated.valid);
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], p);
  vol.reset();
  EXPECT_FALSE(vol.saturated.valid);
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], p);
  EXPECT_EQ(vol.saturated.skipped_last_call, 0) << "a reset volume has nothing saturated";
  // A different weight cap makes every flag meaningless: rescanned, and none hold at cap 2.
  p.max_weight = 2;
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], p);
  EXPECT_EQ(vol.saturated.weight, 2);
  EXPECT_EQ(false_flags(vol, 2), 0u);
}

}  // namespace
}  // namespace hf::test
