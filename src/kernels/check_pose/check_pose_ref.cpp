#include "kernels/check_pose/check_pose_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

bool check_pose(Pose& pose, const Pose& old_pose, const ReduceSums& sums, int width, int height,
                const CheckPoseParams& p) {
  const bool ok = pose.allFinite() &&
                  tracking_acceptable(sums.error_sq(), sums.inliers(), static_cast<double>(width) * height,
                                      p.max_residual_rms_m, p.track_threshold);
  if (!ok) pose = old_pose;
  return ok;
}

}  // namespace hf::ref
