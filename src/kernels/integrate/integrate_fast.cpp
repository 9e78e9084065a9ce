// Fast integrate: only the voxels that can project into the image are visited, rows of voxels
// are walked along x (contiguous memory, ref walks z with a 256 KiB stride), blocks of 8 rows
// run in parallel, and the empty-space cache of the fast raycast (Volume::occupancy) is kept up
// to date on the way.
//
// Bit-for-bit equal to ref: a voxel's camera-frame position is ref's float value, obtained the way
// ref obtains it (transform of the z = 0 centre, then + dz once per slice, kept per x in a row
// buffer), and the voxels outside the visited x range of a (y, z) row provably fail ref's own
// tests (pc.z >= 1e-4, pixel inside the image, sdf > -mu); the range is a double-precision bound
// widened by the worst-case float error of those positions, and every visited voxel still runs
// ref's tests.
#include <cmath>
#include <string>
#include <vector>

#include "kernels/fast.hpp"
#include "kernels/integrate/integrate_math.hpp"
#include "kernels/raycast/raycast_math.hpp"

namespace hf::fast {
namespace {

constexpr int kShift = BrickOccupancy::kShift;
constexpr int kBrick = 1 << kShift;

/// Half-open range [lo, hi) of voxel x indices; empty when lo >= hi.
struct Span {
  int lo = 0, hi = 0;
  bool empty() const { return lo >= hi; }
};

/// Bounds x in [lo, hi] (doubles) to where a + b x >= 0.
inline void keep_nonnegative(double a, double b, double& lo, double& hi) {
  if (b > 0) {
    lo = std::max(lo, -a / b);
  } else if (b < 0) {
    hi = std::min(hi, -a / b);
  } else if (!(a >= 0)) {
    hi = -1;
    lo = 1;
  }
}

/// Everything a (y, z) row needs to bound the x range that can pass ref's tests.
struct Frustum {
  double r[3][3], t[3];  // world_to_cam in double (the float matrix's exact values)
  double vs;             // voxel size
  double fx, fy, cx, cy, max_u, max_v;
  double z_min, z_max;   // camera-frame depth range a voxel must lie in (already widened)
  double margin;         // widening of the pixel constraints, in pixel * metre units
  bool z_max_finite;
  int n;

  /// Voxel x range of row (y, z) that may pass ref's tests (a superset, widened by one voxel).
  Span row(int y, int z) const {
    // pc(x) = A + x E exactly, for the exact voxel centres.
    const double wy = (y + 0.5) * vs, wz = (z + 0.5) * vs, wx = 0.5 * vs;
    double A[3], E[3];
    for (int i = 0; i < 3; ++i) {
      A[i] = r[i][0] * wx + r[i][1] * wy + r[i][2] * wz + t[i];
      E[i] = r[i][0] * vs;
    }
    double lo = 0, hi = n - 1;
    keep_nonnegative(A[2] - z_min, E[2], lo, hi);                       // pc.z >= 1e-4
    if (z_max_finite) keep_nonnegative(z_max - A[2], -E[2], lo, hi);    // not beyond depth + mu
    // u >= 0: fx x + (cx + 1/2) z >= 0 (times z > 0), and u <= max_u; the same for v.
    const double cu = cx + 0.5, cv = cy + 0.5;
    keep_nonnegative(fx * A[0] + cu * A[2] + margin, fx * E[0] + cu * E[2], lo, hi);
    keep_nonnegative(max_u * A[2] - fx * A[0] - cu * A[2] + margin, max_u * E[2] - fx * E[0] - cu * E[2], lo, hi);
    keep_nonnegative(fy * A[1] + cv * A[2] + margin, fy * E[1] + cv * E[2], lo, hi);
    keep_nonnegative(max_v * A[2] - fy * A[1] - cv * A[2] + margin, max_v * E[2] - fy * E[1] - cv * E[2], lo, hi);
    if (!(lo <= hi)) return {};
    Span s;
    s.lo = static_cast<int>(std::max(0.0, std::floor(lo) - 1));
    s.hi = static_cast<int>(std::min(static_cast<double>(n), std::ceil(hi) + 2));
    return s;
  }
};

/// Per-thread buffers for one row of voxels, sized once per resolution.
struct RowScratch {
  std::vector<Vec3f> pc;     // camera-frame position of voxel x of the current slice
  std::vector<Span> span;    // x range to visit in slice z
  std::vector<Span> needed;  // hull of span[z..n): positions that must still be advanced
  void size_for(int n) {
    if (static_cast<int>(pc.size()) != n) {
      pc.assign(n, Vec3f{0, 0, 0});
      span.assign(n, Span{});
      needed.assign(n + 1, Span{});
    }
  }
};

}  // namespace

void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p) {
  const long long n3 = static_cast<long long>(vol.resolution) * vol.resolution * vol.resolution;
  if (vol.resolution <= 0 || vol.voxels.size() != static_cast<size_t>(n3))
    throw InputError("integrate: volume of resolution " + std::to_string(vol.resolution) + " holds " +
                     std::to_string(vol.voxels.size()) + " voxels (needs resolution^3 > 0)");
  if (depth.data.size() != static_cast<size_t>(depth.width) * static_cast<size_t>(depth.height) ||
      depth.width < 0 || depth.height < 0)
    throw InputError("integrate: depth image " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                     " holds " + std::to_string(depth.data.size()) + " pixels");
  const int n = vol.resolution;
  const float vs = vol.voxel_size_m();
  const Rigid<float> world_to_cam = to_rigid(Pose(pose.inverse()));
  const Vec3f dz = rotate(world_to_cam, Vec3f{0, 0, vs});
  const float max_u = static_cast<float>(depth.width - 1), max_v = static_cast<float>(depth.height - 1);
  const float mu = p.mu_m, max_w = static_cast<float>(p.max_weight);
  if (depth.empty()) return;  // ref's pixel test fails everywhere

  // A non-finite pose gives every voxel a non-finite position, which ref's tests all reject.
  double mag = 0;  // bound on |pc| components over the volume
  for (int i = 0; i < 3; ++i) {
    double row = std::fabs(world_to_cam.t[i]);
    for (int j = 0; j < 3; ++j) {
      if (!std::isfinite(world_to_cam.r[i][j])) return;
      row += std::fabs(world_to_cam.r[i][j]) * (static_cast<double>(n) + 1) * vs;
    }
    if (!std::isfinite(world_to_cam.t[i])) return;
    mag = std::max(mag, row);
  }

  // Deepest measurement: a voxel deeper than it by more than mu has sdf <= D - z < -mu for every
  // pixel (the ray factor is >= 1), so ref leaves it untouched. NaN pixels never update anything.
  float d_max = -INFINITY;
  bool any_depth = false;
  const float* dd = depth.data.data();
  const long long npix = static_cast<long long>(depth.data.size());
#pragma omp parallel for reduction(max : d_max) reduction(|| : any_depth) schedule(static)
  for (long long i = 0; i < npix; ++i) {
    const float d = dd[i];
    if (d != 0 && !std::isnan(d)) {
      any_depth = true;
      d_max = std::max(d_max, d);
    }
  }
  if (!any_depth) return;  // every pixel is 0 or NaN: ref updates nothing

  Frustum fr;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) fr.r[i][j] = world_to_cam.r[i][j];
    fr.t[i] = world_to_cam.t[i];
  }
  fr.vs = vs;
  fr.fx = K.fx, fr.fy = K.fy, fr.cx = K.cx, fr.cy = K.cy, fr.max_u = max_u, fr.max_v = max_v;
  fr.n = n;
  // Worst-case distance between ref's float position (one transform, then up to n float adds of
  // dz) and the exact centre: a full ulp of the largest magnitude per operation, doubled.
  const double delta = 2.0 * (n + 16) * mag * 1.2e-7 + 1e-6;
  fr.z_min = 1e-4 - delta;
  fr.z_max_finite = std::isfinite(d_max) && std::isfinite(mu);
  fr.z_max = static_cast<double>(d_max) + std::fabs(static_cast<double>(mu)) + delta + 1e-3;
  // A voxel passing ref's pixel test has fx x + (cx + 1/2) z >= -|error of u| z at its float
  // position (error < 1e-3 px); moving to the exact position changes that form by at most its
  // coefficients times delta.
  const double coef = std::fabs(fr.fx) + std::fabs(fr.fy) + std::fabs(fr.cx) + std::fabs(fr.cy) + max_u + max_v + 2;
  fr.margin = coef * delta + 1e-3 * mag;

  Voxel* voxels = vol.voxels.data();
  BrickOccupancy& occ = vol.occupancy;
  const int nb = (n + kBrick - 1) >> kShift;
  // Keep the cache only if it was valid before; a stale one is rescanned by the raycast anyway.
  const bool track_occupancy = occ.masks_valid && occ.bricks == nb &&
                               occ.voxel_masks.size() == static_cast<size_t>(nb) * nb * nb;
  uint8_t* masks = track_occupancy ? occ.voxel_masks.data() : nullptr;
  const float* dpix = depth.data.data();
  const int dw = depth.width;
  static thread_local RowScratch scratch;

  // A thread owns a block of 8 rows (one brick row in y), so brick masks have a single writer.
#pragma omp parallel for schedule(dynamic, 1)
  for (int by = 0; by < nb; ++by) {
    RowScratch& s = scratch;
    s.size_for(n);
    for (int y = by * kBrick; y < std::min(n, (by + 1) * kBrick); ++y) {
      int z_end = 0;
      for (int z = 0; z < n; ++z) {
        s.span[z] = fr.row(y, z);
        if (!s.span[z].empty()) z_end = z + 1;
      }
      if (z_end == 0) continue;
      // needed[z]: hull of span[z..z_end), the x whose position must be carried to slice z.
      s.needed[z_end] = Span{n, 0};
      for (int z = z_end - 1; z >= 0; --z) {
        const Span a = s.span[z], b = s.needed[z + 1];
        s.needed[z] = a.empty() ? b : Span{std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
      }
      for (int x = s.needed[0].lo; x < s.needed[0].hi; ++x)
        s.pc[x] = transform(world_to_cam, Vec3f{(x + 0.5f) * vs, (y + 0.5f) * vs, 0.5f * vs});
      for (int z = 0; z < z_end; ++z) {
        Voxel* row = voxels + static_cast<size_t>(z) * n * n + static_cast<size_t>(y) * n;
        uint8_t* mask_row = masks ? masks + (static_cast<size_t>(z >> kShift) * nb + by) * nb : nullptr;
        const Span sp = s.span[z];
        for (int x = sp.lo; x < sp.hi; ++x) {
          // ref's tests and update, on ref's float position.
          const Vec3f pc = s.pc[x];
          if (pc.z < 0.0001f) continue;
          float u, v;
          integrate_pixel(K.fx, K.fy, K.cx, K.cy, pc, u, v);
          if (!(u >= 0 && u <= max_u && v >= 0 && v <= max_v)) continue;
          const float d = dpix[static_cast<size_t>(static_cast<int>(v)) * dw + static_cast<int>(u)];
          if (d == 0) continue;
          Voxel& vox = row[x];
          float tsdf = vox.tsdf_float(), w = vox.weight;
          if (integrate_voxel(tsdf, w, integrate_sdf(d, pc), mu, max_w)) {
            vox.tsdf = Voxel::pack(tsdf);
            vox.weight = static_cast<int16_t>(w);
            if (mask_row && vox.tsdf < kSkipTsdfPacked) mask_row[x >> kShift] |= brick_subset_bits(x, y, z);
          }
        }
        // ref's pc = pc + dz, for the positions later slices still read.
        const Span nd = s.needed[z + 1];
        Vec3f* pcs = s.pc.data();
        for (int x = nd.lo; x < nd.hi; ++x) pcs[x] = pcs[x] + dz;
      }
    }
  }
  if (track_occupancy) occ.cells_valid = false;
}

}  // namespace hf::fast
