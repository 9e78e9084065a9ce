// A few comparisons per frame: fast runs the one shared decision (check_pose_math.hpp), so it
// accepts and rejects exactly the frames ref does.
#include "kernels/check_pose/check_pose_math.hpp"
#include "kernels/fast.hpp"

namespace hf::fast {

bool check_pose(Pose& pose, const Pose& old_pose, const ReduceSums& sums, int width, int height,
                const CheckPoseParams& p) {
  return check_pose_step(pose, old_pose, sums.error_sq(), sums.inliers(), static_cast<double>(width) * height,
                         p.max_residual_rms_m, p.track_threshold);
}

}  // namespace hf::fast
