#include "kernels/integrate/integrate_saturation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/integrate/integrate_math.hpp"

namespace hf::fast {
namespace {
constexpr int kSaturatedBrickShift = BrickOccupancy::kShift;
constexpr int kSaturatedBrick = 1 << kSaturatedBrickShift;
}  // namespace

FreeSpaceFixedPoints::FreeSpaceFixedPoints(int max_weight) : max_weight_(max_weight), fixed_(1 << 16, 0) {
  const float max_w = static_cast<float>(max_weight);
  for (int t = std::numeric_limits<int16_t>::min(); t <= std::numeric_limits<int16_t>::max(); ++t) {
    Voxel v;
    v.tsdf = static_cast<int16_t>(t);
    float tsdf = v.tsdf_float(), w = max_w;
    // sdf = 2 mu gives f = min(1, 2) = 1: the free-space update, whatever mu > 0 is.
    if (integrate_voxel(tsdf, w, 2.0f, 1.0f, max_w) && Voxel::pack(tsdf) == v.tsdf &&
        static_cast<int16_t>(w) == max_weight)
      fixed_[static_cast<uint16_t>(v.tsdf)] = 1;
  }
}

const FreeSpaceFixedPoints& free_space_fixed_points(int max_weight) {
  static thread_local FreeSpaceFixedPoints table(max_weight);
  if (table.max_weight() != max_weight) table = FreeSpaceFixedPoints(max_weight);
  return table;
}

bool brick_saturated(const Volume& vol, int bx, int by, int bz, const FreeSpaceFixedPoints& fixed,
                     uint16_t& witness) {
  const int n = vol.resolution, x0 = bx * kSaturatedBrick, y0 = by * kSaturatedBrick, z0 = bz * kSaturatedBrick;
  constexpr int kVoxels = kSaturatedBrick * kSaturatedBrick * kSaturatedBrick;
  for (int step = 0; step < kVoxels; ++step) {
    const int k = (witness + step) % kVoxels;
    const int x = x0 + k % kSaturatedBrick, y = y0 + k / kSaturatedBrick % kSaturatedBrick,
              z = z0 + k / (kSaturatedBrick * kSaturatedBrick);
    if (x >= n || y >= n || z >= n) continue;  // a brick cut by the volume's edge
    if (!fixed.voxel_saturated(vol.voxels[vol.index(x, y, z)])) {
      witness = static_cast<uint16_t>(k);
      return false;
    }
  }
  return true;
}

void rescan_saturated(Volume& vol, const FreeSpaceFixedPoints& fixed) {
  SaturatedBricks& sat = vol.saturated;
  const int nb = (vol.resolution + kSaturatedBrick - 1) >> kSaturatedBrickShift;
  sat.bricks = nb;
  sat.flags.assign(static_cast<size_t>(nb) * nb * nb, 0);
  sat.witness.assign(sat.flags.size(), 0);
  uint8_t* flags = sat.flags.data();
  uint16_t* witness = sat.witness.data();
  // Most bricks fail at their first voxel: the scan costs about one cache line per brick.
#pragma omp parallel for collapse(2) schedule(dynamic, 4)
  for (int bz = 0; bz < nb; ++bz)
    for (int by = 0; by < nb; ++by)
      for (int bx = 0; bx < nb; ++bx)
      {
        const size_t b = (static_cast<size_t>(bz) * nb + by) * nb + bx;
        flags[b] = brick_saturated(vol, bx, by, bz, fixed, witness[b]);
      }
  sat.weight = fixed.max_weight();
  sat.valid = true;
}

void DepthTileMinima::build(const Image<float>& depth) {
  const int t = 1 << kShift;
  tiles_x_ = (depth.width + t - 1) >> kShift;
  tiles_y_ = (depth.height + t - 1) >> kShift;
  min_.assign(static_cast<size_t>(tiles_x_) * tiles_y_, INFINITY);
  const int width = depth.width, height = depth.height;
#pragma omp parallel for schedule(static)
  for (int ty = 0; ty < tiles_y_; ++ty) {  // a thread owns a row of tiles
    float* tile_row = &min_[static_cast<size_t>(ty) * tiles_x_];
    for (int v = ty << kShift; v < std::min(height, (ty + 1) << kShift); ++v) {
      const float* row = &depth.data[static_cast<size_t>(v) * width];
      for (int tx = 0; tx < tiles_x_; ++tx) {
        float m = tile_row[tx];
        for (int u = tx << kShift; u < std::min(width, (tx + 1) << kShift); ++u) {
          const float d = row[u];
          // A 0 pixel is skipped by ref; a NaN one fails integrate_voxel's sdf > -mu.
          if (d != 0 && d == d && d < m) m = d;
        }
        tile_row[tx] = m;
      }
    }
  }
}

float DepthTileMinima::min_over(int u0, int v0, int u1, int v1) const {
  float m = INFINITY;
  for (int ty = v0 >> kShift; ty <= (v1 >> kShift); ++ty) {
    const float* row = &min_[static_cast<size_t>(ty) * tiles_x_];
    for (int tx = u0 >> kShift; tx <= (u1 >> kShift); ++tx) m = std::min(m, row[tx]);
  }
  return m;
}

bool FreeSpaceTest::all_free(int x0, int x1, int y0, int y1, int z0, int z1) const {
  // Every float position lies in the hull of the corner centres widened by delta per axis, a
  // polytope whose vertices are corner +- delta; over it (z > 0) x/z and y/z are extreme at a
  // vertex, since a ratio of linear forms with a positive denominator is quasi-linear.
  double a_lo = INFINITY, a_hi = -INFINITY, b_lo = INFINITY, b_hi = -INFINITY, z_hi = -INFINITY;
  const int xs[2] = {x0, x1}, ys[2] = {y0, y1}, zs[2] = {z0, z1};
  for (int corner = 0; corner < 8; ++corner) {
    const double i = xs[corner & 1], j = ys[(corner >> 1) & 1], k = zs[corner >> 2];
    double c[3];
    for (int r = 0; r < 3; ++r) c[r] = P0[r] + i * E[r][0] + j * E[r][1] + k * E[r][2];
    for (int off = 0; off < 8; ++off) {
      const double qx = c[0] + (off & 1 ? delta : -delta), qy = c[1] + (off & 2 ? delta : -delta),
                   qz = c[2] + (off & 4 ? delta : -delta);
      if (!(qz > 1e-3)) return false;  // near or behind the camera: leave it to the per-voxel tests
      a_lo = std::min(a_lo, qx / qz), a_hi = std::max(a_hi, qx / qz);
      b_lo = std::min(b_lo, qy / qz), b_hi = std::max(b_hi, qy / qz);
      z_hi = std::max(z_hi, qz);
    }
  }
  // ref's pixel is trunc(u) for u in [0, width - 1]; one pixel of margin covers the rounding of
  // u's four float operations (far below 1e-3 pixel at these magnitudes).
  const double u_lo = fx * a_lo + cu, u_hi = fx * a_hi + cu, v_lo = fy * b_lo + cv, v_hi = fy * b_hi + cv;
  const double us[2] = {std::min(u_lo, u_hi), std::max(u_lo, u_hi)}, vs[2] = {std::min(v_lo, v_hi), std::max(v_lo, v_hi)};
  if (!(std::isfinite(us[0]) && std::isfinite(us[1]) && std::isfinite(vs[0]) && std::isfinite(vs[1]))) return false;
  const double max_u = width - 1, max_v = height - 1;
  if (us[1] + 1 < 0 || us[0] - 1 > max_u || vs[1] + 1 < 0 || vs[0] - 1 > max_v) return true;  // outside the image
  const int pu0 = static_cast<int>(std::max(0.0, std::floor(us[0] - 1))),
            pu1 = static_cast<int>(std::min(max_u, std::floor(us[1] + 1))),
            pv0 = static_cast<int>(std::max(0.0, std::floor(vs[0] - 1))),
            pv1 = static_cast<int>(std::min(max_v, std::floor(vs[1] + 1)));
  const double d = tiles->min_over(pu0, pv0, pu1, pv1);
  if (d == INFINITY) return true;  // holes only (or infinite depths: sdf = inf, f = 1)
  // fl(D - z) > mu needs D - z > mu by more than the subtraction's rounding; then sdf =
  // fl(fl(D - z) r) >= fl(D - z) > mu (r >= 1), sdf / mu rounds to >= 1 and f = 1.
  return d - z_hi > mu + 1e-5 * (std::fabs(d) + std::fabs(z_hi) + mu) + 1e-6;
}

}  // namespace hf::fast
