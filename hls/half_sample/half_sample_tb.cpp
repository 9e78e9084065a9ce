// Vitis testbench of half_sample_top (csim_design / cosim_design): an analytic 320x240 depth map
// (a slanted plane, a step, holes) halved by the top and by half_sample_pixel in float; the mean
// relative error must stay within the thesis's 0.01 %.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernels/half_sample/half_sample_top.hpp"
#include "hw/word_pack.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"

int main() {
  using namespace hf::hw;
  const int cols = 320, rows = 240;
  const float e_delta = 0.1f;
  std::vector<float> depth(cols * rows);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const float d = (x + y) % 37 < 18 ? 1.1f + 0.003f * x + 0.0017f * y : 2.9f - 0.002f * x;
      depth[y * cols + x] = (x * 13 + y * 7) % 61 == 0 ? 0.0f : d;
    }
  const int words = half_sample_words(cols);
  std::vector<ap_uint<128> > in(rows * words);
  std::vector<ap_uint<64> > out((rows / 2) * words);
  for (int y = 0; y < rows; ++y)
    for (int w = 0; w < words; ++w) {
      ap_uint<128> word = 0;
      for (int k = 0; k < 4; ++k) set_float_lane(word, k, depth[y * cols + 4 * w + k]);
      in[y * words + w] = word;
    }
  half_sample_top(in.data(), out.data(), rows, words, e_delta);

  double sum_rel = 0, max_abs = 0;
  int n = 0, mismatches = 0;
  for (int y = 0; y < rows / 2; ++y)
    for (int x = 0; x < cols / 2; ++x) {
      float win[2][2];
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) win[j][i] = depth[(2 * y + j) * cols + 2 * x + i];
      const float expect = hf::half_sample_pixel(win, e_delta), got = get_float_lane(out[y * words + x / 2], x % 2);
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
  std::printf("half_sample_tb: mean rel error %.5f %%, max abs %.3e m, %d validity mismatches, %d pixels\n", mean_pct,
              max_abs, mismatches, n);
  return mean_pct <= 0.01 && max_abs <= 1e-4 && mismatches == 0 ? 0 : 1;
}
