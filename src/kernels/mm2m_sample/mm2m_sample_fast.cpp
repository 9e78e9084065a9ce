// mm2m_sample of the fast schedule: a vectorised loop over mm2m_pixel per row, rows in parallel
// only for very large maps. It keeps ref's division (a reciprocal multiply would save nothing
// measurable on a memory-bound map and would move results by 1 ulp), so the output equals ref
// bit for bit.
#include <cmath>
#include <string>

#include "kernels/fast.hpp"
#include "kernels/mm2m_sample/mm2m_sample_math.hpp"

namespace hf::fast {

namespace {
/// Below this many output pixels the loop stays on the calling thread: mm2m runs first in a
/// frame, when the other thread has gone to sleep, and the map is memory-bound. Measured with
/// `hlsfusion bench --frames 20 [--ratio 1]`: at 320x240 parallel rows 0.10-0.20 ms (0.6-1.1x
/// ref), one thread 0.08 ms (1.4x); at 640x480 both ~0.24 ms (0.9x ref's 0.22 ms).
constexpr long long kMinParallelPixels = 1 << 21;

/// One output row: every ratio-th raw pixel, divided as mm2m_pixel does (vectorised: IEEE
/// division per lane, the same value as ref's scalar one).
template <int kRatio>
void convert_row(const uint16_t* __restrict row, float* __restrict out, int w, int ratio, float units) {
  const int step = kRatio > 0 ? kRatio : ratio;
#pragma omp simd
  for (int x = 0; x < w; ++x) out[x] = mm2m_pixel(row[static_cast<size_t>(x) * step], units);
}
}  // namespace

void mm2m_sample(Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p) {
  if (in.width < 0 || in.height < 0 || in.size() != static_cast<size_t>(in.width) * static_cast<size_t>(in.height))
    throw InputError("mm2m_sample: depth image is " + std::to_string(in.width) + "x" + std::to_string(in.height) +
                     " but holds " + std::to_string(in.size()) + " pixels");
  if (p.ratio < 1) throw InputError("mm2m_sample: ratio must be at least 1 (got " + std::to_string(p.ratio) + ")");
  if (!(p.units_per_metre > 0.0f) || !std::isfinite(p.units_per_metre))
    throw InputError("mm2m_sample: units_per_metre must be positive and finite (got " +
                     std::to_string(p.units_per_metre) + ")");
  out.resize(in.width / p.ratio, in.height / p.ratio);
  const int w = out.width, h = out.height, ratio = p.ratio;
  const float units = p.units_per_metre;
  const uint16_t* src = in.data.data();
  float* dst = out.data.data();
  // The common ratios get a constant stride, which the vectoriser turns into shuffles.
  auto convert = ratio == 1 ? convert_row<1> : ratio == 2 ? convert_row<2> : convert_row<0>;
#pragma omp parallel for schedule(static) if (static_cast<long long>(w) * h >= kMinParallelPixels)
  for (int y = 0; y < h; ++y)
    convert(src + static_cast<size_t>(y) * ratio * in.width, dst + static_cast<size_t>(y) * w, w, ratio, units);
}

}  // namespace hf::fast
