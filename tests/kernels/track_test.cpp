// track (SLAMBench trackKernel): projective association of the current frame (camera frame) with
// the model maps (world frame, seen from ref_pose through ref_K). Codes: -1 invalid input normal,
// -2 projects outside the model image, -3 model normal invalid, -4 |v_ref - T v| > dist,
// -5 dot(R n, n_ref) < normal threshold; else e = n_ref . (v_ref - T v), J = [n_ref, (T v) x n_ref].
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"

namespace hf::test {
namespace {

/// A sphere in front of a slanted plane, seen from the identity pose.
Scene sphere_and_plane() {
  Scene s;
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.3, -1.0).normalized();
  s.planes.push_back({n, n.dot(Eigen::Vector3d(0, 0, 2.5))});
  s.spheres.push_back({{0.15, -0.1, 1.8}, 0.35});
  return s;
}

Scene fronto_plane(double z) {
  Scene s;
  s.planes.push_back({{0, 0, 1}, z});
  return s;
}

/// The last row and column may be rejected as outside (SLAMBench tests (u + 0.5) > width - 1).
bool on_far_border(int x, int y, int w, int h) { return x == w - 1 || y == h - 1; }

std::map<int, int> histogram(const Image<TrackData>& t) {
  std::map<int, int> h;
  for (const TrackData& d : t.data) ++h[d.result];
  return h;
}

std::string describe(const std::map<int, int>& h) {
  std::string s;
  for (auto [code, n] : h) s += std::to_string(code) + ":" + std::to_string(n) + " ";
  return s;
}

class Track : public ScheduleTest {
 protected:
  Image<TrackData> run(const Rendered& cur, const Image<Vec3f>& ref_v, const Image<Vec3f>& ref_n, const Pose& pose,
                       const Pose& ref_pose = Pose::Identity(), const TrackParams& p = {},
                       const Intrinsics& ref_K = k320()) {
    Image<TrackData> out;
    track(out, cur.vertex, cur.normal, ref_v, ref_n, pose, ref_pose, ref_K, p, GetParam());
    EXPECT_EQ(out.width, cur.vertex.width);
    EXPECT_EQ(out.height, cur.vertex.height);
    return out;
  }
  /// Every pixel with valid input and not on the far border must have `code`.
  static void expect_all(const Image<TrackData>& t, const Rendered& cur, int code) {
    int wrong = 0, first_x = -1, first_y = -1;
    for (int y = 0; y < t.height; ++y) {
      for (int x = 0; x < t.width; ++x) {
        if (!valid_normal(cur.normal(x, y)) || on_far_border(x, y, t.width, t.height)) continue;
        if (t(x, y).result != code && wrong++ == 0) {
          first_x = x;
          first_y = y;
        }
      }
    }
    EXPECT_EQ(wrong, 0) << "expected code " << code << "; first other at (" << first_x << ", " << first_y
                        << "): " << (first_x >= 0 ? t(first_x, first_y).result : 0) << "; codes "
                        << describe(histogram(t));
  }
};

TEST_P(Track, IdenticalMapsAreExactInliers) {
  const Rendered cur = render(sphere_and_plane(), k320(), Eigen::Matrix4d::Identity(), kW, kH);
  const Image<TrackData> t = run(cur, cur.vertex, cur.normal, Pose::Identity());
  int inliers = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const TrackData& d = t(x, y);
      if (on_far_border(x, y, kW, kH)) {
        EXPECT_TRUE(d.result == 1 || d.result == -2) << d.result << " at (" << x << ", " << y << ")";
        if (d.result != 1) continue;
      } else {
        ASSERT_EQ(d.result, 1) << "at (" << x << ", " << y << ")";
      }
      ++inliers;
      ASSERT_LT(std::fabs(d.error), 1e-6f) << "at (" << x << ", " << y << ")";
      const Vec3f n = cur.normal(x, y), v = cur.vertex(x, y);
      const Vec3f vxn = cross(v, n);
      const float expected_J[6] = {n.x, n.y, n.z, vxn.x, vxn.y, vxn.z};
      for (int i = 0; i < 6; ++i) ASSERT_NEAR(d.J[i], expected_J[i], 1e-5) << "J[" << i << "] at (" << x << ", " << y << ")";
    }
  }
  EXPECT_GE(inliers, (kW - 1) * (kH - 1));
}

TEST_P(Track, InvalidInputGivesMinusOne) {
  Rendered cur = render(sphere_and_plane(), k320(), Eigen::Matrix4d::Identity(), kW, kH);
  const Rendered ref = cur;
  cur.vertex(50, 60) = {0, 0, 0};  // no depth: zero vertex and invalid normal
  cur.normal(50, 60) = {kInvalidNormal, 0, 0};
  cur.normal(200, 100) = {kInvalidNormal, 0, 0};  // the normal alone decides
  const Image<TrackData> t = run(cur, ref.vertex, ref.normal, Pose::Identity());
  EXPECT_EQ(t(50, 60).result, -1);
  EXPECT_EQ(t(200, 100).result, -1);
  EXPECT_EQ(t(51, 60).result, 1);
}

TEST_P(Track, InvalidModelNormalGivesMinusThree) {
  const Rendered cur = render(sphere_and_plane(), k320(), Eigen::Matrix4d::Identity(), kW, kH);
  const Image<Vec3f> no_normals(kW, kH, Vec3f{kInvalidNormal, 0, 0});
  expect_all(run(cur, cur.vertex, no_normals, Pose::Identity()), cur, -3);
  // Checked before distance: a far-off pose still reports -3 against invalid model normals.
  expect_all(run(cur, cur.vertex, no_normals, to_pose(translation(0, 0, 0.3))), cur, -3);
}

TEST_P(Track, TooFarGivesMinusFour) {
  const Rendered cur = render(fronto_plane(2.0), k320(), Eigen::Matrix4d::Identity(), kW, kH);
  expect_all(run(cur, cur.vertex, cur.normal, to_pose(translation(0, 0, 0.2))), cur, -4);
  // The threshold is the parameter: 0.3 m accepts the same 0.2 m offset.
  TrackParams wide;
  wide.dist_threshold_m = 0.3f;
  expect_all(run(cur, cur.vertex, cur.normal, to_pose(translation(0, 0, 0.2)), Pose::Identity(), wide), cur, 1);
}

TEST_P(Track, NormalsDisagreeGivesMinusFive) {
  const Rendered cur = render(sphere_and_plane(), k320(), Eigen::Matrix4d::Identity(), kW, kH);
  // Each model normal turned by `deg` about an axis perpendicular to it, so dot(n, n_ref) = cos(deg).
  auto rotated_normals = [&](double deg) {
    Image<Vec3f> n = cur.normal;
    for (Vec3f& v : n.data) {
      if (!valid_normal(v)) continue;
      const Eigen::Vector3d e = to_eigen(v);
      Eigen::Vector3d axis = e.cross(Eigen::Vector3d(1, 0, 0));
      if (axis.norm() < 0.1) axis = e.cross(Eigen::Vector3d(0, 1, 0));
      v = to_vec3f(Eigen::AngleAxisd(deg * M_PI / 180.0, axis.normalized()) * e);
    }
    return n;
  };
  expect_all(run(cur, cur.vertex, rotated_normals(60), Pose::Identity()), cur, -5);
  // cos 30 = 0.87 passes the default 0.8 but not a 0.9 threshold.
  expect_all(run(cur, cur.vertex, rotated_normals(30), Pose::Identity()), cur, 1);
  TrackParams strict;
  strict.normal_threshold = 0.9f;
  expect_all(run(cur, cur.vertex, rotated_normals(30), Pose::Identity(), Pose::Identity(), strict), cur, -5);
  // Distance is checked before normals: far and disagreeing reports -4.
  expect_all(run(cur, cur.vertex, rotated_normals(60), to_pose(translation(0, 0, 0.2))), cur, -4);
}

TEST_P(Track, OutsideModelImageGivesMinusTwo) {
  const Rendered cur = render(fronto_plane(2.0), k320(), Eigen::Matrix4d::Identity(), kW, kH);
  for (const Eigen::Matrix4d& m : {translation(5, 0, 0), translation(0, -4, 0), translation(-5, 3, 0)})
    expect_all(run(cur, cur.vertex, cur.normal, to_pose(m)), cur, -2);
}

TEST_P(Track, PointToPlaneErrorAndJacobian) {
  // Moving the camera 5 cm back (world z + 0.05) puts every point 5 cm behind the model plane.
  const Rendered cur = render(fronto_plane(2.0), k320(), Eigen::Matrix4d::Identity(), kW, kH);
  const Pose pose = to_pose(translation(0.01, -0.02, 0.05));
  const Image<TrackData> t = run(cur, cur.vertex, cur.normal, pose);
  int inliers = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const TrackData& d = t(x, y);
      if (d.result != 1) continue;
      ++inliers;
      ASSERT_NEAR(d.error, 0.05f, 1e-5) << "at (" << x << ", " << y << ")";  // n_ref . (v_ref - T v)
      const Vec3f tv = cur.vertex(x, y) + Vec3f{0.01f, -0.02f, 0.05f};
      const Vec3f n{0, 0, -1};
      const Vec3f tvxn = cross(tv, n);
      const float expected_J[6] = {0, 0, -1, tvxn.x, tvxn.y, tvxn.z};
      for (int i = 0; i < 6; ++i) ASSERT_NEAR(d.J[i], expected_J[i], 1e-5) << "J[" << i << "] at (" << x << ", " << y << ")";
    }
  }
  EXPECT_GT(inliers, kW * kH * 9 / 10);
}

TEST_P(Track, ModelSeenFromAnotherPose) {
  // Model maps rendered from ref_pose; the current frame from the identity with the exact pose.
  // On a plane, point-to-plane error is zero whichever model pixel a point lands on.
  Scene scene;
  const Eigen::Vector3d n = Eigen::Vector3d(-0.25, 0.15, -1.0).normalized();
  scene.planes.push_back({n, n.dot(Eigen::Vector3d(0, 0, 2.2))});
  const Eigen::Matrix4d ref_pose = translation(0.1, -0.05, 0.03) * rotation(3 * M_PI / 180, {0.2, 1, 0.1});
  Rendered ref = render(scene, k320(), ref_pose, kW, kH);
  to_world(ref.vertex, ref.normal, ref_pose);
  const Rendered cur = render(scene, k320(), Eigen::Matrix4d::Identity(), kW, kH);
  const Image<TrackData> t = run(cur, ref.vertex, ref.normal, Pose::Identity(), to_pose(ref_pose));
  const auto h = histogram(t);
  EXPECT_GT(h.count(1) ? h.at(1) : 0, kW * kH * 3 / 4) << describe(h);
  EXPECT_GT(h.count(-2) ? h.at(-2) : 0, 0) << "the ref camera's 10 cm shift must push some points outside; "
                                           << describe(h);
  for (const TrackData& d : t.data)
    if (d.result == 1) {
      ASSERT_LT(std::fabs(d.error), 1e-5f);
    }
}

TEST_P(Track, RotatedCameraComparesNormalsInWorldFrame) {
  // The current camera is turned 40 degrees: its camera-frame normals differ from the model's by
  // 40 degrees (cos 0.77 < 0.8), so only rotating them by the pose makes the overlap match.
  const Scene scene = fronto_plane(2.0);
  const Eigen::Matrix4d cam = rotation(40 * M_PI / 180, {0, 1, 0});
  const Rendered ref = render(scene, k320(), Eigen::Matrix4d::Identity(), kW, kH);
  const Rendered cur = render(scene, k320(), cam, kW, kH);
  const Image<TrackData> t = run(cur, ref.vertex, ref.normal, to_pose(cam));
  const auto h = histogram(t);
  EXPECT_EQ(h.count(-5), 0u) << describe(h);
  EXPECT_GT(h.count(1) ? h.at(1) : 0, kW * kH / 5) << describe(h);
  for (const TrackData& d : t.data) {
    if (d.result == 1) {
      ASSERT_LT(std::fabs(d.error), 1e-5f);
    }
  }
}

TEST_P(Track, CoarseLevelAgainstFullSizeModel) {
  // The pipeline tracks a 160x120 level against the 320x240 model: output has the input's size.
  const Scene scene = sphere_and_plane();
  const Rendered ref = render(scene, k320(), Eigen::Matrix4d::Identity(), kW, kH);
  const Rendered cur = render(scene, k320().level(1), Eigen::Matrix4d::Identity(), kW / 2, kH / 2);
  const Image<TrackData> t = run(cur, ref.vertex, ref.normal, Pose::Identity(), Pose::Identity(), {}, k320());
  ASSERT_EQ(t.width, kW / 2);
  ASSERT_EQ(t.height, kH / 2);
  // Level-1 pixel (x, y) lies on the ray of level-0 pixel (2x, 2y): every association is exact.
  expect_all(t, cur, 1);
  for (const TrackData& d : t.data)
    if (d.result == 1) {
      ASSERT_LT(std::fabs(d.error), 1e-5f);
    }
}

HF_INSTANTIATE_SCHEDULES(Track);

}  // namespace
}  // namespace hf::test
