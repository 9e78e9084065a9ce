// Host driver of the hw raycast (the ARM's part): builds the empty-brick bitmap the design skips
// with, hands raycast_top the volume in place (its voxels are the DRAM the design reads) and the
// caller's maps as output buffers, and adds the call's counters. The image is split into bands
// of rows run as separate top calls on several threads, as several compute units would: every
// pixel depends on its own ray alone, so the maps are the same for any split (the counters are
// those of that many units, each with its own brick cache).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/raycast/raycast_top.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/raycast/raycast_math.hpp"
#include "kernels/input_checks.hpp"

namespace hf::hw {

namespace {

static_assert(sizeof(VoxelWord) == sizeof(Voxel) && offsetof(VoxelWord, tsdf) == offsetof(Voxel, tsdf),
              "VoxelWord must mirror Voxel");
static_assert(sizeof(Vec3f) == 3 * sizeof(float), "the maps are read as 3 floats per pixel");
static_assert(kRaycastInvalidNormal == kInvalidNormal, "the design's invalid normal is kernels.hpp's");

/// Compute units (row bands) per call.
constexpr int kBands = 2;

/// One bit per brick of 8^3 trilinear cells (bit b % 32 of word b / 32, b = bx + nb (by + nb bz)),
/// set when every voxel the brick's cells read (voxels [8 b, 8 b + 8] per axis, clamped) has a
/// packed tsdf >= kSkipTsdfPacked. In a system, integrate would keep it as it writes the bricks;
/// here it is rebuilt from the voxels on every call.
std::vector<unsigned> empty_bricks(const Volume& vol) {
  const int n = vol.resolution, nb = (n + kRaycastBrick - 1) / kRaycastBrick;
  const size_t bricks = static_cast<size_t>(nb) * nb * nb;
  std::vector<unsigned char> occupied(bricks, 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int bz = 0; bz < nb; ++bz) {  // a thread owns a slab of bricks: no shared writes
    const int z1 = std::min(kRaycastBrick * bz + kRaycastBrick, n - 1);
    for (int z = kRaycastBrick * bz; z <= z1; ++z) {
      for (int y = 0; y < n; ++y) {
        const Voxel* row = vol.voxels.data() + vol.index(0, y, z);
        // Voxel y is read by the cells y - 1 and y, so by bricks (y - 1) / 8 and y / 8.
        const int by0 = y > 0 ? (y - 1) / kRaycastBrick : 0, by1 = std::min(y / kRaycastBrick, nb - 1);
        for (int x = 0; x < n; ++x) {
          if (row[x].tsdf >= kSkipTsdfPacked) continue;
          const int bx0 = x > 0 ? (x - 1) / kRaycastBrick : 0, bx1 = std::min(x / kRaycastBrick, nb - 1);
          for (int by = by0; by <= by1; ++by)
            for (int bx = bx0; bx <= bx1; ++bx) occupied[(static_cast<size_t>(bz) * nb + by) * nb + bx] = 1;
        }
      }
    }
  }
  std::vector<unsigned> bits((bricks + 31) / 32, 0);
  for (size_t b = 0; b < bricks; ++b)
    if (!occupied[b]) bits[b / 32] |= 1u << (b % 32);
  return bits;
}

}  // namespace

void raycast(HwContext& ctx, Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p) {
  check_volume_shape("hw raycast", vol);
  check_max("raycast", "width", width, kRaycastMaxCols);
  check_max("raycast", "height", height, kRaycastMaxRows);
  check_max("raycast", "volume resolution", vol.resolution, kRaycastMaxRes);
  // A zero or NaN step would march forever (ref would hang).
  if (!(p.mu_m > 0) || !(vol.size_m > 0))
    throw InputError("hw raycast: mu_m and the volume size must be positive");
  ++ctx.counters.calls[static_cast<int>(Kernel::raycast)];
  vertex.resize(width, height);
  normal.resize(width, height);
  if (width == 0 || height == 0) return;

  const std::vector<unsigned> empty = empty_bricks(vol);
  const Rigid<float> T = to_rigid(pose);
  RaycastArgs a{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a.r[i][j] = T.r[i][j];
    a.t[i] = T.t[i];
  }
  a.fx = K.fx;
  a.fy = K.fy;
  a.cx = K.cx;
  a.cy = K.cy;
  a.size_m = vol.size_m;
  a.voxel_m = vol.voxel_size_m();  // ref's values, computed the same way
  a.inv_voxel = 1.0f / a.voxel_m;
  a.coarse_m = 0.75f * p.mu_m;
  a.near_m = p.near_m;
  a.far_m = p.far_m;
  a.res = vol.resolution;
  a.rows = height;
  a.cols = width;

  const VoxelWord* voxels = reinterpret_cast<const VoxelWord*>(vol.voxels.data());
  float* v_out = reinterpret_cast<float*>(vertex.data.data());
  float* n_out = reinterpret_cast<float*>(normal.data.data());
  const int bands = height < kBands ? 1 : kBands;
  std::vector<unsigned> steps(bands, 0), fetches(bands, 0);
  StreamHygiene h("raycast");
  run_compute_units(bands, [&](int b) {
    RaycastArgs band = a;
    band.row_begin = height * b / bands;
    band.row_end = height * (b + 1) / bands;
    raycast_top(voxels, empty.data(), v_out, n_out, band, &steps[b], &fetches[b]);
  });
  h.check();
  for (int b = 0; b < bands; ++b) {
    ctx.counters.raycast_steps += steps[b];
    ctx.counters.raycast_brick_fetches += fetches[b];
  }
}

}  // namespace hf::hw
