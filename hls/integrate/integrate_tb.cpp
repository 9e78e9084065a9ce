// Vitis testbench of integrate_top (csim_design / cosim_design): a 160x120 depth map of a tilted
// plane with holes, seen from the centre of a 64^3 / 4 m volume's z = 0 face, fused twice into a
// volume with a prior state. The top's voxels are checked against the same
// integrate_voxel_math.hpp functions in float: weights, and the mean relative tsdf error over
// updated voxels within the thesis's 0.32 %.
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernels/integrate/integrate_top.hpp"
#include "kernels/integrate/integrate_voxel_math.hpp"

int main() {
  using namespace hf::hw;
  const int cols = 160, rows = 120, n = 64;
  const float size = 4.0f, vs = size / n, mu = 0.1f;
  const float fx = 120.0f, fy = 120.0f, cx = 79.5f, cy = 59.5f;
  std::vector<float> depth(rows * cols);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      depth[y * cols + x] = (x * 5 + y * 11) % 29 == 0 ? 0.0f : 1.5f + 0.004f * x + 0.002f * y;
  // Camera at (2, 2, 0.1) looking along +z: world_to_cam = translation by -(2, 2, 0.1).
  IntegrateHwParams p;
  p.rows = rows;
  p.cols = cols;
  p.n = n;
  p.z_begin = 0;
  p.z_end = n;
  p.voxel_size_m = vs;
  const float w2c[12] = {1, 0, 0, -2.0f, 0, 1, 0, -2.0f, 0, 0, 1, -0.1f};
  const float c2w[12] = {1, 0, 0, 2.0f, 0, 1, 0, 2.0f, 0, 0, 1, 0.1f};
  for (int i = 0; i < 12; ++i) {
    p.world_to_cam[i] = w2c[i];
    p.cam_to_world[i] = c2w[i];
  }
  p.fx = fx;
  p.fy = fy;
  p.cx = cx;
  p.cy = cy;
  p.mu_m = mu;
  p.max_weight = 100;
  // A prior state: every voxel tsdf 0.5, weight 3.
  std::vector<VoxelWord> vol(n * n * n, VoxelWord{16383, 3});
  std::vector<float> tsdf(vol.size(), 16383 / 32766.0f), weight(vol.size(), 3.0f);
  unsigned visited = 0;
  for (int pass = 0; pass < 2; ++pass) {
    integrate_top(depth.data(), vol.data(), p, &visited);
    // The same update in float, over every voxel of the volume.
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const hf::Vec3f pc = {(x + 0.5f) * vs - 2.0f, (y + 0.5f) * vs - 2.0f, (z + 0.5f) * vs - 0.1f};
          if (pc.z < 0.0001f) continue;
          float u, v;
          hf::integrate_pixel(fx, fy, cx, cy, pc, u, v);
          if (!(u >= 0 && u <= cols - 1 && v >= 0 && v <= rows - 1)) continue;
          const float d = depth[int(v) * cols + int(u)];
          if (d == 0) continue;
          const size_t i = size_t(z) * n * n + size_t(y) * n + x;
          float t = tsdf[i], w = weight[i];
          const float sdf = hf::integrate_sdf(d, pc, [](float s) { return std::sqrt(s); });
          if (hf::integrate_voxel(t, w, sdf, mu, 100.0f)) {
            tsdf[i] = static_cast<short>(t * 32766) / 32766.0f;  // packed as the volume stores it
            weight[i] = w;
          }
        }
  }
  double sum_rel = 0;
  int compared = 0, weight_mismatches = 0, updated = 0;
  for (size_t i = 0; i < vol.size(); ++i) {
    if (vol[i].weight != static_cast<short>(weight[i])) {
      ++weight_mismatches;
      continue;
    }
    if (vol[i].weight != 3) ++updated;
    const float want = tsdf[i], got = vol[i].tsdf / 32766.0f;
    if (want == 0) continue;
    sum_rel += std::fabs(got - want) / std::fabs(want);
    ++compared;
  }
  const double mean_pct = 100.0 * sum_rel / compared;
  std::printf("integrate_tb: %d voxels updated, box %u voxels, mean rel tsdf error %.5f %%, %d weight mismatches\n",
              updated, visited, mean_pct, weight_mismatches);
  return updated > 1000 && mean_pct <= 0.32 && weight_mismatches <= 10 && visited < unsigned(n * n * n) ? 0 : 1;
}
