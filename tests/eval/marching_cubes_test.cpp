// Marching cubes on TSDFs with known surfaces: geometry, normals, winding, watertightness.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "eval/mesh.hpp"

namespace hf::eval {
namespace {

/// Volume whose voxels hold clamp(sdf(centre) / mu, -1, 1), all observed (weight 1).
Volume sdf_volume(int n, float size_m, float mu_m, const std::function<double(const Eigen::Vector3d&)>& sdf) {
  Volume vol(n, size_m);
  const double vs = vol.voxel_size_m();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double d = sdf(Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5) * vs);
        vol.at(x, y, z) = {Voxel::pack(static_cast<float>(std::clamp(d / mu_m, -1.0, 1.0))), 1};
      }
  return vol;
}

Eigen::Vector3f face_normal(const Mesh& m, const std::array<uint32_t, 3>& t) {
  return (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
}

/// A closed, consistently oriented 2-manifold has every directed edge exactly once and its
/// reverse exactly once (so each undirected edge is shared by exactly two triangles).
void expect_watertight(const Mesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(t[k], m.vertices.size());
      ++directed[{t[k], t[(k + 1) % 3]}];
    }
    ASSERT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) << "triangle repeats a vertex";
  }
  size_t bad = 0;
  for (const auto& [e, count] : directed) {
    auto rev = directed.find({e.second, e.first});
    if (count != 1 || rev == directed.end() || rev->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0u) << "of " << directed.size() << " directed edges";
}

double area(const Mesh& m) {
  double a = 0;
  for (const auto& t : m.triangles) a += 0.5 * face_normal(m, t).cast<double>().norm();
  return a;
}

/// Signed enclosed volume (divergence theorem): positive when triangles face outwards.
double enclosed_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v +=
        m.vertices[t[0]].cast<double>().dot(m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) / 6;
  return v;
}

TEST(MarchingCubes, ObliquePlaneLiesOnThePlaneWithItsNormal) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
  const Eigen::Vector3d p0(0.52, 0.47, 0.5);
  const Volume vol = sdf_volume(48, 1.0f, 0.1f, [&](const Eigen::Vector3d& p) { return n.dot(p - p0); });
  const Mesh m = marching_cubes(vol);
  ASSERT_GT(m.triangles.size(), 1000u);
  ASSERT_EQ(m.normals.size(), m.vertices.size());
  double worst_dist = 0, worst_dot = 1;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    worst_dist = std::max(worst_dist, std::abs(n.dot(m.vertices[i].cast<double>() - p0)));
    worst_dot = std::min(worst_dot, m.normals[i].cast<double>().dot(n));
  }
  EXPECT_LT(worst_dist, 1e-4);
  EXPECT_GT(worst_dot, 1 - 1e-5);
  // Counter-clockwise seen from free space: every face normal points along +n (increasing tsdf).
  size_t wrong = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3f f = face_normal(m, t);
    if (f.norm() > 1e-9f && f.cast<double>().dot(n) <= 0) ++wrong;
  }
  EXPECT_EQ(wrong, 0u);
  // The plane crosses the whole cube, so its area is that of the polygon it cuts from the box of
  // voxel centres; at least check it is not patchy.
  EXPECT_GT(area(m), 0.8);
}

TEST(MarchingCubes, SphereIsAClosedOutwardFacingManifold) {
  const double r = 0.3;
  const Eigen::Vector3d c(0.503, 0.497, 0.511);
  const Volume vol = sdf_volume(64, 1.0f, 0.08f, [&](const Eigen::Vector3d& p) { return (p - c).norm() - r; });
  const Mesh m = marching_cubes(vol);
  ASSERT_GT(m.triangles.size(), 1000u);
  const double vs = vol.voxel_size_m();

  double worst_r = 0, worst_normal = 1;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d d = m.vertices[i].cast<double>() - c;
    worst_r = std::max(worst_r, std::abs(d.norm() - r));
    worst_normal = std::min(worst_normal, m.normals[i].cast<double>().dot(d.normalized()));
    EXPECT_NEAR(m.normals[i].norm(), 1.0f, 1e-5f);
  }
  EXPECT_LT(worst_r, 0.3 * vs);
  EXPECT_GT(worst_normal, 0.99);
  expect_watertight(m);
  EXPECT_NEAR(area(m), 4 * M_PI * r * r, 0.03 * 4 * M_PI * r * r);
  EXPECT_NEAR(enclosed_volume(m), 4.0 / 3 * M_PI * r * r * r, 0.03 * 4.0 / 3 * M_PI * r * r * r);
  // Genus 0: V - E + F = 2.
  const long long V = static_cast<long long>(m.vertices.size()), F = static_cast<long long>(m.triangles.size());
  EXPECT_EQ(V - 3 * F / 2 + F, 2);
  // Shared vertices: no two vertices at the same position.
  std::set<std::array<float, 3>> unique;
  for (const auto& v : m.vertices) unique.insert({v.x(), v.y(), v.z()});
  EXPECT_EQ(unique.size(), m.vertices.size());
}

TEST(MarchingCubes, RandomFieldExercisesEveryCaseWithoutCracks) {
  // Random signs inside, +1 on the border so the surface closes inside the grid: every one of the
  // 256 cube configurations occurs, and any table row that left a crack would break the check.
  const int n = 26;
  Volume vol(n, 1.0f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> mag(0.05f, 1.0f);
  std::bernoulli_distribution neg(0.5);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const bool border = x == 0 || y == 0 || z == 0 || x == n - 1 || y == n - 1 || z == n - 1;
        const float v = border ? 1.0f : (neg(rng) ? -mag(rng) : mag(rng));
        vol.at(x, y, z) = {Voxel::pack(v), 5};
      }
  std::set<int> cases;
  for (int z = 0; z + 1 < n; ++z)
    for (int y = 0; y + 1 < n; ++y)
      for (int x = 0; x + 1 < n; ++x) {
        int c = 0;
        const int off[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
        for (int k = 0; k < 8; ++k) c |= (vol.at(x + off[k][0], y + off[k][1], z + off[k][2]).tsdf < 0) << k;
        cases.insert(c);
      }
  ASSERT_EQ(cases.size(), 256u);
  const Mesh m = marching_cubes(vol);
  ASSERT_GT(m.triangles.size(), 10000u);
  expect_watertight(m);
  EXPECT_GT(enclosed_volume(m), 0);
}

TEST(MarchingCubes, UnobservedVoxelsGiveNoSurface) {
  Volume vol(32, 1.0f);
  for (auto& v : vol.voxels) v.tsdf = Voxel::pack(-0.5f);  // a sign change would be everywhere...
  vol.at(5, 5, 5).tsdf = Voxel::pack(0.5f);
  EXPECT_TRUE(marching_cubes(vol).triangles.empty());  // ...but weight 0 everywhere
  EXPECT_TRUE(marching_cubes(Volume{}).vertices.empty());

  // Only the half x < 0.5 m observed: the sphere's mesh stops there.
  const Eigen::Vector3d c(0.5, 0.5, 0.5);
  Volume half = sdf_volume(32, 1.0f, 0.1f, [&](const Eigen::Vector3d& p) { return (p - c).norm() - 0.3; });
  for (int z = 0; z < 32; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 16; x < 32; ++x) half.at(x, y, z).weight = 0;
  const Mesh m = marching_cubes(half);
  ASSERT_FALSE(m.vertices.empty());
  for (const auto& v : m.vertices) EXPECT_LE(v.x(), 15.5f / 32 + 1e-6f);
}

TEST(MarchingCubes, RejectsAnInconsistentVolume) {
  Volume vol(8, 1.0f);
  vol.voxels.pop_back();
  EXPECT_THROW(marching_cubes(vol), InputError);
}

TEST(MarchingCubes, OutputDoesNotDependOnTheThreadCount) {
  const Eigen::Vector3d c(0.41, 0.55, 0.5);
  const Volume vol = sdf_volume(40, 1.0f, 0.1f, [&](const Eigen::Vector3d& p) {
    return std::min((p - c).norm() - 0.25, p.y() - 0.2);  // sphere resting in a floor
  });
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const Mesh a = marching_cubes(vol);
  omp_set_num_threads(3);
  const Mesh b = marching_cubes(vol);
  omp_set_num_threads(saved);
  ASSERT_FALSE(a.triangles.empty());
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(MarchingCubes, TransformedMovesVerticesAndRotatesNormals) {
  const Eigen::Vector3d c(0.5, 0.5, 0.5);
  const Mesh m =
      marching_cubes(sdf_volume(24, 1.0f, 0.1f, [&](const Eigen::Vector3d& p) { return (p - c).norm() - 0.3; }));
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.topRightCorner<3, 1>() = Eigen::Vector3d(1, -2, 3);
  const Mesh t = transformed(m, T);
  ASSERT_EQ(t.vertices.size(), m.vertices.size());
  EXPECT_EQ(t.triangles, m.triangles);
  const Eigen::Vector3f tc = (T.topLeftCorner<3, 3>() * c + T.topRightCorner<3, 1>()).cast<float>();
  for (size_t i = 0; i < t.vertices.size(); ++i) {
    EXPECT_NEAR((t.vertices[i] - tc).norm(), (m.vertices[i] - c.cast<float>()).norm(), 1e-5f);
    EXPECT_GT(t.normals[i].dot((t.vertices[i] - tc).normalized()), 0.99f);
  }
}

TEST(MarchingCubes, RoomSizedVolumeHasTheRoomsArea) {
  // 256^3 voxels over 8 m: the inside of a 6 x 3 x 7 m room with a box floating in it.
  const Eigen::Vector3d lo(1.0, 2.5, 0.5), hi(7.0, 5.5, 7.5);
  const Eigen::Vector3d box_c(4.0, 4.5, 4.0), box_h(0.8, 0.5, 0.4);
  const Volume vol = sdf_volume(256, 8.0f, 0.1f, [&](const Eigen::Vector3d& p) {
    const double room = std::min((p - lo).minCoeff(), (hi - p).minCoeff());
    const Eigen::Vector3d q = (p - box_c).cwiseAbs() - box_h;
    const double box = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    return std::min(room, box);
  });
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto t0 = std::chrono::steady_clock::now();
  const Mesh m = marching_cubes(vol);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  omp_set_num_threads(saved);
  RecordProperty("seconds_one_thread", std::to_string(s));
  std::printf("marching_cubes 256^3 room: %zu vertices, %zu triangles, %.3f s on one thread\n", m.vertices.size(),
              m.triangles.size(), s);
  const double walls = 2 * (6 * 3 + 6 * 7 + 3 * 7);
  EXPECT_NEAR(area(m), walls + 2 * (1.6 * 1.0 + 1.6 * 0.8 + 1.0 * 0.8), 0.01 * walls);
  // Speed is a benchmark's job (machines here are shared and noisy); the time is only recorded.
}

}  // namespace
}  // namespace hf::eval
