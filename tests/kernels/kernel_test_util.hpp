#pragma once
// Shared pieces of the kernel tests: the schedules every TEST_P runs over, and analytic scenes
// (planes and spheres ray-cast in double precision) that give exact depth, vertex and normal maps.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "hlsfusion/kernels.hpp"
#include "hlsfusion/types.hpp"

namespace hf {
/// gtest prints a schedule parameter by name (found by ADL).
inline void PrintTo(Schedule s, std::ostream* os) { *os << schedule_name(s); }
}  // namespace hf

namespace hf::test {

/// Whether a float expression rounds the same in every schedule: true where the compiler cannot
/// contract a * b + c into an FMA (x86-64 without -mfma, as this project builds), so that two
/// loops evaluating ref's expressions give the same bits; elsewhere a contraction placed
/// differently may move a last bit.
#if defined(__x86_64__) && !defined(__FMA__)
constexpr bool kFloatExprsRoundAlike = true;
#else
constexpr bool kFloatExprsRoundAlike = false;
#endif

/// The schedules the analytic tests run on: every schedule, the hw one C-simulated.
inline std::vector<Schedule> tested_schedules() { return {Schedule::ref, Schedule::fast, Schedule::hw}; }

/// An analytic test's tolerance: `float_tol` for ref and fast, `hw_tol` for the C-simulated
/// fixed-point designs, whose quantisation steps src/hw/hw_types.hpp documents (each test says
/// which step its hw tolerance comes from).
inline double tol(Schedule s, double float_tol, double hw_tol) { return s == Schedule::hw ? hw_tol : float_tol; }

inline std::string schedule_param_name(const ::testing::TestParamInfo<Schedule>& info) {
  return schedule_name(info.param);
}

/// Fixture base for tests parameterised over the schedule.
class ScheduleTest : public ::testing::TestWithParam<Schedule> {};

#define HF_INSTANTIATE_SCHEDULES(Fixture)                                                            \
  INSTANTIATE_TEST_SUITE_P(Schedules, Fixture, ::testing::ValuesIn(::hf::test::tested_schedules()), \
                           ::hf::test::schedule_param_name)

/// The compute-size camera of the thesis configuration (640x480, ratio 2).
constexpr int kW = 320;
constexpr int kH = 240;
inline Intrinsics k320() { return {240.0f, 240.0f, 159.5f, 119.5f}; }

/// Camera-frame ray through pixel (x, y) with z = 1, so a hit at parameter t has depth t.
inline Eigen::Vector3d pixel_ray(const Intrinsics& K, double x, double y) {
  return {(x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.0};
}

inline Vec3f to_vec3f(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
inline Eigen::Vector3d to_eigen(const Vec3f& v) { return {v.x, v.y, v.z}; }

/// A scene of planes (n . p = d, n unit) and spheres, in world coordinates.
struct Scene {
  struct Plane {
    Eigen::Vector3d n;
    double d;
  };
  struct Sphere {
    Eigen::Vector3d c;
    double r;
  };
  std::vector<Plane> planes;
  std::vector<Sphere> spheres;

  /// Nearest hit along o + t*dir (t > 0): returns t (infinity on a miss) and the world normal.
  double intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, Eigen::Vector3d& normal) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Plane& p : planes) {
      const double den = p.n.dot(dir);
      if (std::fabs(den) < 1e-12) continue;
      const double t = (p.d - p.n.dot(o)) / den;
      if (t > 1e-9 && t < best) {
        best = t;
        normal = p.n;
      }
    }
    for (const Sphere& s : spheres) {
      const Eigen::Vector3d oc = o - s.c;
      const double a = dir.squaredNorm(), b = 2 * oc.dot(dir), c = oc.squaredNorm() - s.r * s.r;
      const double disc = b * b - 4 * a * c;
      if (disc < 0) continue;
      for (double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)}) {
        if (t > 1e-9 && t < best) {
          best = t;
          normal = (o + t * dir - s.c).normalized();
          break;
        }
      }
    }
    return best;
  }
};

/// Exact rendering of a scene from a camera-to-world pose: depth (metres, 0 on a miss or beyond
/// max_depth), camera-frame vertices d * K^-1 (x, y, 1), and camera-frame unit normals facing the
/// camera (invalid where there is no depth).
struct Rendered {
  Image<float> depth;
  Image<Vec3f> vertex;
  Image<Vec3f> normal;
};

inline Rendered render(const Scene& scene, const Intrinsics& K, const Eigen::Matrix4d& cam_to_world, int w, int h,
                       double max_depth = 10.0) {
  Rendered r{Image<float>(w, h, 0.0f), Image<Vec3f>(w, h, Vec3f{0, 0, 0}),
             Image<Vec3f>(w, h, Vec3f{kInvalidNormal, 0, 0})};
  const Eigen::Matrix3d R = cam_to_world.block<3, 3>(0, 0);
  const Eigen::Vector3d o = cam_to_world.block<3, 1>(0, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d ray = pixel_ray(K, x, y);
      Eigen::Vector3d n_world;
      const double t = scene.intersect(o, R * ray, n_world);
      if (!(t <= max_depth)) continue;
      Eigen::Vector3d n = R.transpose() * n_world;
      if (n.dot(ray) > 0) n = -n;
      r.depth(x, y) = static_cast<float>(t);
      r.vertex(x, y) = to_vec3f(t * ray);
      r.normal(x, y) = to_vec3f(n);
    }
  }
  return r;
}

/// Maps a camera-frame vertex/normal image to world coordinates (as raycast's model maps are).
inline void to_world(Image<Vec3f>& vertex, Image<Vec3f>& normal, const Eigen::Matrix4d& cam_to_world) {
  const Eigen::Matrix3d R = cam_to_world.block<3, 3>(0, 0);
  const Eigen::Vector3d t = cam_to_world.block<3, 1>(0, 3);
  for (size_t i = 0; i < vertex.size(); ++i) {
    if (!valid_normal(normal.data[i])) continue;
    vertex.data[i] = to_vec3f(R * to_eigen(vertex.data[i]) + t);
    normal.data[i] = to_vec3f(R * to_eigen(normal.data[i]));
  }
}

inline Eigen::Matrix4d translation(double x, double y, double z) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 3) = Eigen::Vector3d(x, y, z);
  return m;
}

inline Eigen::Matrix4d rotation(double angle_rad, const Eigen::Vector3d& axis) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  return m;
}

inline Pose to_pose(const Eigen::Matrix4d& m) { return m.cast<float>(); }


}  // namespace hf::test
