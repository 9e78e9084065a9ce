// depth2vertex: v = d * K^-1 (x, y, 1) with pixel centres at integer coordinates; d = 0 -> v = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"
#include "support/compare.hpp"

namespace hf::test {
namespace {

class Depth2Vertex : public ScheduleTest {};

TEST_P(Depth2Vertex, FrontoParallelPlane) {
  const Intrinsics K = k320();
  Image<Vec3f> out;
  depth2vertex(out, Image<float>(kW, kH, 2.0f), K, GetParam());
  Image<Vec3f> expected(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) expected(x, y) = {(x - K.cx) / K.fx * 2.0f, (y - K.cy) / K.fy * 2.0f, 2.0f};
  // hw: coord_t's 2^-16 (1.5e-5) output step, rounded, plus the ray's rounding.
  const double t = tol(GetParam(), 1e-6, 1.6e-5);
  EXPECT_TRUE(images_near(out, expected, tol(GetParam(), 1e-5, 1.6e-5)));
  // Spot values pin the convention (integer pixel centres, y down).
  EXPECT_NEAR(out(0, 0).x, -159.5f / 240.0f * 2.0f, t);
  EXPECT_NEAR(out(0, 0).y, -119.5f / 240.0f * 2.0f, t);
  EXPECT_NEAR(out(319, 239).x, 159.5f / 240.0f * 2.0f, t);
}

TEST_P(Depth2Vertex, SlantedPlanePointsLieOnPlane) {
  const Intrinsics K = k320();
  Scene scene;
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, -1.0).normalized();
  scene.planes.push_back({n, n.dot(Eigen::Vector3d(0.1, 0.05, 2.0))});
  const Rendered r = render(scene, K, Eigen::Matrix4d::Identity(), kW, kH);
  Image<Vec3f> out;
  depth2vertex(out, r.depth, K, GetParam());
  ASSERT_EQ(out.width, kW);
  ASSERT_EQ(out.height, kH);
  int checked = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (r.depth(x, y) == 0) continue;
      // hw: coord_t's 2^-16 step in each coordinate
      ASSERT_NEAR(n.dot(to_eigen(out(x, y))), scene.planes[0].d, tol(GetParam(), 1e-5, 3e-5))
          << "at (" << x << ", " << y << ")";
      if (GetParam() == Schedule::hw) ASSERT_NEAR(out(x, y).z, r.depth(x, y), 7.7e-6);  // half a step
      else ASSERT_FLOAT_EQ(out(x, y).z, r.depth(x, y));
      ++checked;
    }
  }
  EXPECT_GT(checked, kW * kH * 9 / 10);
}

TEST_P(Depth2Vertex, ZeroDepthGivesZeroVertex) {
  Image<float> depth(8, 6, 1.0f);
  depth(3, 2) = 0.0f;
  depth(0, 0) = 0.0f;
  Image<Vec3f> out;
  depth2vertex(out, depth, Intrinsics{5, 5, 3.5f, 2.5f}, GetParam());
  for (auto [x, y] : {std::pair{3, 2}, std::pair{0, 0}}) {
    EXPECT_EQ(out(x, y).x, 0.0f);
    EXPECT_EQ(out(x, y).y, 0.0f);
    EXPECT_EQ(out(x, y).z, 0.0f);
  }
  EXPECT_EQ(out(4, 2).z, 1.0f);
}

TEST_P(Depth2Vertex, PyramidLevelIntrinsics) {
  const Intrinsics K = k320();
  for (int l = 0; l < 3; ++l) {
    SCOPED_TRACE("level " + std::to_string(l));
    const Intrinsics Kl = K.level(l);
    const float f = static_cast<float>(1 << l);
    EXPECT_FLOAT_EQ(Kl.fx, K.fx / f);
    EXPECT_FLOAT_EQ(Kl.fy, K.fy / f);
    EXPECT_FLOAT_EQ(Kl.cx, K.cx / f);
    EXPECT_FLOAT_EQ(Kl.cy, K.cy / f);
    const int w = kW >> l, h = kH >> l;
    Image<Vec3f> out;
    depth2vertex(out, Image<float>(w, h, 1.5f), Kl, GetParam());
    ASSERT_EQ(out.width, w);
    ASSERT_EQ(out.height, h);
    for (auto [x, y] : {std::pair{0, 0}, std::pair{w - 1, h / 2}, std::pair{w / 3, h - 1}}) {
      EXPECT_NEAR(out(x, y).x, (x - K.cx / f) / (K.fx / f) * 1.5f, 1e-5);
      EXPECT_NEAR(out(x, y).y, (y - K.cy / f) / (K.fy / f) * 1.5f, 1e-5);
      EXPECT_NEAR(out(x, y).z, 1.5f, 1e-6);
    }
  }
}

TEST_P(Depth2Vertex, AnisotropicIntrinsics) {
  const Intrinsics K{500.0f, 250.0f, 10.0f, 3.0f};
  Image<float> depth(20, 8, 0.0f);
  depth(17, 6) = 3.0f;
  Image<Vec3f> out;
  depth2vertex(out, depth, K, GetParam());
  const double t = tol(GetParam(), 1e-6, 1.6e-5);  // hw: coord_t's step
  EXPECT_NEAR(out(17, 6).x, (17 - 10.0f) / 500.0f * 3.0f, t);
  EXPECT_NEAR(out(17, 6).y, (6 - 3.0f) / 250.0f * 3.0f, t);
  EXPECT_NEAR(out(17, 6).z, 3.0f, 1e-6);
}

HF_INSTANTIATE_SCHEDULES(Depth2Vertex);

}  // namespace
}  // namespace hf::test
