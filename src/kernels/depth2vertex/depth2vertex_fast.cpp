// PLACEHOLDER: forwards to ref until the fast schedule of depth2vertex is written (issue 4).
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"

namespace hf::fast {

void depth2vertex(Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K) {
  ref::depth2vertex(out, depth, K);
}

}  // namespace hf::fast
