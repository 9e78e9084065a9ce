// The fast schedule of integrate and raycast against ref on the noisy synthetic room sequence, and
// the empty-space cache (Volume::occupancy) that the fast raycast skips with: kept by
// fast::integrate, left stale by any other writer and then rebuilt, reset by Volume::reset().
//
// Both fast kernels are designed to reproduce ref bit for bit (integrate: ref's float positions,
// ref's tests on every voxel that can pass them; raycast: ref's samples at ref's t, skipped only
// where no sample can stop the march). Where the compiler cannot contract a*b+c into an FMA
// (x86-64 without -mfma, as this project builds) the tests demand exactly that; elsewhere a
// contraction placed differently in the two loops may move a last bit, and they allow a few
// such voxels / pixels.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "hlsfusion/config.hpp"  // synthetic_fixture.hpp uses Config
#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"
#include "kernels/fast.hpp"
#include "kernels/raycast/raycast_math.hpp"
#include "kernels/ref.hpp"
#include "kernels/simd_dispatch.hpp"
#include "support/compare.hpp"
#include "support/depth_sequence.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf::test {
namespace {

constexpr bool kExact = kFloatExprsRoundAlike;

// The thesis configuration: 320x240 compute size (ratio 2), 256^3 voxels over 8 m.
constexpr int kThesisRes = 256;
constexpr float kThesisSize = 8.0f;
constexpr int kFrames = 5;
constexpr int kFrameStride = 8;  // frames 0, 8, ..., 32: ~0.3 m of real camera motion

/// Noisy frames 0, 8, ..., 32 (support/depth_sequence.hpp).

const DepthSequence& sequence() {
  static const DepthSequence seq = make_depth_sequence(true, kFrames, kFrameStride, kThesisSize);
  return seq;
}

/// ref::integrate of every frame of the sequence.
const Volume& ref_volume() {
  static const std::unique_ptr<Volume> vol = [] {
    auto v = std::make_unique<Volume>(kThesisRes, kThesisSize);
    for (int i = 0; i < kFrames; ++i) ref::integrate(*v, sequence().depth[i], sequence().K, sequence().pose[i], {});
    return v;
  }();
  return *vol;
}

size_t voxel_differences(const Volume& a, const Volume& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.voxels.size(); ++i)
    n += a.voxels[i].tsdf != b.voxels[i].tsdf || a.voxels[i].weight != b.voxels[i].weight;
  return n;
}

struct Maps {
  Image<Vec3f> vertex, normal;
  int hits = 0;
};

Maps cast(const Volume& vol, const Pose& pose, Schedule s) {
  Maps m;
  raycast(m.vertex, m.normal, kW, kH, vol, sequence().K, pose, {}, s);
  for (const Vec3f& n : m.normal.data) m.hits += valid_normal(n);
  return m;
}

/// Fast maps against ref's. Tolerances where contraction may differ (see the file comment): a
/// moved last bit shifts a crossing by far less than 1 mm and a normal by far less than 0.01,
/// and can flip a pixel only where the march barely touches a surface (a silhouette), so 0.1 %
/// of the pixels may differ in validity and 0.1 % of the common hits may exceed those bounds.
void expect_maps_match(const Maps& fast, const Maps& ref, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_GT(ref.hits, kW * kH / 2) << "the pose must see the reconstruction";
  if (kExact) {
    size_t differ = 0;
    for (size_t i = 0; i < ref.vertex.size(); ++i)
      differ += std::memcmp(&fast.vertex.data[i], &ref.vertex.data[i], sizeof(Vec3f)) != 0 ||
                std::memcmp(&fast.normal.data[i], &ref.normal.data[i], sizeof(Vec3f)) != 0;
    EXPECT_EQ(differ, 0u) << "pixels whose vertex or normal differ from ref in any bit";
  }
  NearOptions opt;
  opt.max_fraction_mismatch = kExact ? 0.0 : 1e-3;
  opt.max_fraction_over = kExact ? 0.0 : 1e-3;
  EXPECT_TRUE(images_near(fast.vertex, ref.vertex, kExact ? 0.0 : 1e-3, opt)) << "vertex (m)";
  EXPECT_TRUE(images_near(fast.normal, ref.normal, kExact ? 0.0 : 1e-2, opt)) << "normal";
}

/// Every voxel below the skip threshold must have its sub-brick subsets marked: the invariant
/// that makes skipping safe. Returns the number of voxels whose marks are missing.
size_t unmarked_voxels(const Volume& vol) {
  const BrickOccupancy& occ = vol.occupancy;
  const int n = vol.resolution, ns = occ.sub_bricks, shift = BrickOccupancy::kSubShift;
  size_t missing = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (vol.voxels[vol.index(x, y, z)].tsdf >= kSkipTsdfPacked) continue;
        const unsigned mask =
            occ.voxel_masks[(static_cast<size_t>(z >> shift) * ns + (y >> shift)) * ns + (x >> shift)];
        const unsigned need = brick_subset_bits(x, y, z, shift);
        missing += (mask & need) != need;
      }
  return missing;
}

TEST(VolumeFast, IntegrateMatchesRefVoxelForVoxelOverFrames) {
  const DepthSequence& seq = sequence();
  Volume by_ref(kThesisRes, kThesisSize), by_fast(kThesisRes, kThesisSize);
  for (int i = 0; i < kFrames; ++i) {
    SCOPED_TRACE("after frame " + std::to_string(i * kFrameStride));
    ref::integrate(by_ref, seq.depth[i], seq.K, seq.pose[i], {});
    fast::integrate(by_fast, seq.depth[i], seq.K, seq.pose[i], {});
    size_t observed = 0;
    for (const Voxel& v : by_ref.voxels) observed += v.weight > 0;
    EXPECT_GT(observed, 500000u) << "the frames must update a real part of the volume";
    // Exact on x86-64; elsewhere a contraction may move a voxel's rounding (1 in 10^5 allowed).
    const size_t differ = voxel_differences(by_fast, by_ref);
    if (kExact) {
      EXPECT_EQ(differ, 0u) << "voxels whose tsdf or weight differ from ref";
    } else {
      EXPECT_LE(differ, observed / 100000) << "voxels whose tsdf or weight differ from ref";
    }
  }
  // fast::integrate kept the empty-space cache of a fresh volume valid and complete.
  EXPECT_TRUE(by_fast.occupancy.masks_valid);
  EXPECT_EQ(unmarked_voxels(by_fast), 0u);
}

// The fast schedule's AVX2 row kernels (run-time dispatch, kernels/simd_dispatch.hpp) and its
// SSE / scalar paths give the same voxels bit for bit: one binary, identical results on
// x86-64-v2 and v3 machines. (The test above runs whichever path this CPU takes.)
TEST(VolumeFast, IntegrateSameOnEverySimdPath) {
  if (!fast::cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2: only the SSE path runs";
  const DepthSequence& seq = sequence();
  Volume with_avx2(kThesisRes, kThesisSize), without(kThesisRes, kThesisSize);
  for (int i = 0; i < kFrames; ++i) {
    fast::set_avx2_allowed(true);
    fast::integrate(with_avx2, seq.depth[i], seq.K, seq.pose[i], {});
    fast::set_avx2_allowed(false);
    fast::integrate(without, seq.depth[i], seq.K, seq.pose[i], {});
    fast::set_avx2_allowed(true);
    EXPECT_EQ(voxel_differences(with_avx2, without), 0u) << "after frame " << i * kFrameStride;
    EXPECT_EQ(with_avx2.occupancy.voxel_masks, without.occupancy.voxel_masks) << "after frame " << i * kFrameStride;
  }
  EXPECT_EQ(voxel_differences(with_avx2, ref_volume()), 0u) << "against ref";
}

TEST(VolumeFast, RaycastMatchesRefFromTrackedAndFreshPoses) {
  const DepthSequence& seq = sequence();
  const Volume& vol = ref_volume();  // ref-integrated: the fast raycast builds its cache by a rescan
  // A fresh pose 10 cm from the last one (sideways and forward) and turned by 3 degrees, which
  // no frame was integrated from.
  Pose fresh = seq.pose.back();
  fresh.topRightCorner<3, 1>() += fresh.topLeftCorner<3, 3>() * Eigen::Vector3f(0.08f, 0.0f, 0.06f);
  fresh.topLeftCorner<3, 3>() =
      fresh.topLeftCorner<3, 3>() * Eigen::AngleAxisf(3.0f * static_cast<float>(M_PI) / 180, Eigen::Vector3f::UnitY()).toRotationMatrix();
  const struct {
    const char* name;
    Pose pose;
  } views[] = {{"last frame's pose", seq.pose.back()}, {"first frame's pose", seq.pose.front()}, {"fresh pose", fresh}};
  for (const auto& v : views) expect_maps_match(cast(vol, v.pose, Schedule::fast), cast(vol, v.pose, Schedule::ref), v.name);
}

TEST(VolumeFast, RaycastSameOnAnyThreadCount) {
  // The tile bounds are built by slices of bricks in parallel and merged by min; the rays by rows.
  const Volume& vol = ref_volume();
  const Pose& pose = sequence().pose.back();
  const Maps ref = cast(vol, pose, Schedule::ref);
  const int before = omp_get_max_threads();
  Maps first;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const Maps m = cast(vol, pose, Schedule::fast);
    omp_set_num_threads(before);
    if (threads == 1) {
      expect_maps_match(m, ref, "one thread");
      first = m;
      continue;
    }
    EXPECT_EQ(m.hits, first.hits) << threads << " threads";
    EXPECT_EQ(std::memcmp(m.vertex.data.data(), first.vertex.data.data(), m.vertex.data.size() * sizeof(Vec3f)), 0)
        << threads << " threads";
    EXPECT_EQ(std::memcmp(m.normal.data.data(), first.normal.data.data(), m.normal.data.size() * sizeof(Vec3f)), 0)
        << threads << " threads";
  }
}

TEST(VolumeFast, StaleCacheIsRebuiltAfterRefIntegrate) {
  const DepthSequence& seq = sequence();
  // The fast pipeline's state after four frames: fast integrate, fast raycast (cache current).
  Volume vol(kThesisRes, kThesisSize);
  for (int i = 0; i < kFrames - 1; ++i) fast::integrate(vol, seq.depth[i], seq.K, seq.pose[i], {});
  cast(vol, seq.pose[kFrames - 2], Schedule::fast);
  ASSERT_TRUE(vol.occupancy.masks_valid && vol.occupancy.cells_valid);
  // A mixed schedule: ref integrates the last frame. It writes through Volume::at(), which marks
  // the cache stale, so the fast raycast must rescan and still match ref.
  ref::integrate(vol, seq.depth.back(), seq.K, seq.pose.back(), {});
  EXPECT_FALSE(vol.occupancy.masks_valid) << "ref::integrate must leave the cache marked stale";
  expect_maps_match(cast(vol, seq.pose.back(), Schedule::fast), cast(vol, seq.pose.back(), Schedule::ref),
                    "after ref integrate");
  EXPECT_TRUE(vol.occupancy.masks_valid) << "the fast raycast rebuilt the cache";
  EXPECT_EQ(unmarked_voxels(vol), 0u);
  // fast::integrate on top of the rebuilt cache keeps it valid, and matches ref's voxels.
  Volume by_ref = ref_volume();
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], {});
  ref::integrate(by_ref, seq.depth[0], seq.K, seq.pose[0], {});
  EXPECT_TRUE(vol.occupancy.masks_valid);
  EXPECT_EQ(unmarked_voxels(vol), 0u);
  expect_maps_match(cast(vol, seq.pose[0], Schedule::fast), cast(by_ref, seq.pose[0], Schedule::ref),
                    "fast integrate after the rebuild");
}

TEST(VolumeFast, DirectVoxelWritesNeedInvalidateOccupancy) {
  const DepthSequence& seq = sequence();
  Volume vol(kThesisRes, kThesisSize);
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], {});
  const Maps before = cast(vol, seq.pose[0], Schedule::fast);
  // A solid block 1 m in front of the camera, in space the cache knows to be empty, written
  // straight into `voxels` (as a loader or a test might), then announced.
  const Eigen::Vector3f centre = seq.pose[0].topLeftCorner<3, 3>() * Eigen::Vector3f(0, 0, 1.0f) +
                                 seq.pose[0].topRightCorner<3, 1>();
  const int c[3] = {static_cast<int>(centre.x() / vol.voxel_size_m()), static_cast<int>(centre.y() / vol.voxel_size_m()),
                    static_cast<int>(centre.z() / vol.voxel_size_m())};
  for (int z = c[2] - 4; z <= c[2] + 4; ++z)
    for (int y = c[1] - 4; y <= c[1] + 4; ++y)
      for (int x = c[0] - 4; x <= c[0] + 4; ++x) vol.voxels[vol.index(x, y, z)] = Voxel{Voxel::pack(-0.5f), 1};
  vol.invalidate_occupancy();
  const Maps after = cast(vol, seq.pose[0], Schedule::fast);
  EXPECT_GT(after.hits, 0);
  const Vec3f mid = after.vertex(kW / 2, kH / 2);
  EXPECT_NEAR(std::sqrt((mid.x - centre.x()) * (mid.x - centre.x()) + (mid.y - centre.y()) * (mid.y - centre.y()) +
                        (mid.z - centre.z()) * (mid.z - centre.z())),
              0.13, 0.06)
      << "the centre ray must stop on the block's front face (4.5 voxels before its centre)";
  EXPECT_NE(std::memcmp(&before.vertex(kW / 2, kH / 2), &mid, sizeof(Vec3f)), 0);
  expect_maps_match(after, cast(vol, seq.pose[0], Schedule::ref), "after a direct write");
}

TEST(VolumeFast, ResetEmptiesTheCache) {
  const DepthSequence& seq = sequence();
  Volume vol(kThesisRes, kThesisSize);
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], {});
  ASSERT_GT(cast(vol, seq.pose[0], Schedule::fast).hits, kW * kH / 2);
  vol.reset();
  EXPECT_TRUE(vol.occupancy.masks_valid && vol.occupancy.cells_valid);
  for (uint8_t m : vol.occupancy.voxel_masks) ASSERT_EQ(m, 0);
  for (uint8_t d : vol.occupancy.distance) ASSERT_EQ(d, 255);
  EXPECT_EQ(cast(vol, seq.pose[0], Schedule::fast).hits, 0);
  // And it fills again as before.
  fast::integrate(vol, seq.depth[0], seq.K, seq.pose[0], {});
  expect_maps_match(cast(vol, seq.pose[0], Schedule::fast), cast(vol, seq.pose[0], Schedule::ref), "after reset");
}

TEST(VolumeFast, OccupancyGridIsSmall) {
  const Volume vol(kThesisRes, kThesisSize);
  const BrickOccupancy& occ = vol.occupancy;
  const size_t bytes = occ.voxel_masks.size() + occ.sub_cells.size() + occ.distance.size();
  EXPECT_EQ(bytes, 64u * 64 * 64 + 2u * 32 * 32 * 32);  // 320 KiB
  EXPECT_LT(bytes, vol.voxels.size() * sizeof(Voxel) / 100) << "under 1 % of the voxels' memory";
}

TEST(VolumeFast, OddResolutionsMatchRef) {
  // Bricks that do not tile the volume (resolution 100 = 25 sub-bricks, 12.5 bricks per side),
  // rays that start inside and leave through every face.
  const DepthSequence& seq = sequence();
  Volume by_ref(100, 5.0f), by_fast(100, 5.0f);
  Pose p = seq.pose[0];
  p.topRightCorner<3, 1>() -= Eigen::Vector3f(1.5f, 1.5f, 1.2f);  // the room's origin moved into this smaller cube
  for (int i = 0; i < 2; ++i) {
    ref::integrate(by_ref, seq.depth[i], seq.K, p, {});
    fast::integrate(by_fast, seq.depth[i], seq.K, p, {});
  }
  const size_t differ = voxel_differences(by_fast, by_ref);
  if (kExact) {
    EXPECT_EQ(differ, 0u);
  }
  EXPECT_EQ(unmarked_voxels(by_fast), 0u);
  Maps f, r;
  raycast(f.vertex, f.normal, kW, kH, by_fast, seq.K, p, {}, Schedule::fast);
  raycast(r.vertex, r.normal, kW, kH, by_ref, seq.K, p, {}, Schedule::ref);
  for (const Vec3f& n : r.normal.data) r.hits += valid_normal(n);
  EXPECT_GT(r.hits, 1000);
  NearOptions opt;
  opt.max_fraction_mismatch = kExact ? 0.0 : 1e-3;
  opt.max_fraction_over = kExact ? 0.0 : 1e-3;
  EXPECT_TRUE(images_near(f.vertex, r.vertex, kExact ? 0.0 : 1e-3, opt));
  EXPECT_TRUE(images_near(f.normal, r.normal, kExact ? 0.0 : 1e-2, opt));
}

TEST(VolumeFast, RaycastMatchesRefInEveryDirection) {
  // Rays along every direction through every kind of region (empty cubes of bricks, empty and
  // occupied sub-bricks, the volume's faces): a closed room of six walls with three balls, fused
  // by ref from twelve random views near the centre, cast from six of them moved a little.
  // Exact depth, no noise.
  constexpr int res = 128;
  constexpr float size = 4.0f;
  Scene room;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[a] = 1;
    room.planes.push_back({n, 0.35});
    room.planes.push_back({-n, -3.6});
  }
  room.spheres.push_back({{1.2, 2.6, 2.9}, 0.45});
  room.spheres.push_back({{2.9, 1.3, 1.1}, 0.35});
  room.spheres.push_back({{2.4, 2.9, 1.6}, 0.25});
  const Intrinsics K = k320();
  Volume vol(res, size);
  std::srand(7);
  const auto r = [] { return std::rand() / static_cast<double>(RAND_MAX); };
  auto random_pose = [&] {
    const Eigen::Vector3d axis(r() - 0.5, r() - 0.5, r() - 0.5);
    return Eigen::Matrix4d(translation(1.7 + 0.6 * r(), 1.7 + 0.6 * r(), 1.7 + 0.6 * r()) * rotation(2 * M_PI * r(), axis));
  };
  std::vector<Eigen::Matrix4d> views;
  for (int i = 0; i < 12; ++i) {
    views.push_back(random_pose());
    ref::integrate(vol, render(room, K, views.back(), kW, kH).depth, K, to_pose(views.back()), {});
  }
  for (int i = 0; i < 6; ++i) {
    // Half of the views, moved by up to 5 cm and turned by up to 3 degrees.
    const Eigen::Vector3d axis(r() - 0.5, r() - 0.5, r() - 0.5);
    const Pose cam = to_pose(translation(0.05 * r(), 0.05 * r(), 0.05 * r()) * views[2 * i] *
                             rotation(3 * M_PI / 180 * r(), axis));
    // The default planes, then rays from the camera's centre and from behind it (a near plane
    // of 0 or below: march lanes start at t <= 0) with a short far plane.
    const RaycastParams planes[] = {{}, {0.1f, 0.0f, 2.0f}, {0.1f, -0.3f, 2.5f}};
    for (const RaycastParams& p : planes) {
      Maps f, r;
      raycast(f.vertex, f.normal, kW, kH, vol, K, cam, p, Schedule::fast);
      raycast(r.vertex, r.normal, kW, kH, vol, K, cam, p, Schedule::ref);
      for (const Vec3f& n : r.normal.data) r.hits += valid_normal(n);
      SCOPED_TRACE("pose " + std::to_string(i) + ", near " + std::to_string(p.near_m));
      EXPECT_GT(r.hits, kW * kH / 4) << "the pose must see fused surfaces";
      NearOptions opt;
      opt.max_fraction_mismatch = kExact ? 0.0 : 1e-3;
      opt.max_fraction_over = kExact ? 0.0 : 1e-3;
      EXPECT_TRUE(images_near(f.vertex, r.vertex, kExact ? 0.0 : 1e-3, opt));
      EXPECT_TRUE(images_near(f.normal, r.normal, kExact ? 0.0 : 1e-2, opt));
    }
  }
}

TEST(VolumeFast, BadInputIsRejected) {
  Volume broken(16, 1.0f);
  broken.voxels.pop_back();
  const Image<float> depth(8, 6, 1.0f);
  Image<Vec3f> v, n;
  const Intrinsics K{8, 8, 3.5f, 2.5f};
  auto expect_error = [](auto&& f, const char* needle) {
    try {
      f();
      ADD_FAILURE() << "no InputError for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error([&] { fast::integrate(broken, depth, K, Pose::Identity(), {}); }, "voxels");
  expect_error([&] { fast::raycast(v, n, 8, 6, broken, K, Pose::Identity(), {}); }, "voxels");
  const Volume ok(16, 1.0f);
  RaycastParams zero_mu;
  zero_mu.mu_m = 0;  // a zero step: ref would march forever
  expect_error([&] { fast::raycast(v, n, 8, 6, ok, K, Pose::Identity(), zero_mu); }, "mu_m");
  Image<float> bad_depth(8, 6, 1.0f);
  bad_depth.data.pop_back();
  Volume fine(16, 1.0f);
  expect_error([&] { fast::integrate(fine, bad_depth, K, Pose::Identity(), {}); }, "depth image");
}

}  // namespace
}  // namespace hf::test
