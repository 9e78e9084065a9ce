// Fast raycast: rows in parallel, and empty-space skipping. The volume is tiled in 8^3-voxel
// bricks (Volume::occupancy); a sample inside a brick of cells that reads no voxel below
// kSkipTsdfPacked is never interpolated (raycast_march_skipping), and runs of such samples cost
// one compare each. Every sample that is interpolated is ref's sample at ref's t, so the maps
// equal ref's bit for bit; only the work differs.
#include <cmath>
#include <limits>
#include <string>

#include "kernels/fast.hpp"
#include "kernels/raycast/raycast_math.hpp"

namespace hf::fast {
namespace {

constexpr int kShift = BrickOccupancy::kShift;
constexpr int kBrick = 1 << kShift;

void check_inputs(const Volume& vol, const RaycastParams& p, int width, int height) {
  const long long n = vol.resolution;
  if (n <= 0 || vol.voxels.size() != static_cast<size_t>(n * n * n))
    throw InputError("raycast: volume of resolution " + std::to_string(n) + " holds " +
                     std::to_string(vol.voxels.size()) + " voxels (needs resolution^3 > 0)");
  if (!(vol.size_m > 0) || !std::isfinite(vol.size_m))
    throw InputError("raycast: volume size " + std::to_string(vol.size_m) + " m must be positive and finite");
  // A zero or NaN step would march forever.
  if (!(p.mu_m > 0) || !std::isfinite(p.mu_m))
    throw InputError("raycast: mu_m " + std::to_string(p.mu_m) + " must be positive and finite");
  if (std::isnan(p.near_m) || std::isnan(p.far_m)) throw InputError("raycast: near_m / far_m must not be NaN");
  if (width < 0 || height < 0) throw InputError("raycast: negative image size");
}

/// Recomputes every brick's voxel mask from the voxels (after writes the cache did not see).
void rescan_masks(const Volume& vol) {
  BrickOccupancy& occ = vol.occupancy;
  const int n = vol.resolution;
  occ.reset(n);
  const int nb = occ.bricks;
  const Voxel* vox = vol.voxels.data();
  uint8_t* masks = occ.voxel_masks.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int bz = 0; bz < nb; ++bz) {  // a thread owns a layer of bricks: no shared writes
    for (int z = bz * kBrick; z < std::min(n, (bz + 1) * kBrick); ++z) {
      for (int y = 0; y < n; ++y) {
        const Voxel* row = vox + static_cast<size_t>(z) * n * n + static_cast<size_t>(y) * n;
        uint8_t* brick_row = masks + (static_cast<size_t>(bz) * nb + (y >> kShift)) * nb;
        for (int bx = 0; bx < nb; ++bx) {
          const int x0 = bx * kBrick, x1 = std::min(n, x0 + kBrick);
          bool any = false;
          for (int x = x0; x < x1; ++x) any |= row[x].tsdf < kSkipTsdfPacked;
          if (!any) continue;
          unsigned bits = 0;
          for (int x = x0; x < x1; ++x)
            if (row[x].tsdf < kSkipTsdfPacked) bits |= brick_subset_bits(x, y, z);
          brick_row[bx] |= static_cast<uint8_t>(bits);
        }
      }
    }
  }
  occ.masks_valid = true;
  occ.cells_valid = false;
}

/// Derives the per-cell-brick flags the march reads from the voxel masks.
void derive_cells(const Volume& vol) {
  BrickOccupancy& occ = vol.occupancy;
  const int nb = occ.bricks;
  const uint8_t* masks = occ.voxel_masks.data();
  uint8_t* cells = occ.cells.data();
  auto mask_at = [&](int i, int j, int k) -> unsigned {
    return masks[(static_cast<size_t>(k) * nb + j) * nb + i];
  };
#pragma omp parallel for schedule(static)
  for (int bz = 0; bz < nb; ++bz)
    for (int by = 0; by < nb; ++by)
      for (int bx = 0; bx < nb; ++bx)
        cells[(static_cast<size_t>(bz) * nb + by) * nb + bx] = cell_brick_occupied(mask_at, nb, bx, by, bz);
  occ.cells_valid = true;
}

void update_occupancy(const Volume& vol) {
  const BrickOccupancy& occ = vol.occupancy;
  const int nb = (vol.resolution + kBrick - 1) >> kShift;
  const size_t count = static_cast<size_t>(nb) * nb * nb;
  if (!occ.masks_valid || occ.bricks != nb || occ.voxel_masks.size() != count) rescan_masks(vol);
  if (!occ.cells_valid || occ.cells.size() != count) derive_cells(vol);
}

/// The ray parameters [t_lo, t_hi) over which origin + t dir stays inside brick (b[0], b[1], b[2])
/// of cells shrunk by 1 % of a voxel on each side, so that samples computed in float there
/// (position error ~1e-4 voxel) fall in that brick. The outer bricks extend to infinity, as the
/// interpolation clamps to the volume.
void brick_interval(const Vec3f& origin, const Vec3f& dir, const int (&b)[3], int nb, float inv_voxel,
                    double& t_lo, double& t_hi) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kMargin = 0.01;  // voxels
  const double o[3] = {origin.x, origin.y, origin.z}, d[3] = {dir.x, dir.y, dir.z};
  const double voxel = 1.0 / inv_voxel;
  t_lo = -kInf;
  t_hi = kInf;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) continue;  // the coordinate stays the current sample's
    // Cells [8b, 8b + 8) have sx = p / voxel - 0.5 in [8b, 8b + 8).
    const double lo = b[a] == 0 ? -kInf : (b[a] * kBrick + 0.5 + kMargin) * voxel;
    const double hi = b[a] == nb - 1 ? kInf : ((b[a] + 1) * kBrick + 0.5 - kMargin) * voxel;
    const double t0 = (lo - o[a]) / d[a], t1 = (hi - o[a]) / d[a];
    t_lo = std::max(t_lo, std::min(t0, t1));
    t_hi = std::min(t_hi, std::max(t0, t1));
  }
}

}  // namespace

void raycast(Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p) {
  check_inputs(vol, p, width, height);
  vertex.resize(width, height);
  normal.resize(width, height);
  update_occupancy(vol);
  const int n = vol.resolution, nb = vol.occupancy.bricks;
  const uint8_t* cells = vol.occupancy.cells.data();
  const Voxel* vox = vol.voxels.data();
  const float voxel = vol.voxel_size_m(), inv_voxel = 1.0f / voxel, max_cell = static_cast<float>(n - 1);
  auto fetch = [vox, n](int x, int y, int z) {
    return vox[static_cast<size_t>(x) + static_cast<size_t>(y) * n + static_cast<size_t>(z) * n * n].tsdf_float();
  };
  auto interp = [&](const Vec3f& q) { return volume_interp(fetch, n, inv_voxel, q); };
  const Rigid<float> T = to_rigid(pose);
  const Vec3f origin{T.t[0], T.t[1], T.t[2]};
#pragma omp parallel for schedule(dynamic, 1)
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      vertex(x, y) = Vec3f{0, 0, 0};
      normal(x, y) = Vec3f{kInvalidNormal, 0, 0};
      const Vec3f dir = rotate(T, Vec3f{(x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.0f});
      float t_near, t_far;
      if (!ray_box(origin, dir, vol.size_m, p.near_m, p.far_m, t_near, t_far)) continue;
      // Samples with t in [t_lo, t_hi) lie in the last empty brick found (none yet).
      double t_lo = 1, t_hi = 0;
      auto far = [&](const Vec3f& q, float t) {
        if (t >= t_lo && t < t_hi) return true;
        // The sample's cell exactly as volume_interp finds it (clamped as its corners are).
        const float s[3] = {q.x * inv_voxel - 0.5f, q.y * inv_voxel - 0.5f, q.z * inv_voxel - 0.5f};
        int b[3];
        for (int a = 0; a < 3; ++a)
          b[a] = static_cast<int>(std::fmin(std::fmax(std::floor(s[a]), 0.0f), max_cell)) >> kShift;
        if (cells[(static_cast<size_t>(b[2]) * nb + b[1]) * nb + b[0]]) return false;
        brick_interval(origin, dir, b, nb, inv_voxel, t_lo, t_hi);
        return true;
      };
      const float t = raycast_march_skipping(interp, far, origin, dir, t_near, t_far, voxel, 0.75f * p.mu_m);
      if (t < 0) continue;
      const Vec3f hit = origin + dir * t;
      const Vec3f g = volume_gradient(fetch, n, inv_voxel, voxel, hit);
      const float len2 = dot(g, g);
      vertex(x, y) = hit;
      if (len2 > 0) normal(x, y) = g * (1.0f / std::sqrt(len2));
    }
  }
}

}  // namespace hf::fast
