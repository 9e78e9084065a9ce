#include "kernels/half_sample/half_sample_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

void half_sample(Image<float>& out, const Image<float>& in, const HalfSampleParams& p) {
  out.resize(in.width / 2, in.height / 2);
  float win[2][2];
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) win[j][i] = in(2 * x + i, 2 * y + j);
      out(x, y) = half_sample_pixel(win, p.e_delta_m);
    }
  }
}

}  // namespace hf::ref
