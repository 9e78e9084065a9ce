#pragma once
// Solving the ICP normal equations and applying the twist (SLAMBench updatePoseKernel with TooN's
// SVD back-substitution and SE3::exp; SPEC update_pose). CPU-only: uses Eigen in double.
#include <Eigen/Core>
#include <Eigen/SVD>
#include <array>
#include <cmath>

namespace hf {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Rebuilds the symmetric J^T J from its row-major upper triangle (21 values) and J^T e.
inline void normal_equations(const std::array<double, 32>& s, Matrix6d& JtJ, Vector6d& Jte) {
  int k = 7;
  for (int r = 0; r < 6; ++r) {
    Jte(r) = s[1 + r];
    for (int c = r; c < 6; ++c) JtJ(r, c) = JtJ(c, r) = s[k++];
  }
}

/// xi = pinv(J^T J) J^T e by SVD back-substitution, dropping singular values below
/// max / 1e6 (TooN SVD<>::backsub default condition), so a degenerate scene (a single plane)
/// moves only along the directions it constrains.
inline Vector6d solve_normal_equations(const Matrix6d& JtJ, const Vector6d& Jte) {
  const Eigen::JacobiSVD<Matrix6d> svd(JtJ, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector6d sv = svd.singularValues();
  const double cutoff = sv(0) * 1e-6;
  Vector6d inv_sv = Vector6d::Zero();
  for (int i = 0; i < 6; ++i)
    if (sv(i) > cutoff && sv(i) > 0) inv_sv(i) = 1.0 / sv(i);
  return svd.matrixV() * inv_sv.asDiagonal() * svd.matrixU().transpose() * Jte;
}

/// SE3 exponential of xi = (rho, omega): R = Rodrigues(omega), t = V rho with
/// V = I + (1 - cos th) / th^2 W + (th - sin th) / th^3 W^2 (Barfoot 2017 eq. 7.86; TooN SE3::exp).
inline Eigen::Matrix4d se3_exp(const Vector6d& xi) {
  const Eigen::Vector3d rho = xi.head<3>(), omega = xi.tail<3>();
  const double th2 = omega.squaredNorm(), th = std::sqrt(th2);
  Eigen::Matrix3d W;
  W << 0, -omega.z(), omega.y(), omega.z(), 0, -omega.x(), -omega.y(), omega.x(), 0;
  double a, b, c;  // sin(th)/th, (1-cos th)/th^2, (th - sin th)/th^3, with Taylor series near 0
  if (th < 1e-4) {
    a = 1.0 - th2 / 6.0;
    b = 0.5 - th2 / 24.0;
    c = 1.0 / 6.0 - th2 / 120.0;
  } else {
    a = std::sin(th) / th;
    b = (1.0 - std::cos(th)) / th2;
    c = (th - std::sin(th)) / (th2 * th);
  }
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = I + a * W + b * W * W;
  T.topRightCorner<3, 1>() = (I + b * W + c * W * W) * rho;
  return T;
}

/// One ICP step (SLAMBench updatePoseKernel): xi = solve_normal_equations(J^T J, J^T e),
/// pose <- exp(xi) pose in double, stored back in float. Returns |xi| < icp_threshold (the level
/// has converged). A non-finite system or step leaves the pose unchanged and returns true: there is
/// nothing trustworthy to apply, so the level stops. Shared by every CPU schedule.
inline bool update_pose_step(Eigen::Matrix4f& pose, const std::array<double, 32>& sums, double icp_threshold) {
  Matrix6d JtJ;
  Vector6d Jte;
  normal_equations(sums, JtJ, Jte);
  if (!JtJ.allFinite() || !Jte.allFinite()) return true;
  const Vector6d xi = solve_normal_equations(JtJ, Jte);
  if (!xi.allFinite()) return true;
  pose = (se3_exp(xi) * pose.cast<double>()).cast<float>();
  return xi.norm() < icp_threshold;
}

}  // namespace hf
