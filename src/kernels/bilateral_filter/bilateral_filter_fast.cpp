// PLACEHOLDER: forwards to ref until the fast schedule of bilateral_filter is written (issue 4).
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"

namespace hf::fast {

void bilateral_filter(Image<float>& out, const Image<float>& in, const BilateralParams& p) {
  ref::bilateral_filter(out, in, p);
}

}  // namespace hf::fast
