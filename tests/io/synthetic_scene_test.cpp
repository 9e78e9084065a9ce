// The synthetic room's geometry: SDF values at known points, its exactness properties, the
// camera's clearance along the ICL-NUIM trajectory, and the surface samples.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/synthetic/scene_impl.hpp"
#include "io/synthetic/synthetic.hpp"
#include "io/trajectory_io.hpp"
#include "synthetic_test_util.hpp"

namespace hf::io {
namespace {

using test::kTrajectory;

TEST(SyntheticScene, HasAtLeastADozenObjects) {
  SyntheticScene scene;
  EXPECT_GE(scene.object_count(), 12u);
  EXPECT_EQ(scene.object_count(), scene.impl().objects.size());
  EXPECT_GT(scene.impl().prims.size(), scene.object_count());
}

TEST(SyntheticScene, SdfAtKnownPoints) {
  SyntheticScene scene;
  // 10 cm above an empty stretch of floor (y = 1.3 is the floor; y points down).
  EXPECT_NEAR(scene.sdf({0.0f, 1.2f, -1.5f}), 0.1f, 1e-4f);
  // 10 cm below the ceiling (y = -1.5), away from the beam.
  EXPECT_NEAR(scene.sdf({0.0f, -1.4f, -2.0f}), 0.1f, 1e-4f);
  // 20 cm from the left wall (x = -2.6) between the window and the sofa, at head height.
  EXPECT_NEAR(scene.sdf({-2.4f, -0.3f, -1.25f}), 0.2f, 1e-4f);
  // Outside the room, 0.4 m beyond the right wall: negative.
  EXPECT_NEAR(scene.sdf({3.0f, 0.0f, 0.0f}), -0.4f, 1e-4f);
  // Inside the door recess in the back wall (z = -3.0), 6 cm in front of the door leaf.
  EXPECT_NEAR(scene.sdf({1.45f, 0.0f, -3.06f}), 0.06f, 1e-4f);
  // Centre of the ball (radius 0.17 m, resting on the floor at x = 1.0, z = -1.95).
  EXPECT_NEAR(scene.sdf({1.0f, 1.3f - 0.17f, -1.95f}), -0.17f, 1e-4f);
  // Just above the centre of the dining-table top (top surface 0.75 m above the floor).
  EXPECT_NEAR(scene.sdf({1.45f, 1.3f - 0.75f - 0.05f, 0.9f}), 0.05f, 1e-4f);
}

TEST(SyntheticScene, SdfIsOneLipschitzAndBoundsTheSurfaceDistance) {
  SyntheticScene scene;
  const std::vector<Eigen::Vector3f> surface = scene.sample_surface(20000, 7);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> ux(-2.6f, 2.6f), uy(-1.5f, 1.3f), uz(-3.0f, 2.0f), du(-0.05f, 0.05f);
  int free_points = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3f p(ux(rng), uy(rng), uz(rng));
    const Eigen::Vector3f q = p + Eigen::Vector3f(du(rng), du(rng), du(rng));
    const float d = scene.sdf(p);
    ASSERT_LE(std::abs(d - scene.sdf(q)), (p - q).norm() + 1e-5f) << "at " << p.transpose();
    if (d <= 0.0f) continue;
    ++free_points;
    // A lower bound on the distance to the surface: never more than the nearest surface sample.
    float nearest = 1e9f;
    for (const Eigen::Vector3f& s : surface) nearest = std::min(nearest, (p - s).norm());
    ASSERT_LE(d, nearest + 1e-3f) << "sdf overestimates the distance at " << p.transpose();
  }
  EXPECT_GT(free_points, 200);
}

TEST(SyntheticScene, CameraKeepsHalfAMetreFromEverySurface) {
  SyntheticScene scene;
  const Trajectory traj = read_tum_trajectory(kTrajectory);
  ASSERT_EQ(traj.size(), 880u);
  float min_d = 1e9f;
  size_t min_i = 0;
  for (size_t i = 0; i < traj.size(); ++i) {
    const float d = scene.sdf(traj[i].pose.topRightCorner<3, 1>().cast<float>());
    if (d < min_d) min_d = d, min_i = i;
  }
  EXPECT_GT(min_d, 0.5f) << "frame " << min_i;
  RecordProperty("min_clearance_m", std::to_string(min_d));
}

TEST(SyntheticScene, SurfaceSamplesLieOnTheSurface) {
  SyntheticScene scene;
  const size_t n = 5000;
  const std::vector<Eigen::Vector3f> a = scene.sample_surface(n, 11);
  ASSERT_EQ(a.size(), n);
  size_t floor = 0, walls = 0;
  for (const Eigen::Vector3f& p : a) {
    ASSERT_LT(std::abs(scene.sdf(p)), 1e-3f) << p.transpose();
    if (std::abs(p.y() - 1.3f) < 1e-3f) ++floor;
    if (std::abs(std::abs(p.x()) - 2.6f) < 1e-3f || std::abs(p.z() + 3.0f) < 1e-3f || std::abs(p.z() - 2.0f) < 1e-3f) {
      ++walls;
    }
  }
  // Area-weighted: the floor (~26 m^2 of ~150 m^2 in all) and the walls get their share, and
  // the furniture the rest.
  EXPECT_GT(floor, n / 10);
  EXPECT_LT(floor, n / 3);
  EXPECT_GT(walls, n / 5);
  EXPECT_LT(floor + walls, n * 9 / 10);
  // Deterministic by seed.
  const std::vector<Eigen::Vector3f> b = scene.sample_surface(n, 11);
  const std::vector<Eigen::Vector3f> c = scene.sample_surface(n, 12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SyntheticScene, SurfaceSamplesSkipHiddenContactFaces) {
  SyntheticScene scene;
  // The sideboard's plinth (x -2.4..-1.1, z -3.0..-2.65) stands on the floor: the floor under it
  // and the plinth's own bottom face are hidden and must get no samples.
  size_t floor = 0;
  for (const Eigen::Vector3f& p : scene.sample_surface(20000, 5)) {
    if (std::abs(p.y() - 1.3f) > 1e-3f) continue;
    ++floor;
    const bool under_plinth = p.x() > -2.39f && p.x() < -1.11f && p.z() > -2.99f && p.z() < -2.66f;
    ASSERT_FALSE(under_plinth) << p.transpose();
  }
  EXPECT_GT(floor, 1000u);
}

}  // namespace
}  // namespace hf::io
