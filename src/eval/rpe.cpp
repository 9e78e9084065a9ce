// Relative pose error (TUM RGB-D tools, evaluate_rpe.py).
#include <cmath>
#include <string>

#include "eval/trajectory_error.hpp"

namespace hf::eval {
namespace {

/// Inverse of a rigid transform: [R^T, -R^T t] (exact, unlike a general 4x4 inverse).
Eigen::Matrix4d rigid_inverse(const Eigen::Matrix4d& T) {
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  inv.topLeftCorner<3, 3>() = T.topLeftCorner<3, 3>().transpose();
  inv.topRightCorner<3, 1>() = -inv.topLeftCorner<3, 3>() * T.topRightCorner<3, 1>();
  return inv;
}

/// Rotation angle of R in degrees: theta with cos = (trace R - 1) / 2 and sin = |vee(R - R^T)| / 2.
/// atan2 keeps small angles exact where acos of a value near 1 would round them to 0 (and it needs
/// no clamping when rounding pushes the cosine past 1).
double rotation_angle_deg(const Eigen::Matrix3d& R) {
  const double c = (R.trace() - 1.0) * 0.5;
  const double s = 0.5 * Eigen::Vector3d(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)).norm();
  return std::atan2(s, c) * 180.0 / M_PI;
}

}  // namespace

/// Sturm et al. 2012 eq. 2: E_i = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j), j = i + delta in the matched list.
RpeResult rpe(const Trajectory& estimate, const Trajectory& gt, size_t delta_frames, double max_dt_s) {
  if (delta_frames == 0) throw InputError("RPE: delta_frames must be at least 1");
  const auto matches = associate(estimate, gt, max_dt_s);
  if (matches.size() <= delta_frames)
    throw InputError("RPE with delta " + std::to_string(delta_frames) + " needs more than " +
                     std::to_string(delta_frames) + " poses matched by timestamp (|dt| <= " + std::to_string(max_dt_s) +
                     " s), got " + std::to_string(matches.size()));

  RpeResult res;
  double sum_t2 = 0, sum_r2 = 0;
  for (size_t k = 0; k + delta_frames < matches.size(); ++k) {
    const auto [ei, gi] = matches[k];
    const auto [ej, gj] = matches[k + delta_frames];
    const Eigen::Matrix4d rel_gt = rigid_inverse(gt[gi].pose) * gt[gj].pose;
    const Eigen::Matrix4d rel_est = rigid_inverse(estimate[ei].pose) * estimate[ej].pose;
    const Eigen::Matrix4d E = rigid_inverse(rel_gt) * rel_est;
    if (!E.allFinite())
      throw InputError("RPE: non-finite pose at estimate " + std::to_string(ei) + " or " + std::to_string(ej) +
                       " / ground truth " + std::to_string(gi) + " or " + std::to_string(gj));
    const double te = E.topRightCorner<3, 1>().norm();
    const double re = rotation_angle_deg(E.topLeftCorner<3, 3>());
    sum_t2 += te * te;
    sum_r2 += re * re;
    ++res.pairs;
  }
  res.trans_rmse_m = std::sqrt(sum_t2 / static_cast<double>(res.pairs));
  res.rot_rmse_deg = std::sqrt(sum_r2 / static_cast<double>(res.pairs));
  return res;
}

}  // namespace hf::eval
