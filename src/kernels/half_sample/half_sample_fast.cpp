// half_sample of the fast schedule: output rows in parallel (OpenMP, static schedule), each
// reading its two input rows directly and calling half_sample_pixel on every 2x2 block. It keeps
// the math's division by the pixel count (by 3 a reciprocal multiply would differ by 1 ulp, for
// no measurable gain on a 160x120 output), so the output equals ref bit for bit.
#include <cmath>
#include <string>

#include "kernels/fast.hpp"
#include "kernels/half_sample/half_sample_math.hpp"
#include "kernels/input_checks.hpp"

namespace hf::fast {

void half_sample(Image<float>& out, const Image<float>& in, const HalfSampleParams& p) {
  check_image_shape("half_sample", "depth image", in);
  // e_delta <= 0 would drop even the top-left pixel and divide by a zero count.
  if (!(p.e_delta_m > 0.0f) || !std::isfinite(p.e_delta_m))
    throw InputError("half_sample: e_delta_m must be positive and finite (got " + std::to_string(p.e_delta_m) + ")");
  out.resize(in.width / 2, in.height / 2);
  const int w = out.width, h = out.height;
  const float e_delta = p.e_delta_m;
  const float* src = in.data.data();
  float* dst = out.data.data();
#pragma omp parallel for schedule(static) if (static_cast<long long>(w) * h >= kPyramidMinParallelPixels)
  for (int y = 0; y < h; ++y) {
    const float* top = src + static_cast<size_t>(2 * y) * in.width;
    const float* bottom = top + in.width;
    float* o = dst + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const float win[2][2] = {{top[2 * x], top[2 * x + 1]}, {bottom[2 * x], bottom[2 * x + 1]}};
      o[x] = half_sample_pixel(win, e_delta);
    }
  }
}

}  // namespace hf::fast
