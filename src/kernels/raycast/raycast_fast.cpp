// PLACEHOLDER: forwards to ref until the fast schedule of raycast is written (issue 4).
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"

namespace hf::fast {

void raycast(Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol, const Intrinsics& K, const Pose& pose, const RaycastParams& p) {
  ref::raycast(vertex, normal, width, height, vol, K, pose, p);
}

}  // namespace hf::fast
