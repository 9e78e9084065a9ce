#include <algorithm>

#include "kernels/bilateral_filter/bilateral_filter_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

namespace {

template <int D>
void bilateral_filter_window(Image<float>& out, const Image<float>& in, const BilateralParams& p) {
  constexpr int r = D / 2;
  float gs[D];
  for (int i = 0; i < D; ++i) gs[i] = bilateral_spatial_weight(i - r, p.gaussian_delta);
  const ExactRangeWeight<float> range{1.0f / (2.0f * p.e_delta_m * p.e_delta_m)};
  float win[D][D];
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      // Neighbours outside the image are clamped to the border (SLAMBench).
      for (int j = 0; j < D; ++j)
        for (int i = 0; i < D; ++i)
          win[j][i] = in(std::clamp(x + i - r, 0, in.width - 1), std::clamp(y + j - r, 0, in.height - 1));
      out(x, y) = bilateral_pixel<D>(win, gs, range);
    }
  }
}

}  // namespace

void bilateral_filter(Image<float>& out, const Image<float>& in, const BilateralParams& p) {
  out.resize(in.width, in.height);
  switch (p.radius) {
    case 1: return bilateral_filter_window<3>(out, in, p);
    case 2: return bilateral_filter_window<5>(out, in, p);
    case 3: return bilateral_filter_window<7>(out, in, p);
    default: throw InputError("bilateral_filter: radius must be 1, 2 or 3 (got " + std::to_string(p.radius) + ")");
  }
}

}  // namespace hf::ref
