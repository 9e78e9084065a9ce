// integrate + raycast (SLAMBench integrateKernel / raycastKernel): the TSDF of a known surface,
// voxel by voxel, and the surface raycast back out of it.
// integrate: sdf = (D - z) * sqrt(1 + (x/z)^2 + (y/z)^2) for the voxel centre (x, y, z) in the
// camera frame; if sdf > -mu: tsdf = clamp((w tsdf + min(1, sdf / mu)) / (w + 1), -1, 1), w = min(w + 1, max).
#include <gtest/gtest.h>

#include <cmath>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"

namespace hf::test {
namespace {

constexpr int kRes = 128;
constexpr float kSize = 4.0f;
constexpr double kVoxel = kSize / kRes;  // 3.125 cm
constexpr double kHalfVoxel = 0.5 * kVoxel;
// The TSDF of a fronto-parallel wall is linear along each ray inside the band, so the linearly
// interpolated crossing is exact up to rounding (measured 2e-5 m): far tighter than half a voxel.
constexpr double kFrontoTol = 1e-3;
// A slanted wall adds integrate's nearest-pixel depth lookup (a staircase; measured 2.5 mm).
constexpr double kSlantedTol = 6e-3;
static_assert(kFrontoTol < kHalfVoxel && kSlantedTol < kHalfVoxel, "tighter than the half-voxel bound");

/// Camera at the volume's (0.5, 0.5, 0) looking along +z, as the pipeline starts.
Eigen::Matrix4d start_camera() { return translation(2, 2, 0); }

Scene wall(double z) {
  Scene s;
  s.planes.push_back({{0, 0, 1}, z});
  return s;
}

Volume integrated(const Scene& scene, int times, const IntegrateParams& p, Schedule s, int res = kRes) {
  Volume vol(res, kSize);
  const Rendered r = render(scene, k320(), start_camera(), kW, kH);
  for (int i = 0; i < times; ++i) integrate(vol, r.depth, k320(), to_pose(start_camera()), p, s);
  return vol;
}

struct Raycast {
  Image<Vec3f> vertex, normal;
  int valid = 0;
};

Raycast cast(const Volume& vol, const Eigen::Matrix4d& cam, Schedule s, const RaycastParams& p = {}) {
  Raycast r;
  raycast(r.vertex, r.normal, kW, kH, vol, k320(), to_pose(cam), p, s);
  EXPECT_EQ(r.vertex.width, kW);
  EXPECT_EQ(r.vertex.height, kH);
  EXPECT_EQ(r.normal.width, kW);
  EXPECT_EQ(r.normal.height, kH);
  for (size_t i = 0; i < r.vertex.size(); ++i) {
    const bool hit = valid_normal(r.normal.data[i]);
    const Vec3f& v = r.vertex.data[i];
    if (!hit) {
      EXPECT_TRUE(v.x == 0 && v.y == 0 && v.z == 0) << "a miss must give vertex 0 (pixel " << i << ")";
    }
    r.valid += hit;
  }
  return r;
}

/// Pixels at least `m` px from the image border (the TSDF is unobserved just outside the frustum,
/// so the surface there is legitimately biased).
bool interior(int x, int y, int m = 16) { return x >= m && y >= m && x < kW - m && y < kH - m; }

class Integrate : public ScheduleTest {};

TEST_P(Integrate, EveryVoxelMatchesTheTsdfDefinition) {
  const double D = 1.5, mu = 0.1;
  const int times = 3;
  const Volume vol = integrated(wall(D), times, {}, GetParam());
  ASSERT_EQ(vol.resolution, kRes);
  ASSERT_EQ(vol.voxels.size(), static_cast<size_t>(kRes) * kRes * kRes);
  const Intrinsics K = k320();
  int updated = 0, untouched = 0, bad = 0;
  for (int z = 0; z < kRes; ++z) {
    for (int y = 0; y < kRes; ++y) {
      for (int x = 0; x < kRes; ++x) {
        // Voxel centre in the camera frame (camera at (2, 2, 0), no rotation).
        const double cx = (x + 0.5) * kVoxel - 2, cy = (y + 0.5) * kVoxel - 2, cz = (z + 0.5) * kVoxel;
        const double u = K.fx * cx / cz + K.cx, v = K.fy * cy / cz + K.cy;
        const bool inside = u >= 1 && v >= 1 && u <= kW - 2 && v <= kH - 2;
        const bool outside = u < -2 || v < -2 || u > kW + 1 || v > kH + 1;
        const double sdf = (D - cz) * std::sqrt(1 + (cx / cz) * (cx / cz) + (cy / cz) * (cy / cz));
        if (std::fabs(sdf + mu) < 1e-4) continue;  // on the truncation edge: either is right
        const Voxel& vox = vol.at(x, y, z);
        if (inside && sdf > -mu) {
          ++updated;
          const double expected = std::min(1.0, sdf / mu);
          if (vox.weight != times || std::fabs(vox.tsdf_float() - expected) > 2e-4) {
            if (bad++ < 5)
              ADD_FAILURE() << "voxel (" << x << ", " << y << ", " << z << ") sdf " << sdf << ": tsdf "
                            << vox.tsdf_float() << " weight " << vox.weight << ", expected " << expected
                            << " weight " << times;
          }
        } else if (outside || (inside && sdf < -mu)) {
          ++untouched;
          if (vox.weight != 0 || vox.tsdf != Voxel{}.tsdf) {
            if (bad++ < 5)
              ADD_FAILURE() << "voxel (" << x << ", " << y << ", " << z << ") sdf " << sdf << " must be untouched: tsdf "
                            << vox.tsdf << " weight " << vox.weight;
          }
        }
      }
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(updated, 50000);  // the frustum up to 1.6 m holds ~60000 voxels
  EXPECT_GT(untouched, 100000);
}

TEST_P(Integrate, InFrontIsEmptyBehindIsUnobserved) {
  // The voxel column through the image centre: x = y = 64 has its centre at 2.0156 m.
  const Volume vol = integrated(wall(1.5), 2, {}, GetParam());
  for (int z = 0; z < kRes; ++z) {
    const double depth = (z + 0.5) * kVoxel;
    const Voxel& v = vol.at(64, 64, z);
    if (depth < 0.2) continue;  // near the camera the column leaves the frustum
    if (depth < 1.5 - 0.1 - kVoxel) {
      EXPECT_GE(v.tsdf, 32765) << "z " << z << ": +1 (empty), up to int16 rounding";
      EXPECT_EQ(v.weight, 2) << "z " << z;
    } else if (depth > 1.5 + 0.1 + kVoxel) {
      EXPECT_EQ(v.weight, 0) << "z " << z;
    } else if (std::fabs(depth - 1.5) < 0.09) {
      EXPECT_EQ(v.weight, 2) << "z " << z;
      EXPECT_EQ(v.tsdf > 0, depth < 1.5) << "z " << z << " tsdf " << v.tsdf;
    }
  }
}

TEST_P(Integrate, RunningAverageOverFrames) {
  // Two different depths fused: each voxel holds the mean of the two truncated sdfs, weight 2.
  Volume vol(kRes, kSize);
  for (double D : {1.5, 1.56}) {
    const Rendered r = render(wall(D), k320(), start_camera(), kW, kH);
    integrate(vol, r.depth, k320(), to_pose(start_camera()), {}, GetParam());
  }
  int checked = 0;
  for (int z = 0; z < kRes; ++z) {
    const double cx = 64.5 * kVoxel - 2, cz = (z + 0.5) * kVoxel;
    const double s = std::sqrt(1 + 2 * (cx / cz) * (cx / cz));
    const double f1 = (1.5 - cz) * s / 0.1, f2 = (1.56 - cz) * s / 0.1;
    if (f1 <= -0.99 || f2 >= 0.99) continue;  // both inside the band, neither clamped
    ++checked;
    EXPECT_EQ(vol.at(64, 64, z).weight, 2) << "z " << z;
    EXPECT_NEAR(vol.at(64, 64, z).tsdf_float(), 0.5 * (f1 + f2), 2e-4) << "z " << z;
  }
  EXPECT_GE(checked, 4);
}

TEST_P(Integrate, WeightIsCappedAtMaxWeight) {
  IntegrateParams p;
  p.max_weight = 3;
  const Volume vol = integrated(wall(1.5), 5, p, GetParam(), 48);
  int at_cap = 0;
  for (const Voxel& v : vol.voxels) {
    ASSERT_LE(v.weight, 3);
    ASSERT_TRUE(v.weight == 0 || v.weight == 3) << v.weight;
    at_cap += v.weight == 3;
  }
  EXPECT_GT(at_cap, 1000);
}

TEST_P(Integrate, ZeroDepthPixelsAreSkipped) {
  Volume vol(kRes, kSize);
  integrate(vol, Image<float>(kW, kH, 0.0f), k320(), to_pose(start_camera()), {}, GetParam());
  for (const Voxel& v : vol.voxels) ASSERT_EQ(v.weight, 0);
}

class RaycastPlane : public ScheduleTest {};

TEST_P(RaycastPlane, RecoversFrontoParallelPlane) {
  const Volume vol = integrated(wall(1.5), 3, {}, GetParam());
  const Raycast r = cast(vol, start_camera(), GetParam());
  EXPECT_GT(r.valid, 0.9 * kW * kH);
  const Intrinsics K = k320();
  int checked = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Vec3f v = r.vertex(x, y), n = r.normal(x, y);
      if (!valid_normal(n)) {
        ASSERT_FALSE(interior(x, y)) << "interior miss at (" << x << ", " << y << ")";
        continue;
      }
      // World-frame vertex on the pixel's ray.
      EXPECT_NEAR(v.x, 2 + (x - K.cx) / K.fx * v.z, 1e-4) << "at (" << x << ", " << y << ")";
      EXPECT_NEAR(v.y, 2 + (y - K.cy) / K.fy * v.z, 1e-4) << "at (" << x << ", " << y << ")";
      if (!interior(x, y)) continue;
      ++checked;
      ASSERT_NEAR(v.z, 1.5, kFrontoTol) << "at (" << x << ", " << y << ")";
      ASSERT_LT((to_eigen(n) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-2)
          << "normal (" << n.x << ", " << n.y << ", " << n.z << ") at (" << x << ", " << y << ")";
    }
  }
  EXPECT_GT(checked, 50000);
}

TEST_P(RaycastPlane, FindsPlaneFromShiftedPose) {
  const Volume vol = integrated(wall(1.5), 3, {}, GetParam());
  const Eigen::Matrix4d cam = translation(2.1, 2, 0);
  const Raycast r = cast(vol, cam, GetParam());
  EXPECT_GT(r.valid, 0.8 * kW * kH);
  int checked = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Vec3f v = r.vertex(x, y);
      // Well inside the region the first camera observed (x in [1, 3] at 1.5 m).
      if (!valid_normal(r.normal(x, y)) || !interior(x, y) || v.x < 1.2f || v.x > 2.8f) continue;
      ++checked;
      ASSERT_NEAR(v.z, 1.5, kFrontoTol) << "at (" << x << ", " << y << ")";
      EXPECT_NEAR(v.x, 2.1 + (x - k320().cx) / k320().fx * v.z, 1e-4) << "at (" << x << ", " << y << ")";
    }
  }
  EXPECT_GT(checked, 40000);
}

TEST_P(RaycastPlane, RecoversSlantedPlane) {
  Scene scene;
  const Eigen::Vector3d n = Eigen::Vector3d(0.5, -0.2, -1.0).normalized();  // faces the camera, 28 deg
  const Eigen::Vector3d p0(2.0, 2.0, 1.6);
  scene.planes.push_back({n, n.dot(p0)});
  const Volume vol = integrated(scene, 3, {}, GetParam());
  const Raycast r = cast(vol, start_camera(), GetParam());
  EXPECT_GT(r.valid, 0.85 * kW * kH);
  // Normals are limited by the method, not only by rounding: integrate reads the nearest depth
  // pixel (a staircase of up to half a pixel times the slope, ~0.06 over the 2-voxel gradient
  // stencil), and where the ray grazes the plane (right side, up to 64 deg) the band behind the
  // surface is only mu cos(angle) ~ 1.4 voxels deep, so the stencil reaches unobserved voxels
  // (tsdf +1; SLAMBench ignores weights there). So: tight where the view is frontal, statistics overall.
  int checked = 0, frontal = 0, over_01 = 0;
  double sum_err = 0, max_frontal_err = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (!valid_normal(r.normal(x, y)) || !interior(x, y)) continue;
      ++checked;
      const Eigen::Vector3d v = to_eigen(r.vertex(x, y));
      ASSERT_LT(std::fabs(n.dot(v - p0)), kSlantedTol) << "at (" << x << ", " << y << ")";
      const double err = (to_eigen(r.normal(x, y)) - n).norm();
      sum_err += err;
      over_01 += err > 0.1;
      if (std::fabs(pixel_ray(k320(), x, y).normalized().dot(n)) > std::cos(50 * M_PI / 180)) {
        ++frontal;
        max_frontal_err = std::max(max_frontal_err, err);
      }
    }
  }
  EXPECT_GT(checked, 50000);
  EXPECT_GT(frontal, 20000);
  EXPECT_LT(max_frontal_err, 0.08) << "normal error where incidence < 50 deg";
  EXPECT_LT(sum_err / checked, 0.02) << "mean normal error";
  EXPECT_LT(over_01, checked / 50) << "pixels with normal error > 0.1";
}

TEST_P(RaycastPlane, EmptyVolumeGivesNoHits) {
  const Volume vol(64, kSize);
  const Raycast r = cast(vol, start_camera(), GetParam());
  EXPECT_EQ(r.valid, 0);
}

TEST_P(RaycastPlane, FarPlaneClipsTheRay) {
  const Volume vol = integrated(wall(1.5), 1, {}, GetParam());
  RaycastParams p;
  p.far_m = 1.2f;
  EXPECT_EQ(cast(vol, start_camera(), GetParam(), p).valid, 0);
}

HF_INSTANTIATE_SCHEDULES(Integrate);
HF_INSTANTIATE_SCHEDULES(RaycastPlane);

}  // namespace
}  // namespace hf::test
