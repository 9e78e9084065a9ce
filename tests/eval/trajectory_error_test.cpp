// ATE / RPE / association against cases with known answers.
#include "eval/trajectory_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hf::eval {
namespace {

Eigen::Matrix4d make_pose(const Eigen::Vector3d& axis_angle, const Eigen::Vector3d& t) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  const double a = axis_angle.norm();
  if (a > 0) T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(a, axis_angle / a).toRotationMatrix();
  T.topRightCorner<3, 1>() = t;
  return T;
}

/// A wandering camera: random rotations, positions in a few-metre box, 30 Hz timestamps.
Trajectory random_trajectory(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Trajectory traj(n);
  for (size_t k = 0; k < n; ++k) {
    traj[k].timestamp_s = 100.0 + k / 30.0;
    traj[k].pose = make_pose(Eigen::Vector3d(u(rng), u(rng), u(rng)), Eigen::Vector3d(2 * u(rng), u(rng), 3 * u(rng)));
  }
  return traj;
}

Trajectory transform_all(const Trajectory& traj, const Eigen::Matrix4d& T) {
  Trajectory out = traj;
  for (auto& p : out) p.pose = T * p.pose;
  return out;
}

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  Eigen::Vector3d v(g(rng), g(rng), g(rng));
  return v.normalized();
}

TEST(Associate, GreedyByIncreasingTimeDifference) {
  Trajectory est(3), gt(2);
  est[0].timestamp_s = 0.000;
  est[1].timestamp_s = 0.010;
  est[2].timestamp_s = 0.100;
  gt[0].timestamp_s = 0.1005;  // listed out of time order on purpose
  gt[1].timestamp_s = 0.006;   // closer to est[1] (4 ms) than to est[0] (6 ms)
  const auto m = associate(est, gt, 0.02);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], std::make_pair(size_t{1}, size_t{1}));
  EXPECT_EQ(m[1], std::make_pair(size_t{2}, size_t{0}));
}

TEST(Associate, EachPoseUsedOnceAndMaxDtRespected) {
  Trajectory est(5), gt(5);
  for (int k = 0; k < 5; ++k) {
    est[k].timestamp_s = k * 0.1;
    gt[k].timestamp_s = k * 0.1 + 0.015;
  }
  EXPECT_EQ(associate(est, gt, 0.02).size(), 5u);
  EXPECT_TRUE(associate(est, gt, 0.01).empty());
  // Two estimates at the same time compete for one ground-truth pose: one of them wins.
  Trajectory dup(2);
  dup[0].timestamp_s = dup[1].timestamp_s = 0.2;
  Trajectory one(1);
  one[0].timestamp_s = 0.2;
  EXPECT_EQ(associate(dup, one, 0.02).size(), 1u);
}

TEST(Associate, RejectsBadInput) {
  Trajectory est(2), gt(2);
  EXPECT_THROW(associate(est, gt, -1.0), InputError);
  est[1].timestamp_s = NAN;
  EXPECT_THROW(associate(est, gt, 0.02), InputError);
}

TEST(Ate, RecoversAKnownRigidTransform) {
  const Trajectory est = random_trajectory(200, 1);
  const Eigen::Matrix4d T = make_pose(Eigen::Vector3d(0.3, -1.2, 0.7), Eigen::Vector3d(4.0, -2.0, 0.5));
  const AteResult r = ate(est, transform_all(est, T));
  EXPECT_EQ(r.matched, 200u);
  EXPECT_LT(r.rmse_m, 1e-9);
  EXPECT_LT(r.max_m, 1e-9);
  EXPECT_LT((r.alignment - T).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Ate, OneCentimetreOffsetsGiveAtMostOneCentimetre) {
  const Trajectory gt = random_trajectory(2000, 2);
  const Eigen::Matrix4d T = make_pose(Eigen::Vector3d(-0.5, 0.2, 2.0), Eigen::Vector3d(-1.0, 3.0, 2.0));
  Trajectory est = transform_all(gt, T.inverse());
  std::mt19937 rng(7);
  for (auto& p : est) p.pose.topRightCorner<3, 1>() += 0.01 * random_unit(rng);
  const AteResult r = ate(est, gt);
  // The identity alignment already gives exactly 1 cm; the optimum is at most that, and 2000
  // random directions leave almost nothing for a rigid motion to explain.
  EXPECT_LE(r.rmse_m, 0.01 + 1e-12);
  EXPECT_GT(r.rmse_m, 0.0099);
  EXPECT_NEAR(r.max_m, 0.01, 2e-3);
  EXPECT_NEAR(r.median_m, 0.01, 1e-3);
  EXPECT_LT((r.alignment - T).cwiseAbs().maxCoeff(), 2e-3);
}

TEST(Ate, GaussianNoiseGivesItsRmse) {
  // Isotropic noise of sigma per axis has an RMS norm of sqrt(3) sigma.
  const Trajectory gt = random_trajectory(5000, 3);
  Trajectory est = gt;
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 0.005);
  for (auto& p : est) p.pose.topRightCorner<3, 1>() += Eigen::Vector3d(g(rng), g(rng), g(rng));
  const AteResult r = ate(est, gt);
  EXPECT_NEAR(r.rmse_m, std::sqrt(3.0) * 0.005, 2e-4);
  EXPECT_LT(r.mean_m, r.rmse_m);
}

TEST(Ate, TimeOffsetsWithinMaxDtAssociate) {
  const Trajectory est = random_trajectory(50, 4);
  Trajectory gt = est;
  for (auto& p : gt) p.timestamp_s += 0.012;
  const AteResult r = ate(est, gt, 0.02);
  EXPECT_EQ(r.matched, 50u);
  EXPECT_LT(r.rmse_m, 1e-9);
  EXPECT_THROW(ate(est, gt, 0.01), InputError);
}

TEST(Ate, StaticAndCollinearTrajectoriesStayFinite) {
  Trajectory est(10), gt(10);
  for (int k = 0; k < 10; ++k) {
    est[k].timestamp_s = gt[k].timestamp_s = k;
    est[k].pose.topRightCorner<3, 1>() = Eigen::Vector3d(1, 2, 3);
    gt[k].pose.topRightCorner<3, 1>() = Eigen::Vector3d(-4, 0, 1);
  }
  AteResult r = ate(est, gt);
  EXPECT_TRUE(r.alignment.allFinite());
  EXPECT_NEAR(r.rmse_m, 0, 1e-12);
  EXPECT_NEAR((r.alignment.topLeftCorner<3, 3>().determinant()), 1, 1e-9);

  // Motion along one line: the rotation about the line is arbitrary but must be a rotation.
  const Eigen::Matrix4d T = make_pose(Eigen::Vector3d(0.1, 0.9, -0.4), Eigen::Vector3d(0.5, 0.5, 0.5));
  for (int k = 0; k < 10; ++k) est[k].pose.topRightCorner<3, 1>() = Eigen::Vector3d(0.1 * k, 0, 0);
  r = ate(est, transform_all(est, T));
  EXPECT_TRUE(r.alignment.allFinite());
  EXPECT_LT(r.rmse_m, 1e-9);
  const Eigen::Matrix3d R = r.alignment.topLeftCorner<3, 3>();
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(R.determinant(), 1, 1e-9);
}

TEST(Ate, MirrorImageIsNotAlignedByAReflection) {
  // A planar trajectory and its mirror image: the best proper rotation cannot match them exactly.
  Trajectory est = random_trajectory(100, 5);
  Trajectory gt = est;
  for (auto& p : gt) p.pose(0, 3) = -p.pose(0, 3);
  const AteResult r = ate(est, gt);
  EXPECT_NEAR((r.alignment.topLeftCorner<3, 3>().determinant()), 1, 1e-9);
  EXPECT_GT(r.rmse_m, 0.1);
}

TEST(Ate, FewerThanThreeMatchesIsAnError) {
  const Trajectory est = random_trajectory(2, 6);
  EXPECT_THROW(ate(est, est), InputError);
  EXPECT_THROW(ate(Trajectory{}, random_trajectory(10, 6)), InputError);
}

TEST(Rpe, IdenticalTrajectoriesHaveNoError) {
  const Trajectory t = random_trajectory(40, 8);
  const RpeResult r = rpe(t, t);
  EXPECT_EQ(r.pairs, 39u);
  EXPECT_NEAR(r.trans_rmse_m, 0, 1e-12);
  EXPECT_NEAR(r.rot_rmse_deg, 0, 1e-6);
  EXPECT_EQ(rpe(t, t, 5).pairs, 35u);
}

TEST(Rpe, ConstantPerStepDriftGivesItsMagnitude) {
  // gt steps by A_k; the estimate steps by A_k D, so every per-frame relative error is exactly D.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const Eigen::Matrix4d D = make_pose(Eigen::Vector3d(0, 0.5 * M_PI / 180, 0), Eigen::Vector3d(0.006, 0, 0.008));
  Trajectory gt(60), est(60);
  for (size_t k = 0; k < gt.size(); ++k) {
    gt[k].timestamp_s = est[k].timestamp_s = k / 30.0;
    if (k == 0) continue;
    const Eigen::Matrix4d A =
        make_pose(Eigen::Vector3d(u(rng), u(rng), u(rng)), Eigen::Vector3d(u(rng), u(rng), u(rng)));
    gt[k].pose = gt[k - 1].pose * A;
    est[k].pose = est[k - 1].pose * A * D;
  }
  const RpeResult r = rpe(est, gt);
  EXPECT_EQ(r.pairs, 59u);
  EXPECT_NEAR(r.trans_rmse_m, 0.010, 1e-9);
  EXPECT_NEAR(r.rot_rmse_deg, 0.5, 1e-7);
}

TEST(Rpe, TinyRotationsAreNotRoundedAway) {
  Trajectory gt(3), est(3);
  for (int k = 0; k < 3; ++k) gt[k].timestamp_s = est[k].timestamp_s = k;
  est[1].pose = make_pose(Eigen::Vector3d(0, 0, 1e-6 * M_PI / 180), Eigen::Vector3d::Zero());
  est[2].pose = est[1].pose * est[1].pose;
  const RpeResult r = rpe(est, gt);
  EXPECT_NEAR(r.rot_rmse_deg, 1e-6, 1e-9);
}

TEST(Rpe, RejectsBadParameters) {
  const Trajectory t = random_trajectory(5, 10);
  EXPECT_THROW(rpe(t, t, 0), InputError);
  EXPECT_THROW(rpe(t, t, 5), InputError);
}

}  // namespace
}  // namespace hf::eval
