// A 6x6 solve per ICP iteration costs microseconds: there is nothing to parallelise, so fast runs
// the one shared step (update_pose_math.hpp) and gives ref's pose bit for bit.
#include "kernels/fast.hpp"
#include "kernels/update_pose/update_pose_math.hpp"

namespace hf::fast {

bool update_pose(Pose& pose, const ReduceSums& sums, const UpdatePoseParams& p) {
  return update_pose_step(pose, sums.v, p.icp_threshold);
}

}  // namespace hf::fast
