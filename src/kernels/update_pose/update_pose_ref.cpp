#include "kernels/ref.hpp"
#include "kernels/update_pose/update_pose_math.hpp"

namespace hf::ref {

bool update_pose(Pose& pose, const ReduceSums& sums, const UpdatePoseParams& p) {
  Matrix6d JtJ;
  Vector6d Jte;
  normal_equations(sums.v, JtJ, Jte);
  if (!JtJ.allFinite() || !Jte.allFinite()) return true;  // nothing trustworthy to apply: stop this level
  const Vector6d xi = solve_normal_equations(JtJ, Jte);
  if (!xi.allFinite()) return true;
  pose = (se3_exp(xi) * pose.cast<double>()).cast<float>();
  return xi.norm() < p.icp_threshold;
}

}  // namespace hf::ref
