// update_pose: solve J^T J xi = J^T e (pseudo-inverse: singular values below max / 1e6 dropped),
// pose = exp(xi) * pose with xi = (translation, rotation) and exp the SE3 exponential; returns
// |xi| < icp_threshold. Plus the ICP loop track -> reduce -> update_pose recovering a known motion.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"

namespace hf::test {
namespace {

/// Packs a 6x6 system into the reduce layout (upper triangle row-major at [7..27]).
ReduceSums pack(const Eigen::Matrix<double, 6, 6>& JtJ, const Eigen::Matrix<double, 6, 1>& Jte, double inliers = 1000) {
  ReduceSums s;
  for (int i = 0; i < 6; ++i) s.v[1 + i] = Jte(i);
  int k = 7;
  for (int r = 0; r < 6; ++r)
    for (int c = r; c < 6; ++c) s.v[k++] = JtJ(r, c);
  s.v[28] = inliers;
  return s;
}

/// SE3 exponential of xi = (v, w): R = exp([w]x), t = V v (Sophus / TooN SE3::exp).
Eigen::Matrix4d se3_exp(const Eigen::Matrix<double, 6, 1>& xi) {
  const Eigen::Vector3d v = xi.head<3>(), w = xi.tail<3>();
  const double th = w.norm();
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity(), V = Eigen::Matrix3d::Identity();
  if (th > 1e-12) {
    R = Eigen::AngleAxisd(th, w / th).toRotationMatrix();
    V += (1 - std::cos(th)) / (th * th) * W + (th - std::sin(th)) / (th * th * th) * W * W;
  }
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = R;
  m.block<3, 1>(0, 3) = V * v;
  return m;
}

Eigen::Matrix4d start_pose() { return translation(1.0, 2.0, 0.5) * rotation(0.35, {0.3, -1.0, 0.2}); }

void expect_pose_near(const Pose& got, const Eigen::Matrix4d& expected, double tol) {
  ASSERT_TRUE(got.allFinite()) << got;
  EXPECT_LT((got.cast<double>() - expected).cwiseAbs().maxCoeff(), tol) << "got\n" << got << "\nexpected\n" << expected;
}

class UpdatePose : public ScheduleTest {};

TEST_P(UpdatePose, PureTranslationStep) {
  Eigen::Matrix<double, 6, 1> b;
  b << 0.01, -0.02, 0.03, 0, 0, 0;
  Pose pose = to_pose(start_pose());
  EXPECT_FALSE(update_pose(pose, pack(Eigen::Matrix<double, 6, 6>::Identity(), b), {}, GetParam()));
  expect_pose_near(pose, translation(0.01, -0.02, 0.03) * start_pose(), 1e-6);
}

TEST_P(UpdatePose, PureRotationStepMultipliesOnTheLeft) {
  Eigen::Matrix<double, 6, 1> b;
  b << 0, 0, 0, 0, 0, 0.02;
  Pose pose = to_pose(start_pose());
  EXPECT_FALSE(update_pose(pose, pack(Eigen::Matrix<double, 6, 6>::Identity(), b), {}, GetParam()));
  // exp(xi) * pose rotates the camera position about the world origin too.
  expect_pose_near(pose, rotation(0.02, {0, 0, 1}) * start_pose(), 1e-6);
}

TEST_P(UpdatePose, GeneralSystemSolvedAndExponentiated) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 1);
  Eigen::Matrix<double, 6, 6> JtJ = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> Jte = Eigen::Matrix<double, 6, 1>::Zero();
  // Residuals of a known step plus noise: the step couples a few cm with a few degrees, so
  // exp's V rho differs from rho by ~1e-3 and the exponential's form is tested too.
  Eigen::Matrix<double, 6, 1> step;
  step << 0.03, -0.02, 0.01, 0.05, -0.03, 0.04;
  for (int i = 0; i < 50; ++i) {
    Eigen::Matrix<double, 6, 1> J;
    for (int k = 0; k < 6; ++k) J(k) = g(rng);
    const double e = J.dot(step) + 0.001 * g(rng);
    JtJ += J * J.transpose();
    Jte += J * e;
  }
  const Eigen::Matrix<double, 6, 1> xi = JtJ.ldlt().solve(Jte);
  ASSERT_LT((xi - step).norm(), 2e-3);
  Pose pose = to_pose(start_pose());
  EXPECT_FALSE(update_pose(pose, pack(JtJ, Jte), {}, GetParam()));
  expect_pose_near(pose, se3_exp(xi) * start_pose(), 2e-6);
}

TEST_P(UpdatePose, ConvergenceThreshold) {
  Eigen::Matrix<double, 6, 1> b;
  b << 3e-6, 0, 0, 0, 4e-6, 0;  // |xi| = 5e-6
  Pose pose = to_pose(start_pose());
  EXPECT_TRUE(update_pose(pose, pack(Eigen::Matrix<double, 6, 6>::Identity(), b), {}, GetParam()));
  UpdatePoseParams tight;
  tight.icp_threshold = 1e-6f;
  EXPECT_FALSE(update_pose(pose, pack(Eigen::Matrix<double, 6, 6>::Identity(), b), tight, GetParam()));
}

TEST_P(UpdatePose, ZeroUpdateLeavesPoseUnchanged) {
  // Sums of a perfect match: full-rank J^T J from real track output, all errors zero.
  Scene scene;
  scene.planes.push_back({Eigen::Vector3d(0.3, 0.2, -1).normalized(), -2.0});
  scene.planes.push_back({Eigen::Vector3d(1, 0, 0), -0.4});
  scene.planes.push_back({Eigen::Vector3d(0, 1, 0), 0.3});
  const Rendered r = render(scene, k320(), Eigen::Matrix4d::Identity(), kW, kH);
  Image<TrackData> t;
  track(t, r.vertex, r.normal, r.vertex, r.normal, Pose::Identity(), Pose::Identity(), k320(), {}, Schedule::ref);
  ReduceSums sums;
  reduce(sums, t, Schedule::ref);
  ASSERT_GT(sums.inliers(), 0.9 * kW * kH);
  sums.v[0] = 0;
  for (int i = 1; i <= 6; ++i) sums.v[i] = 0;
  const Pose before = to_pose(start_pose());
  Pose pose = before;
  EXPECT_TRUE(update_pose(pose, sums, {}, GetParam()));
  EXPECT_LT((pose - before).cwiseAbs().maxCoeff(), 1e-7f) << pose;
}

TEST_P(UpdatePose, SingularSystemLeavesPoseUnchanged) {
  const Pose before = to_pose(start_pose());
  Pose pose = before;
  EXPECT_TRUE(update_pose(pose, ReduceSums{}, {}, GetParam()));
  ASSERT_TRUE(pose.allFinite());
  EXPECT_LT((pose - before).cwiseAbs().maxCoeff(), 1e-7f) << pose;

  ReduceSums nan_sums = pack(Eigen::Matrix<double, 6, 6>::Identity(), Eigen::Matrix<double, 6, 1>::Zero());
  nan_sums.v[3] = std::numeric_limits<double>::quiet_NaN();
  pose = before;
  EXPECT_TRUE(update_pose(pose, nan_sums, {}, GetParam()));
  ASSERT_TRUE(pose.allFinite());
  EXPECT_LT((pose - before).cwiseAbs().maxCoeff(), 1e-7f) << pose;
}

TEST_P(UpdatePose, RankDeficientSystemSolvesTheConstrainedDirections) {
  // A fronto-parallel wall constrains only z, rx, ry. SLAMBench's SVD back-substitution drops the
  // zero singular values and still moves the pose along the constrained directions.
  Eigen::Matrix<double, 6, 6> JtJ = Eigen::Matrix<double, 6, 6>::Zero();
  JtJ(2, 2) = 2.0;
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  b(2) = 0.02;
  Pose pose = to_pose(start_pose());
  EXPECT_FALSE(update_pose(pose, pack(JtJ, b), {}, GetParam()));
  expect_pose_near(pose, translation(0, 0, 0.01) * start_pose(), 1e-6);

  // A direction 1e9 times weaker than the strongest is dropped, not divided by (100 rad here).
  JtJ = Eigen::Matrix<double, 6, 6>::Identity();
  JtJ(5, 5) = 1e-9;
  b = Eigen::Matrix<double, 6, 1>::Zero();
  b(0) = 0.01;
  b(5) = 1e-7;
  pose = to_pose(start_pose());
  EXPECT_FALSE(update_pose(pose, pack(JtJ, b), {}, GetParam()));
  expect_pose_near(pose, translation(0.01, 0, 0) * start_pose(), 1e-6);
}

/// Room corner (floor, left wall, back wall) with a sphere: constrains all six degrees of freedom.
Scene icp_scene() {
  Scene s;
  s.planes.push_back({{0, 0, 1}, 3.0});    // back wall z = 3
  s.planes.push_back({{0, 1, 0}, 0.7});    // floor y = 0.7 (y points down)
  s.planes.push_back({{1, 0, 0}, -1.0});   // left wall x = -1
  s.spheres.push_back({{0.3, 0.1, 2.0}, 0.45});
  return s;
}

class Icp : public ScheduleTest {};

TEST_P(Icp, RecoversKnownMotion) {
  const Scene scene = icp_scene();
  const Eigen::Matrix4d ref_pose = Eigen::Matrix4d::Identity();
  const Eigen::Matrix4d motion = translation(0.006, -0.005, 0.0065) * rotation(0.5 * M_PI / 180, {0.3, 1.0, -0.2});
  Rendered model = render(scene, k320(), ref_pose, kW, kH);
  to_world(model.vertex, model.normal, ref_pose);
  const Rendered cur = render(scene, k320(), motion, kW, kH);

  const Schedule s = GetParam();
  Pose pose = to_pose(ref_pose);
  int iterations = 0;
  for (; iterations < 10; ++iterations) {
    Image<TrackData> t;
    track(t, cur.vertex, cur.normal, model.vertex, model.normal, pose, to_pose(ref_pose), k320(), {}, s);
    ReduceSums sums;
    reduce(sums, t, s);
    ASSERT_GT(sums.inliers(), 0.5 * kW * kH) << "iteration " << iterations;
    if (update_pose(pose, sums, {}, s)) break;
  }
  ASSERT_TRUE(pose.allFinite());
  const Eigen::Matrix4d err = pose.cast<double>().inverse() * motion;
  const double t_err = err.block<3, 1>(0, 3).norm();
  const double r_err = Eigen::AngleAxisd(Eigen::Matrix3d(err.block<3, 3>(0, 0))).angle();
  EXPECT_LT(t_err, 1e-4) << "after " << iterations << " iterations, pose\n" << pose << "\ntruth\n" << motion;
  EXPECT_LT(r_err, 1e-3) << "after " << iterations << " iterations";
  // The start was really off: 1 cm and 0.5 degrees.
  const double moved = motion.block<3, 1>(0, 3).norm();
  EXPECT_GT(moved, 0.0099);
}

HF_INSTANTIATE_SCHEDULES(UpdatePose);
HF_INSTANTIATE_SCHEDULES(Icp);

}  // namespace
}  // namespace hf::test
