// The fast schedule's AVX2 paths (run-time dispatch, kernels/simd_dispatch.hpp) against its
// SSE / scalar paths on the same real inputs: bit for bit the same outputs, so that one binary
// gives identical results on x86-64-v2 and x86-64-v3 machines (integrate's voxels are compared
// in volume_fast_test.cpp). On a CPU without AVX2 only one path exists and the tests skip.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "hlsfusion/config.hpp"
#include "hlsfusion/kernels.hpp"
#include "kernels/fast.hpp"
#include "kernels/simd_dispatch.hpp"
#include "support/depth_sequence.hpp"
#include "support/synthetic_fixture.hpp"
#include "support/tracking_frames.hpp"

namespace hf::test {
namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// Runs f() with the AVX2 paths allowed, then forbidden; restores them.
template <class F>
void both_paths(F f) {
  fast::set_avx2_allowed(true);
  f(true);
  fast::set_avx2_allowed(false);
  f(false);
  fast::set_avx2_allowed(true);
}

class SimdPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fast::cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2: only the SSE path runs";
  }
  static const std::vector<TrackFramePair>& pairs() {
    static const std::vector<TrackFramePair> p = make_track_pairs(true, {0, 300, 600}, 1);
    return p;
  }
  static const DepthSequence& sequence() {
    static const DepthSequence seq = make_depth_sequence(true, 3, 40, 8.0f);
    return seq;
  }
};

TEST_F(SimdPaths, BilateralFilterSameBits) {
  for (const Image<float>& d : sequence().depth) {
    Image<float> out[2];
    both_paths([&](bool avx2) { bilateral_filter(out[avx2], d, BilateralParams{}, Schedule::fast); });
    EXPECT_TRUE(same_bytes(out[0].data, out[1].data));
  }
}

TEST_F(SimdPaths, TrackReduceSameSums) {
  for (const TrackFramePair& fp : pairs()) {
    for (int l = 0; l < 3; ++l) {
      for (const Pose& pose : fp.poses()) {
        ReduceSums s[2];
        Image<TrackData> scratch;
        both_paths([&](bool avx2) {
          track_reduce(s[avx2], scratch, fp.level[l].vertex, fp.level[l].normal, fp.model_vertex, fp.model_normal,
                       pose, fp.model_pose, fp.K, TrackParams{}, Schedule::fast);
        });
        EXPECT_EQ(std::memcmp(s[0].v.data(), s[1].v.data(), sizeof s[0].v), 0) << "frame " << fp.index << " level " << l;
        EXPECT_GT(s[0].inliers(), 100) << "frame " << fp.index << " level " << l;
      }
    }
  }
}

// Rows of 317 pixels: 39 octets for the AVX2 loop, then a 5-pixel tail that the scalar loop adds
// to a partly filled octet (reduce_rows.hpp); the sums must still be the SSE path's.
TEST_F(SimdPaths, TrackReduceSameSumsOnRowsThatAreNoMultipleOfEight) {
  const TrackFramePair& fp = pairs()[1];
  const TrackLevel& L = fp.level[0];
  const int w = 317;
  Image<Vec3f> vertex(w, L.vertex.height), normal(w, L.vertex.height);
  for (int y = 0; y < vertex.height; ++y)
    for (int x = 0; x < w; ++x) {
      vertex(x, y) = L.vertex(x, y);
      normal(x, y) = L.normal(x, y);
    }
  ReduceSums s[2];
  Image<TrackData> scratch;
  both_paths([&](bool avx2) {
    track_reduce(s[avx2], scratch, vertex, normal, fp.model_vertex, fp.model_normal, fp.true_pose, fp.model_pose,
                 fp.K, TrackParams{}, Schedule::fast);
  });
  EXPECT_EQ(std::memcmp(s[0].v.data(), s[1].v.data(), sizeof s[0].v), 0);
  EXPECT_GT(s[0].inliers(), 1000);
}

// A wall 1 m in front of the camera, as the frame's maps and as the model's, seen from the same
// pose, placed so that pixel (x, y) projects to u = x, v = y exactly (every value below is exact
// in float): every pixel finds itself, the last one included, where the AVX2 path reads the
// model's last element another way (a 16-byte load there would read past the map's end).
TEST_F(SimdPaths, TrackReduceSameSumsWhereTheModelsLastPixelIsRead) {
  const Intrinsics K{256, 256, 160, 120};
  Image<Vec3f> vertex(320, 240), normal(320, 240, Vec3f{0, 0, -1});
  for (int y = 0; y < vertex.height; ++y)
    for (int x = 0; x < vertex.width; ++x)
      vertex(x, y) = Vec3f{(x - 0.5f - K.cx) / K.fx, (y - 0.5f - K.cy) / K.fy, 1.0f};  // u = fx X / Z + cx + 1/2
  const Pose pose = Pose::Identity();
  ReduceSums s[2];
  Image<TrackData> scratch;
  both_paths([&](bool avx2) {
    track_reduce(s[avx2], scratch, vertex, normal, vertex, normal, pose, pose, K, TrackParams{}, Schedule::fast);
  });
  EXPECT_EQ(std::memcmp(s[0].v.data(), s[1].v.data(), sizeof s[0].v), 0);
  EXPECT_EQ(s[0].inliers(), 320 * 240) << "every pixel finds itself";
}

TEST_F(SimdPaths, RaycastSameMaps) {
  const DepthSequence& seq = sequence();
  Volume vol(256, 8.0f);
  for (size_t i = 0; i < seq.depth.size(); ++i) integrate(vol, seq.depth[i], seq.K, seq.pose[i], {}, Schedule::fast);
  for (const Pose& pose : seq.pose) {
    Image<Vec3f> v[2], n[2];
    both_paths([&](bool avx2) {
      raycast(v[avx2], n[avx2], seq.depth[0].width, seq.depth[0].height, vol, seq.K, pose, {}, Schedule::fast);
    });
    EXPECT_TRUE(same_bytes(v[0].data, v[1].data));
    EXPECT_TRUE(same_bytes(n[0].data, n[1].data));
  }
}

}  // namespace
}  // namespace hf::test
