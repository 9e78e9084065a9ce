#include "kernels/check_pose/check_pose_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

bool check_pose(Pose& pose, const Pose& old_pose, const ReduceSums& sums, int width, int height,
                const CheckPoseParams& p) {
  return check_pose_step(pose, old_pose, sums.error_sq(), sums.inliers(), static_cast<double>(width) * height,
                         p.max_residual_rms_m, p.track_threshold);
}

}  // namespace hf::ref
