// PLACEHOLDER: forwards to ref until the fast schedule of integrate is written (issue 4).
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"

namespace hf::fast {

void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose, const IntegrateParams& p) {
  ref::integrate(vol, depth, K, pose, p);
}

}  // namespace hf::fast
