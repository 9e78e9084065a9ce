// The fast raycast's SIMD samples (raycast_simd.hpp) against the scalar ones ref uses
// (volume_interp / volume_gradient over Voxel::tsdf_float): the same bits at random points inside,
// on and outside the volume's faces, on cell boundaries and at NaN, over a volume holding every
// packed tsdf value from -32766 to 32766.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "hlsfusion/types.hpp"
#include "kernels/raycast/raycast_math.hpp"
#include "kernels/raycast/raycast_simd.hpp"

namespace hf::test {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Field {
  Volume vol{24, 0.75f};  // 3.125 cm voxels, as the default 256^3 over 8 m
  float inv_voxel = 1.0f / vol.voxel_size_m();
  Field() {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> packed(-32766, 32766);
    for (Voxel& v : vol.voxels) v.tsdf = static_cast<int16_t>(packed(rng));
    vol.voxels[5].tsdf = -32766, vol.voxels[6].tsdf = 32766, vol.voxels[7].tsdf = 0;
  }
  float ref_interp(const Vec3f& p) const {
    auto fetch = [this](int x, int y, int z) { return vol.at(x, y, z).tsdf_float(); };
    return volume_interp(fetch, vol.resolution, inv_voxel, p);
  }
  Vec3f ref_gradient(const Vec3f& p) const {
    auto fetch = [this](int x, int y, int z) { return vol.at(x, y, z).tsdf_float(); };
    return volume_gradient(fetch, vol.resolution, inv_voxel, vol.voxel_size_m(), p);
  }
};

/// Points that exercise every path: random ones over the volume and a margin around it (the
/// clamped faces), exact cell boundaries (fraction 0) and voxel centres, and NaN coordinates.
std::vector<Vec3f> probe_points(const Field& f) {
  std::vector<Vec3f> pts;
  std::mt19937 rng(11);
  const float size = f.vol.size_m, voxel = f.vol.voxel_size_m();
  std::uniform_real_distribution<float> inside(0.0f, size), around(-2 * voxel, size + 2 * voxel);
  for (int i = 0; i < 20000; ++i) pts.push_back({inside(rng), inside(rng), inside(rng)});
  for (int i = 0; i < 5000; ++i) pts.push_back({around(rng), around(rng), around(rng)});
  std::uniform_int_distribution<int> cell(-1, f.vol.resolution);
  for (int i = 0; i < 2000; ++i) {
    const float half = (i & 1) ? 0.5f : 1.0f;  // centres (fraction 0) and cell faces (0.5)
    pts.push_back({(cell(rng) + half) * voxel, (cell(rng) + half) * voxel, (cell(rng) + half) * voxel});
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pts.push_back({nan, 0.3f, 0.3f});
  pts.push_back({0.3f, nan, 0.3f});
  pts.push_back({0.3f, 0.3f, nan});
  pts.push_back({-0.0f, -0.0f, -0.0f});
  return pts;
}

TEST(RaycastSimd, InterpEqualsVolumeInterpBitForBit) {
  const Field f;
  size_t differ = 0, compared = 0;
  for (const Vec3f& p : probe_points(f)) {
    const float a = voxel_interp(f.vol.voxels.data(), f.vol.resolution, f.inv_voxel, p), b = f.ref_interp(p);
    differ += !same_bits(a, b) && !(std::isnan(a) && std::isnan(b));
    ++compared;
  }
  EXPECT_GT(compared, 27000u);
  EXPECT_EQ(differ, 0u) << "samples whose bits differ from volume_interp";
}

TEST(RaycastSimd, GradientEqualsVolumeGradientBitForBit) {
  const Field f;
  size_t differ = 0;
  for (const Vec3f& p : probe_points(f)) {
    auto simd = [&f](const Vec3f& q) { return voxel_interp(f.vol.voxels.data(), f.vol.resolution, f.inv_voxel, q); };
    const Vec3f a = central_gradient(simd, f.vol.voxel_size_m(), p);
    const Vec3f b = f.ref_gradient(p);
    const float as[3] = {a.x, a.y, a.z}, bs[3] = {b.x, b.y, b.z};
    for (int k = 0; k < 3; ++k) differ += !same_bits(as[k], bs[k]) && !(std::isnan(as[k]) && std::isnan(bs[k]));
  }
  EXPECT_EQ(differ, 0u) << "gradient components whose bits differ from volume_gradient";
}

TEST(RaycastSimd, InterpReadsTheFieldNotAConstant) {
  // Guards the test above against a broken fixture: the field must vary, so that equal bits
  // mean equal arithmetic.
  const Field f;
  const float voxel = f.vol.voxel_size_m();
  const float a = voxel_interp(f.vol.voxels.data(), f.vol.resolution, f.inv_voxel, Vec3f{3.3f * voxel, 4.1f * voxel, 5.7f * voxel});
  const float b = voxel_interp(f.vol.voxels.data(), f.vol.resolution, f.inv_voxel, Vec3f{9.2f * voxel, 2.6f * voxel, 7.4f * voxel});
  EXPECT_NE(a, b);
  EXPECT_GE(a, -1.0f);
  EXPECT_LE(a, 1.0f);
}

}  // namespace
}  // namespace hf::test
