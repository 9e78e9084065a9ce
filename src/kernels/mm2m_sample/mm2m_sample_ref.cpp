#include "kernels/mm2m_sample/mm2m_sample_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

void mm2m_sample(Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p) {
  out.resize(in.width / p.ratio, in.height / p.ratio);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) out(x, y) = mm2m_pixel(in(x * p.ratio, y * p.ratio), p.units_per_metre);
}

}  // namespace hf::ref
