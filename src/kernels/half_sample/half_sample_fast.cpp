// PLACEHOLDER: forwards to ref until the fast schedule of half_sample is written (issue 4).
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"

namespace hf::fast {

void half_sample(Image<float>& out, const Image<float>& in, const HalfSampleParams& p) {
  ref::half_sample(out, in, p);
}

}  // namespace hf::fast
