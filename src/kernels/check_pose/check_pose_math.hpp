#pragma once
// Accepting or rejecting a tracked pose (SLAMBench checPoseKernel, SPEC check_pose).
#include <Eigen/Core>
#include <cmath>

namespace hf {

/// Tracking succeeded iff sqrt(sum e^2 / inliers) <= max_rms and inliers / pixels >= min_fraction.
/// Zero inliers or non-finite sums always fail (never a NaN pose).
inline bool tracking_acceptable(double error_sq, double inliers, double pixels, double max_rms,
                                double min_fraction) {
  if (!(inliers > 0) || !std::isfinite(error_sq) || !std::isfinite(inliers)) return false;
  const double rms = std::sqrt(error_sq / inliers);
  return rms <= max_rms && inliers / pixels >= min_fraction;
}

/// check_pose (SLAMBench checkPoseKernel): keeps `pose` iff it is finite and tracking_acceptable(),
/// otherwise reverts it to `old_pose`. Returns whether tracking succeeded. Shared by every CPU schedule.
inline bool check_pose_step(Eigen::Matrix4f& pose, const Eigen::Matrix4f& old_pose, double error_sq, double inliers,
                            double pixels, double max_rms, double min_fraction) {
  const bool ok = pose.allFinite() && tracking_acceptable(error_sq, inliers, pixels, max_rms, min_fraction);
  if (!ok) pose = old_pose;
  return ok;
}

}  // namespace hf
