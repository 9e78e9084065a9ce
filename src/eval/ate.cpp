// Absolute trajectory error (TUM RGB-D tools, evaluate_ate.py).
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "eval/trajectory_error.hpp"

namespace hf::eval {
namespace {

/// Horn 1987 / Umeyama 1991 eq. 39-42 without scale: R = U diag(1, 1, det(U V^T)) V^T from the SVD
/// of the cross-covariance sum (gt - mean_gt)(est - mean_est)^T, t = mean_gt - R mean_est.
/// Zero or rank-deficient covariance (static or collinear motion) still yields a proper rotation.
Eigen::Matrix4d rigid_alignment(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt) {
  const double n = static_cast<double>(est.size());
  Eigen::Vector3d mean_e = Eigen::Vector3d::Zero(), mean_g = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < est.size(); ++k) {
    mean_e += est[k];
    mean_g += gt[k];
  }
  mean_e /= n;
  mean_g /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < est.size(); ++k) cov += (gt[k] - mean_g) * (est[k] - mean_e).transpose();
  cov /= n;

  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) fix(2, 2) = -1;  // no reflections
  Eigen::Matrix3d R = svd.matrixU() * fix * svd.matrixV().transpose();
  if (!R.allFinite()) R.setIdentity();

  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = mean_g - R * mean_e;
  return T;
}

}  // namespace

AteResult ate(const Trajectory& estimate, const Trajectory& gt, double max_dt_s) {
  const auto matches = associate(estimate, gt, max_dt_s);
  if (matches.size() < 3)
    throw InputError("ATE needs at least 3 poses matched by timestamp (|dt| <= " + std::to_string(max_dt_s) +
                     " s), got " + std::to_string(matches.size()) + " from " + std::to_string(estimate.size()) +
                     " estimated and " + std::to_string(gt.size()) + " ground-truth poses");

  std::vector<Eigen::Vector3d> pe, pg;
  pe.reserve(matches.size());
  pg.reserve(matches.size());
  for (const auto& [i, j] : matches) {
    pe.push_back(estimate[i].pose.topRightCorner<3, 1>());
    pg.push_back(gt[j].pose.topRightCorner<3, 1>());
    if (!pe.back().allFinite() || !pg.back().allFinite())
      throw InputError("ATE: non-finite position in " +
                       std::string(pe.back().allFinite() ? "ground-truth" : "estimate") + " pose " +
                       std::to_string(pe.back().allFinite() ? j : i));
  }

  AteResult res;
  res.matched = matches.size();
  res.alignment = rigid_alignment(pe, pg);
  const Eigen::Matrix3d R = res.alignment.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = res.alignment.topRightCorner<3, 1>();

  std::vector<double> err(pe.size());
  double sum = 0, sum2 = 0;
  for (size_t k = 0; k < pe.size(); ++k) {
    err[k] = (R * pe[k] + t - pg[k]).norm();
    sum += err[k];
    sum2 += err[k] * err[k];
    res.max_m = std::max(res.max_m, err[k]);
  }
  const double n = static_cast<double>(err.size());
  res.rmse_m = std::sqrt(sum2 / n);
  res.mean_m = sum / n;
  std::sort(err.begin(), err.end());
  const size_t mid = err.size() / 2;
  res.median_m = err.size() % 2 ? err[mid] : 0.5 * (err[mid - 1] + err[mid]);
  return res;
}

}  // namespace hf::eval
