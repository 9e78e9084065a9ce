// mm2m_sample of the fast schedule: rows in parallel (OpenMP, static schedule), each a plain loop
// over mm2m_pixel. It keeps ref's division (a reciprocal multiply would save nothing measurable on
// a memory-bound 320x240 map and would move results by 1 ulp), so the output equals ref bit for bit.
#include <cmath>
#include <string>

#include "kernels/fast.hpp"
#include "kernels/mm2m_sample/mm2m_sample_math.hpp"
#include "kernels/input_checks.hpp"

namespace hf::fast {

void mm2m_sample(Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p) {
  check_image_shape("mm2m_sample", "depth image", in);
  if (p.ratio < 1) throw InputError("mm2m_sample: ratio must be at least 1 (got " + std::to_string(p.ratio) + ")");
  if (!(p.units_per_metre > 0.0f) || !std::isfinite(p.units_per_metre))
    throw InputError("mm2m_sample: units_per_metre must be positive and finite (got " +
                     std::to_string(p.units_per_metre) + ")");
  out.resize(in.width / p.ratio, in.height / p.ratio);
  const int w = out.width, h = out.height, ratio = p.ratio;
  const float units = p.units_per_metre;
  const uint16_t* src = in.data.data();
  float* dst = out.data.data();
#pragma omp parallel for schedule(static) if (static_cast<long long>(w) * h >= kPyramidMinParallelPixels)
  for (int y = 0; y < h; ++y) {
    const uint16_t* row = src + static_cast<size_t>(y) * ratio * in.width;
    float* o = dst + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) o[x] = mm2m_pixel(row[static_cast<size_t>(x) * ratio], units);
  }
}

}  // namespace hf::fast
