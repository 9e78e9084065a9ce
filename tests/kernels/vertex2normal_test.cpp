// vertex2normal: n = normalize(cross(v(x, y+1) - v(x, y-1), v(x+1, y) - v(x-1, y))), neighbours
// clamped at the border, any of the four neighbours with z = 0 -> invalid (x = kInvalidNormal).
// With y pointing down the normal of a surface faces the camera: a plane z = c gives (0, 0, -1).
#include <gtest/gtest.h>

#include <cmath>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"
#include "support/compare.hpp"

namespace hf::test {
namespace {

Image<Vec3f> plane_vertices(const Eigen::Vector3d& n, const Eigen::Vector3d& point, int w, int h) {
  Scene scene;
  scene.planes.push_back({n.normalized(), n.normalized().dot(point)});
  return render(scene, k320(), Eigen::Matrix4d::Identity(), w, h).vertex;
}

class Vertex2Normal : public ScheduleTest {};

TEST_P(Vertex2Normal, FrontoParallelPlaneFacesCamera) {
  const Image<Vec3f> v = plane_vertices({0, 0, 1}, {0, 0, 2}, kW, kH);
  Image<Vec3f> out;
  vertex2normal(out, v, GetParam());
  EXPECT_TRUE(images_near(out, Image<Vec3f>(kW, kH, Vec3f{0, 0, -1}), 1e-5));
}

TEST_P(Vertex2Normal, SlantedPlaneGivesPlaneNormal) {
  const Eigen::Vector3d n_plane = Eigen::Vector3d(0.4, -0.3, -1.0).normalized();  // faces the camera
  const Image<Vec3f> v = plane_vertices(n_plane, {0.2, -0.1, 1.8}, kW, kH);
  Image<Vec3f> out;
  vertex2normal(out, v, GetParam());
  // Every pixel, the clamped border included: one-sided differences on a plane are still exact.
  EXPECT_TRUE(images_near(out, Image<Vec3f>(kW, kH, to_vec3f(n_plane)), 1e-4));
  // Orientation: towards the camera, i.e. against the viewing ray.
  EXPECT_LT(dot(out(100, 100), v(100, 100)), 0.0f);
}

TEST_P(Vertex2Normal, SphereNormalsAreRadial) {
  Scene scene;
  const Eigen::Vector3d c(0.1, 0.0, 2.0);
  scene.spheres.push_back({c, 0.6});
  const Rendered r = render(scene, k320(), Eigen::Matrix4d::Identity(), kW, kH);
  Image<Vec3f> out;
  vertex2normal(out, r.vertex, GetParam());
  // Central differences on a curved surface are second-order accurate: check well inside the
  // silhouette (the sphere's centre projects to (171.5, 119.5), its radius to ~75 px).
  int checked = 0;
  for (int y = 80; y < 160; y += 7) {
    for (int x = 125; x < 220; x += 7) {
      const Eigen::Vector3d p = to_eigen(r.vertex(x, y));
      if ((p - c).norm() > 0.601 || std::hypot(x - 171.5, y - 119.5) > 50) continue;
      ASSERT_TRUE(valid_normal(out(x, y))) << "at (" << x << ", " << y << ")";
      EXPECT_LT((to_eigen(out(x, y)) - (p - c).normalized()).norm(), 3e-3) << "at (" << x << ", " << y << ")";
      ++checked;
    }
  }
  EXPECT_GT(checked, 80);
}

TEST_P(Vertex2Normal, ZeroNeighbourInvalidates) {
  Image<Vec3f> v = plane_vertices({0, 0, 1}, {0, 0, 2}, 16, 12);
  v(6, 5) = {0, 0, 0};
  Image<Vec3f> out;
  vertex2normal(out, v, GetParam());
  for (auto [x, y] : {std::pair{5, 5}, std::pair{7, 5}, std::pair{6, 4}, std::pair{6, 6}})
    EXPECT_EQ(out(x, y).x, kInvalidNormal) << "4-neighbour (" << x << ", " << y << ") of the hole";
  // Diagonal and distance-2 pixels do not use the hole (cross stencil).
  for (auto [x, y] : {std::pair{7, 6}, std::pair{5, 4}, std::pair{8, 5}, std::pair{6, 7}}) {
    ASSERT_TRUE(valid_normal(out(x, y))) << "at (" << x << ", " << y << ")";
    EXPECT_NEAR(out(x, y).z, -1.0f, 1e-5) << "at (" << x << ", " << y << ")";
  }
}

TEST_P(Vertex2Normal, BorderUsesClampedNeighbours) {
  // A curved, tilted surface: border pixels have one-sided differences and must stay finite/unit.
  Scene scene;
  scene.spheres.push_back({{0.0, 0.0, 3.0}, 2.5});
  const Rendered r = render(scene, Intrinsics{40, 40, 19.5f, 14.5f}, Eigen::Matrix4d::Identity(), 40, 30);
  Image<Vec3f> out;
  vertex2normal(out, r.vertex, GetParam());
  ASSERT_EQ(out.width, 40);
  ASSERT_EQ(out.height, 30);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) {
      if (x != 0 && y != 0 && x != 39 && y != 29) continue;
      const Vec3f n = out(x, y);
      ASSERT_TRUE(valid_normal(n)) << "at (" << x << ", " << y << ")";
      ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
      EXPECT_NEAR(std::sqrt(dot(n, n)), 1.0f, 1e-5);
      EXPECT_LT(n.z, -0.9f);
    }
  }
  // A border pixel of a slanted plane: the clamped (one-sided) difference is exact on a plane.
  const Eigen::Vector3d n_plane = Eigen::Vector3d(0.5, 0.2, -1.0).normalized();
  vertex2normal(out, plane_vertices(n_plane, {0, 0, 2}, 40, 30), GetParam());
  EXPECT_LT((to_eigen(out(0, 0)) - n_plane).norm(), 1e-4);
  EXPECT_LT((to_eigen(out(39, 29)) - n_plane).norm(), 1e-4);
}

TEST_P(Vertex2Normal, OutputHasInputSize) {
  Image<Vec3f> out(3, 3);
  vertex2normal(out, plane_vertices({0, 0, 1}, {0, 0, 1}, 17, 9), GetParam());
  EXPECT_EQ(out.width, 17);
  EXPECT_EQ(out.height, 9);
}

HF_INSTANTIATE_SCHEDULES(Vertex2Normal);

}  // namespace
}  // namespace hf::test
