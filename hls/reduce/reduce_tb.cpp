// Vitis testbench of reduce_top (csim_design / cosim_design): 320x240 analytic track results
// (smooth e and J fields, every failure code sprinkled in) summed by the top and by
// reduce_math.hpp in double; the mean relative error of the 32 sums must stay within 1e-4 %
// (the thesis's target is 0.47 %) and the four counts must be exact.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "kernels/reduce/reduce_top.hpp"
#include "kernels/reduce/reduce_math.hpp"

int main() {
  using namespace hf::hw;
  const int cols = 320, rows = 240, n = cols * rows;
  std::vector<TrackWord> in(n);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      TrackWord& w = in[y * cols + x];
      const int k = (x * 7 + y * 3) % 23;
      w.result = k == 0 ? -1 : k == 1 ? -2 : k == 2 ? -3 : k == 3 ? -4 : k == 4 ? -5 : 1;
      w.error = 0.05f * std::sin(0.05f * x) * std::cos(0.07f * y);
      const float nx = 0.3f * std::sin(0.01f * x), ny = 0.2f * std::cos(0.02f * y);
      const float nz = -std::sqrt(1.0f - nx * nx - ny * ny);
      const float px = 0.01f * x - 1.6f, py = 0.01f * y - 1.2f, pz = 2.0f + 0.3f * std::sin(0.03f * (x + y));
      const float J[6] = {nx, ny, nz, py * nz - pz * ny, pz * nx - px * nz, px * ny - py * nx};
      for (int i = 0; i < 6; ++i) w.J[i] = J[i];
    }
  reduce_acc_t sums[32];
  reduce_top(in.data(), sums, n);

  double want[32] = {};
  for (const TrackWord& w : in) hf::reduce_accumulate(want, w.result, w.error, w.J);
  double sum_rel = 0;
  int rel_n = 0, bad_counts = 0;
  for (int k = 0; k < 32; ++k) {
    const double got = sums[k].to_double();
    if (k >= 28) {
      bad_counts += got != want[k];
      continue;
    }
    if (want[k] == 0) continue;
    sum_rel += std::fabs(got - want[k]) / std::fabs(want[k]);
    if (std::getenv("REDUCE_TB_VERBOSE")) std::printf("sum %d: %.12g vs %.12g\n", k, got, want[k]);
    ++rel_n;
  }
  const double mean_pct = 100.0 * sum_rel / rel_n;
  std::printf("reduce_tb: mean rel error %.3e %% over %d sums, %d wrong counts, %.0f inliers\n", mean_pct, rel_n,
              bad_counts, want[28]);
  return mean_pct <= 1e-4 && bad_counts == 0 ? 0 : 1;
}
