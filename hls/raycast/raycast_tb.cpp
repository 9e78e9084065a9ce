// Self-contained Vitis testbench of raycast_top (no hf_io, no Eigen): a 64^3 volume over 2 m holding
// the truncated signed distance of a sphere, cast from a camera looking along +z; every hit must
// lie on the analytic sphere and every clear miss must miss. Returns non-zero on a mismatch.
// Builds with our C-simulation headers too (from the repository root, one line):
//   g++ -std=c++17 -O2 -I src -I src/hw/csim -I include hls/raycast/raycast_tb.cpp
//       src/kernels/raycast/raycast_top.cpp -o raycast_tb && ./raycast_tb
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernels/raycast/raycast_top.hpp"

namespace {

constexpr int kRes = 64, kRows = 48, kCols = 64;
constexpr float kSize = 2.0f, kMu = 0.1f;
constexpr double kCx = 1.0, kCy = 1.0, kCz = 1.2, kRadius = 0.4;  // sphere (m)
constexpr float kF = 60.0f, kPx = 31.5f, kPy = 23.5f;              // intrinsics (px)

/// Distance along the ray (o + t d) to the sphere, or -1 for a miss; `margin` shrinks (> 0) or
/// grows (< 0) the sphere.
double sphere_hit(const double o[3], const double d[3], double margin) {
  const double oc[3] = {o[0] - kCx, o[1] - kCy, o[2] - kCz};
  const double r = kRadius - margin;
  const double a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], b = 2 * (oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2]);
  const double c = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - r * r, disc = b * b - 4 * a * c;
  return disc < 0 ? -1 : (-b - std::sqrt(disc)) / (2 * a);
}

}  // namespace

int main() {
  using namespace hf::hw;
  const float voxel = kSize / kRes;
  std::vector<VoxelWord> vol(kRes * kRes * kRes);
  for (int z = 0; z < kRes; ++z)
    for (int y = 0; y < kRes; ++y)
      for (int x = 0; x < kRes; ++x) {
        const double px = (x + 0.5) * voxel - kCx, py = (y + 0.5) * voxel - kCy, pz = (z + 0.5) * voxel - kCz;
        double f = (std::sqrt(px * px + py * py + pz * pz) - kRadius) / kMu;  // > 0 outside (in front)
        f = f > 1 ? 1 : (f < -1 ? -1 : f);
        vol[x + kRes * (y + kRes * z)] = VoxelWord{static_cast<short>(f * 32766.0f), 1};
      }
  // The empty-brick bitmap as the driver builds it: a brick is empty when every voxel its cells
  // read (8 b .. 8 b + 8, clamped) is >= ceil(0.81 x 32766).
  const int nb = kRes / kRaycastBrick;
  std::vector<unsigned> empty((nb * nb * nb + 31) / 32, 0);
  for (int b = 0; b < nb * nb * nb; ++b) {
    const int bx = b % nb, by = (b / nb) % nb, bz = b / (nb * nb);
    bool is_empty = true;
    for (int z = 8 * bz; z <= 8 * bz + 8 && z < kRes; ++z)
      for (int y = 8 * by; y <= 8 * by + 8 && y < kRes; ++y)
        for (int x = 8 * bx; x <= 8 * bx + 8 && x < kRes; ++x) is_empty &= vol[x + kRes * (y + kRes * z)].tsdf >= 26541;
    if (is_empty) empty[b / 32] |= 1u << (b % 32);
  }

  RaycastArgs a{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a.r[i][j] = i == j ? 1.0f : 0.0f;
  a.t[0] = 1.0f;
  a.t[1] = 1.0f;
  a.t[2] = 0.0f;
  a.fx = a.fy = kF;
  a.cx = kPx;
  a.cy = kPy;
  a.size_m = kSize;
  a.voxel_m = voxel;
  a.inv_voxel = 1.0f / voxel;
  a.coarse_m = 0.75f * kMu;
  a.near_m = 0.4f;
  a.far_m = 4.0f;
  a.res = kRes;
  a.rows = kRows;
  a.cols = kCols;
  a.row_begin = 0;
  a.row_end = kRows;
  std::vector<float> vertex(3 * kRows * kCols, 0), normal(3 * kRows * kCols, 0);
  unsigned steps = 0, fetches = 0;
  raycast_top(vol.data(), empty.data(), vertex.data(), normal.data(), a, &steps, &fetches);

  int hits = 0, errors = 0;
  double max_err = 0;
  for (int y = 0; y < kRows; ++y)
    for (int x = 0; x < kCols; ++x) {
      const int i = 3 * (y * kCols + x);
      const double o[3] = {1, 1, 0}, d[3] = {(x - kPx) / kF, (y - kPy) / kF, 1};
      const bool hit = normal[i] != kRaycastInvalidNormal;
      // Rays well inside / outside the silhouette (by 2 voxels) must hit / miss.
      if (!hit && sphere_hit(o, d, 2 * voxel) > 0) ++errors;
      if (hit && sphere_hit(o, d, -2 * voxel) < 0) ++errors;
      if (!hit) continue;
      ++hits;
      // The vertex lies on the ray at depth t (d has z = 1) and on the sphere.
      const double t = vertex[i + 2], exact = sphere_hit(o, d, 0);
      const double err = exact > 0 ? std::fabs(t - exact) : 1.0;
      const double nx = (vertex[i] - kCx) / kRadius, ny = (vertex[i + 1] - kCy) / kRadius, nz = (vertex[i + 2] - kCz) / kRadius;
      const double nerr = std::sqrt((nx - normal[i]) * (nx - normal[i]) + (ny - normal[i + 1]) * (ny - normal[i + 1]) +
                                    (nz - normal[i + 2]) * (nz - normal[i + 2]));
      // Where the ray meets the surface squarely (it hits the sphere shrunk by 2 voxels) the
      // trilinear field's zero set and the linear crossing are within ~1.3 mm of the sphere
      // (measured, ref's method): 3 mm there and a normal within 0.02; grazing rays near the
      // silhouette interpolate across a curved band: 1 cm and 0.2.
      const bool square = sphere_hit(o, d, 2 * voxel) > 0;
      if (square) max_err = err > max_err ? err : max_err;
      if (err > (square ? 3e-3 : 1e-2) || nerr > (square ? 0.02 : 0.2)) {
        if (errors < 5) std::printf("pixel (%d, %d): depth %g vs %g, normal error %g\n", x, y, t, exact, nerr);
        ++errors;
      }
    }
  std::printf("raycast_tb: %d hits of %d rays, max depth error %.2g m (square rays), %u steps, %u brick fetches, %d errors\n",
              hits, kRows * kCols, max_err, steps, fetches, errors);
  return errors == 0 && hits > kRows * kCols / 4 ? 0 : 1;
}
