// Vitis testbench of bilateral_filter_top (csim_design / cosim_design): an analytic 320x240 depth
// map (two slanted planes with a step between them, a ripple and holes) filtered by the top and
// by the same equation in float (bilateral_pixel with the exact exp, clamped borders); the mean
// relative error must stay within the thesis's 0.03 %.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernels/bilateral_filter/bilateral_filter_top.hpp"
#include "kernels/bilateral_filter/bilateral_filter_pixel.hpp"

namespace {

/// std::clamp is C++17; Vitis compiles testbenches as C++14.
inline int clamp_i(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }


struct FloatExp {
  float inv_2sr2;
  float operator()(float d) const { return std::exp(-d * d * inv_2sr2); }
};

}  // namespace

int main() {
  const int cols = 320, rows = 240, r = 2;
  const float gaussian_delta = 4.0f, e_delta = 0.1f;
  std::vector<float> in(cols * rows), out(cols * rows);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      float d = x < 170 ? 1.2f + 0.004f * x + 0.002f * y : 2.6f - 0.001f * y;
      d += 0.003f * std::sin(0.7f * x) * std::cos(0.5f * y);
      in[y * cols + x] = (x * 31 + y * 17) % 89 == 0 ? 0.0f : d;
    }
  hf::hw::bilateral_filter_top(in.data(), out.data(), rows, cols, gaussian_delta, e_delta);

  float gs[5];
  for (int i = 0; i < 5; ++i) gs[i] = std::exp(-float((i - r) * (i - r)) / (2 * gaussian_delta * gaussian_delta));
  const FloatExp range{1.0f / (2 * e_delta * e_delta)};
  double sum_rel = 0, max_abs = 0;
  int n = 0, mismatches = 0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      float win[5][5];
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i)
          win[j][i] = in[clamp_i(y + j - r, 0, rows - 1) * cols + clamp_i(x + i - r, 0, cols - 1)];
      const float expect = hf::bilateral_pixel<5>(win, gs, range), got = out[y * cols + x];
      if ((expect > 0) != (got > 0)) {
        ++mismatches;
        continue;
      }
      if (expect <= 0) continue;
      sum_rel += std::fabs(got - expect) / expect;
      max_abs = std::max(max_abs, double(std::fabs(got - expect)));
      ++n;
    }
  const double mean_pct = 100.0 * sum_rel / n;
  std::printf("bilateral_filter_tb: mean rel error %.5f %%, max abs %.3e m, %d validity mismatches, %d pixels\n",
              mean_pct, max_abs, mismatches, n);
  return mean_pct <= 0.03 && max_abs <= 0.1 && mismatches == 0 ? 0 : 1;
}
