// Reconstruction error against an analytic sphere.
#include "eval/reconstruction_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hf::eval {
namespace {

/// n points spread evenly over a sphere (Fibonacci lattice).
std::vector<Eigen::Vector3f> sphere_points(size_t n, const Eigen::Vector3f& c, float r) {
  std::vector<Eigen::Vector3f> pts;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (size_t i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, rho = std::sqrt(1 - z * z), phi = golden * i;
    pts.push_back(c + r * Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z).cast<float>());
  }
  return pts;
}

struct SphereCase {
  Eigen::Vector3f c{1.2f, -0.4f, 2.0f};
  float r = 0.5f;
  std::function<float(const Eigen::Vector3f&)> sdf = [this](const Eigen::Vector3f& p) { return (p - c).norm() - r; };
  std::vector<Eigen::Vector3f> samples = sphere_points(20000, c, r);
  Mesh mesh_on_sphere(size_t n) const {
    Mesh m;
    m.vertices = sphere_points(n, c, r);
    m.normals.assign(n, Eigen::Vector3f::UnitZ());
    return m;
  }
};

TEST(ReconstructionError, ExactSurfaceIsAccurateAndComplete) {
  const SphereCase s;
  const ReconstructionError e = reconstruction_error(s.mesh_on_sphere(50000), s.sdf, s.samples, 0.02);
  EXPECT_EQ(e.vertices, 50000u);
  EXPECT_LT(e.mean_abs_sdf_m, 1e-6);
  EXPECT_LT(e.p95_abs_sdf_m, 1e-6);
  EXPECT_DOUBLE_EQ(e.completeness, 1.0);
  EXPECT_DOUBLE_EQ(e.threshold_m, 0.02);
}

TEST(ReconstructionError, ShiftedSurfaceHasTheShiftAsError) {
  const SphereCase s;
  Mesh m = s.mesh_on_sphere(50000);
  for (auto& v : m.vertices) v += Eigen::Vector3f(0.01f, 0, 0);
  const ReconstructionError e = reconstruction_error(m, s.sdf, s.samples, 0.05);
  // |sdf| of a sphere shifted by d along x at the point in direction u is ~ d |u_x|: mean d/2,
  // 95th percentile 0.95 d.
  EXPECT_NEAR(e.mean_abs_sdf_m, 0.005, 2e-4);
  EXPECT_NEAR(e.p95_abs_sdf_m, 0.0095, 3e-4);
  EXPECT_DOUBLE_EQ(e.completeness, 1.0);
  // With a threshold below the shift, samples near the x poles are farther than it from any vertex.
  EXPECT_LT(reconstruction_error(m, s.sdf, s.samples, 0.006).completeness, 0.95);
}

TEST(ReconstructionError, HalfASphereIsHalfComplete) {
  const SphereCase s;
  Mesh m = s.mesh_on_sphere(50000);
  Mesh half;
  for (size_t i = 0; i < m.vertices.size(); ++i)
    if (m.vertices[i].z() > s.c.z()) {
      half.vertices.push_back(m.vertices[i]);
      half.normals.push_back(m.normals[i]);
    }
  const ReconstructionError e = reconstruction_error(half, s.sdf, s.samples, 0.01);
  // Samples within 1 cm of the cut also count: a band of relative width 0.01 / (2 r) = 1 %.
  EXPECT_NEAR(e.completeness, 0.5 + 0.01, 0.01);
  EXPECT_LT(e.mean_abs_sdf_m, 1e-6);
}

TEST(ReconstructionError, EmptyMeshGivesZerosNotNan) {
  const SphereCase s;
  const ReconstructionError e = reconstruction_error(Mesh{}, s.sdf, s.samples, 0.05);
  EXPECT_EQ(e.vertices, 0u);
  EXPECT_EQ(e.mean_abs_sdf_m, 0);
  EXPECT_EQ(e.p95_abs_sdf_m, 0);
  EXPECT_EQ(e.completeness, 0);
  // No samples: completeness is reported as 0 rather than 0/0.
  EXPECT_EQ(reconstruction_error(s.mesh_on_sphere(100), s.sdf, {}, 0.05).completeness, 0);
}

TEST(ReconstructionError, RejectsBadInput) {
  const SphereCase s;
  const Mesh m = s.mesh_on_sphere(100);
  EXPECT_THROW(reconstruction_error(m, s.sdf, s.samples, 0), InputError);
  EXPECT_THROW(reconstruction_error(m, s.sdf, s.samples, NAN), InputError);
  EXPECT_THROW(reconstruction_error(
                   m, [](const Eigen::Vector3f&) { return NAN; }, s.samples, 0.05),
               InputError);
  std::vector<Eigen::Vector3f> bad = s.samples;
  bad[3].x() = INFINITY;
  EXPECT_THROW(reconstruction_error(m, s.sdf, bad, 0.05), InputError);
}

TEST(ReconstructionError, MillionVerticesAgainstManySamples) {
  const SphereCase s;
  const Mesh m = s.mesh_on_sphere(1000000);
  const std::vector<Eigen::Vector3f> samples = sphere_points(100000, s.c, s.r);
  const ReconstructionError e = reconstruction_error(m, s.sdf, samples, 0.05);
  EXPECT_DOUBLE_EQ(e.completeness, 1.0);
  EXPECT_EQ(e.vertices, 1000000u);
}

}  // namespace
}  // namespace hf::eval
