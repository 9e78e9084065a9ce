// Vitis testbench of depth2vertex_top (csim_design / cosim_design): an analytic 320x240 depth map
// with holes back-projected by the top and by depth2vertex_pixel in float; the mean relative
// error must stay within the thesis's 0.09 % and a hole must give (0, 0, 0) exactly.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernels/depth2vertex/depth2vertex_top.hpp"
#include "hw/word_pack.hpp"
#include "kernels/depth2vertex/depth2vertex_math.hpp"

int main() {
  using namespace hf::hw;
  const int cols = 320, rows = 240;
  const float fx = 240.6f, fy = 240.0f, cx = 159.75f, cy = 119.75f;
  std::vector<float> depth(cols * rows);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      depth[y * cols + x] = (x * 5 + y * 3) % 41 == 0 ? 0.0f : 0.6f + 0.01f * x + 0.004f * y;
  std::vector<ap_uint<128> > out(cols * rows);
  depth2vertex_top(depth.data(), out.data(), rows, cols, fx, fy, cx, cy);

  double sum_rel = 0, max_abs = 0;
  int n = 0, bad_holes = 0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const hf::Vec3f e = hf::depth2vertex_pixel(depth[y * cols + x], float(x), float(y), 1.0f / fx, 1.0f / fy, cx, cy);
      const hf::Vec3f g = unpack_point(out[y * cols + x]);
      if (depth[y * cols + x] == 0.0f) {
        bad_holes += g.x != 0.0f || g.y != 0.0f || g.z != 0.0f;
        continue;
      }
      const double dx = g.x - e.x, dy = g.y - e.y, dz = g.z - e.z;
      const double err = std::sqrt(dx * dx + dy * dy + dz * dz);
      sum_rel += err / std::sqrt(double(e.x) * e.x + double(e.y) * e.y + double(e.z) * e.z);
      max_abs = std::max(max_abs, err);
      ++n;
    }
  const double mean_pct = 100.0 * sum_rel / n;
  std::printf("depth2vertex_tb: mean rel error %.5f %%, max abs %.3e m, %d holes not (0, 0, 0), %d pixels\n",
              mean_pct, max_abs, bad_holes, n);
  return mean_pct <= 0.09 && max_abs <= 1e-4 && bad_holes == 0 ? 0 : 1;
}
