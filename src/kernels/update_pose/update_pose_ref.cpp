#include "kernels/ref.hpp"
#include "kernels/update_pose/update_pose_math.hpp"

namespace hf::ref {

bool update_pose(Pose& pose, const ReduceSums& sums, const UpdatePoseParams& p) {
  return update_pose_step(pose, sums.v, p.icp_threshold);
}

}  // namespace hf::ref
