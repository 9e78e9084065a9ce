// PLACEHOLDER: forwards to ref until the fast schedule of mm2m_sample is written (issue 4).
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"

namespace hf::fast {

void mm2m_sample(Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p) {
  ref::mm2m_sample(out, in, p);
}

}  // namespace hf::fast
