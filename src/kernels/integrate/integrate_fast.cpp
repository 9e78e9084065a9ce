// Fast integrate: only the voxels that can project into the image are visited, rows of voxels
// are walked along x (contiguous memory, where ref walks z with a 256 KiB stride) in vectorised
// passes, blocks of 8 rows run in parallel, and the empty-space cache of the fast raycast
// (Volume::occupancy) is kept up to date on the way.
//
// Bit-for-bit equal to ref: a voxel's camera-frame position is ref's float value, obtained the way
// ref obtains it (transform of the z = 0 centre, then + dz once per slice, kept per x in a row
// buffer); every visited voxel runs ref's tests and update (the vectorised pixel pass computes
// what the scalar code does: IEEE division, nothing to contract), except that a voxel more than
// mu behind its depth skips the sdf it would be rejected for (integrate_far_behind); and the
// voxels outside the visited x range of a (y, z) row provably fail ref's tests (pc.z >= 1e-4,
// pixel inside the image, sdf > -mu): the range is a double-precision bound widened by the
// worst-case float error of those positions.
#include <cmath>
#include <string>
#include <vector>

#include "kernels/fast.hpp"
#include "kernels/integrate/integrate_math.hpp"
#include "kernels/raycast/raycast_math.hpp"
#include "kernels/input_checks.hpp"

namespace hf::fast {
namespace {

constexpr int kRows = 8;  // rows of voxels per parallel task: a whole number of sub-bricks
constexpr int kSubBrickShift = BrickOccupancy::kSubShift;
static_assert(kRows % (1 << kSubBrickShift) == 0, "a sub-brick's masks must have a single writer");

/// Half-open range [lo, hi) of voxel x indices; empty when lo >= hi.
struct Span {
  int lo = 0, hi = 0;
  bool empty() const { return lo >= hi; }
};

/// a0 + ay y + az z + b x >= 0 over voxel indices: a linear form of the exact voxel centre.
struct Constraint {
  double a0 = 0, ay = 0, az = 0, b = 0, inv_b = 0;
};

/// The x range of each (y, z) row of voxels that can pass ref's tests, as the intersection of
/// half-lines of linear constraints on the exact camera-frame centre pc(x, y, z) = P0 + x Ex +
/// y Ey + z Ez (world_to_cam applied to ((x, y, z) + 0.5) * voxel size, in double).
struct Frustum {
  Constraint c[6];
  int count = 0;
  int n = 0;

  /// Adds l . pc + l0 >= 0.
  void add(const double (&l)[3], double l0, const double (&P0)[3], const double (&E)[3][3]) {
    Constraint& k = c[count++];
    auto dot = [&](const double (&v)[3]) { return l[0] * v[0] + l[1] * v[1] + l[2] * v[2]; };
    const double ex[3] = {E[0][0], E[1][0], E[2][0]}, ey[3] = {E[0][1], E[1][1], E[2][1]},
                 ez[3] = {E[0][2], E[1][2], E[2][2]};
    k.a0 = dot(P0) + l0;
    k.ay = dot(ey);
    k.az = dot(ez);
    k.b = dot(ex);
    k.inv_b = k.b != 0 ? 1.0 / k.b : 0.0;
  }

  /// The x range of row (y, z) that may pass ref's tests: a superset, widened by one voxel.
  Span row(int y, int z) const {
    double lo = 0, hi = n - 1;
    for (int i = 0; i < count; ++i) {
      const Constraint& k = c[i];
      const double a = k.a0 + k.ay * y + k.az * z;
      if (k.b > 0) {
        lo = std::max(lo, -a * k.inv_b);
      } else if (k.b < 0) {
        hi = std::min(hi, -a * k.inv_b);
      } else if (!(a >= 0)) {
        return {};
      }
    }
    if (!(lo <= hi)) return {};
    return {static_cast<int>(std::max(0.0, std::floor(lo) - 1)),
            static_cast<int>(std::min(static_cast<double>(n), std::ceil(hi) + 2))};
  }
};

/// Per-thread buffers for one row of voxels, sized once per resolution.
struct RowScratch {
  std::vector<float> px, py, pz;  // camera-frame position of voxel x of the current slice (SoA)
  std::vector<int> iu, iv;        // its pixel, iu = -1 when it fails ref's pixel tests
  std::vector<Span> span;         // x range to visit in slice z
  std::vector<Span> needed;       // hull of span[z..n): positions that must still be advanced
  void size_for(int n) {
    if (static_cast<int>(px.size()) != n) {
      px.assign(n, 0);
      py.assign(n, 0);
      pz.assign(n, 0);
      iu.assign(n, -1);
      iv.assign(n, 0);
      span.assign(n, Span{});
      needed.assign(n + 1, Span{});
    }
  }
};

}  // namespace

void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p) {
  check_volume_shape("integrate", vol);
  check_image_shape("integrate", "depth image", depth);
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
  const float* dpix = depth.data.data();
  const long long npix = static_cast<long long>(depth.data.size());
#pragma omp parallel for reduction(max : d_max) reduction(|| : any_depth) schedule(static)
  for (long long i = 0; i < npix; ++i) {
    const float d = dpix[i];
    if (d != 0 && !std::isnan(d)) {
      any_depth = true;
      d_max = std::max(d_max, d);
    }
  }
  if (!any_depth) return;  // every pixel is 0 or NaN: ref updates nothing

  // Worst-case distance between ref's float position (one transform, then up to n float adds of
  // dz) and the exact centre: a full ulp of the largest magnitude per operation, doubled.
  const double delta = 2.0 * (n + 16) * mag * 1.2e-7 + 1e-6;
  // A voxel passing ref's pixel test has fx x + (cx + 1/2) z >= -e z at its float position, e the
  // rounding of u (four float ops on values below coef px: e < 1e-6 coef px); moving to the
  // exact position changes that form by at most its coefficients (< coef) times delta.
  const double fx = K.fx, fy = K.fy, cu = K.cx + 0.5, cv = K.cy + 0.5;
  const double coef = std::fabs(fx) + std::fabs(fy) + std::fabs(K.cx) + std::fabs(K.cy) + max_u + max_v + 2;
  const double margin = coef * delta + (1e-3 + 1e-6 * coef) * mag;
  Frustum fr;
  fr.n = n;
  {
    double P0[3], E[3][3];
    for (int i = 0; i < 3; ++i) {
      P0[i] = world_to_cam.t[i];
      for (int j = 0; j < 3; ++j) {
        P0[i] += world_to_cam.r[i][j] * 0.5 * vs;
        E[i][j] = world_to_cam.r[i][j] * static_cast<double>(vs);
      }
    }
    fr.add({0, 0, 1}, -(1e-4 - delta), P0, E);  // pc.z >= 1e-4
    if (std::isfinite(d_max) && std::isfinite(mu))  // not beyond the deepest pixel + mu
      fr.add({0, 0, -1}, static_cast<double>(d_max) + std::fabs(static_cast<double>(mu)) + delta + 1e-3, P0, E);
    // u >= 0: fx x + (cx + 1/2) z >= 0 (times z > 0), and u <= max_u; the same for v.
    fr.add({fx, 0, cu}, margin, P0, E);
    fr.add({-fx, 0, max_u - cu}, margin, P0, E);
    fr.add({0, fy, cv}, margin, P0, E);
    fr.add({0, -fy, max_v - cv}, margin, P0, E);
  }

  Voxel* voxels = vol.voxels.data();
  BrickOccupancy& occ = vol.occupancy;
  const int ns = (n + (1 << kSubBrickShift) - 1) >> kSubBrickShift;
  // Keep the cache only if it was valid before; a stale one is rescanned by the raycast anyway.
  const bool track_occupancy = occ.masks_valid && occ.sub_bricks == ns &&
                               occ.voxel_masks.size() == static_cast<size_t>(ns) * ns * ns;
  uint8_t* masks = track_occupancy ? occ.voxel_masks.data() : nullptr;
  const int dw = depth.width;
  static thread_local RowScratch scratch;

  // A thread owns a block of kRows rows, so each sub-brick's mask has a single writer. Results do
  // not depend on the thread count: every voxel is computed by itself.
  const int blocks = (n + kRows - 1) / kRows;
#pragma omp parallel for schedule(dynamic, 1)
  for (int block = 0; block < blocks; ++block) {
    RowScratch& s = scratch;
    s.size_for(n);
    float *px = s.px.data(), *py = s.py.data(), *pz = s.pz.data();
    int *iu = s.iu.data(), *iv = s.iv.data();
    for (int y = block * kRows; y < std::min(n, (block + 1) * kRows); ++y) {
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
      for (int x = s.needed[0].lo; x < s.needed[0].hi; ++x) {
        const Vec3f pc = transform(world_to_cam, Vec3f{(x + 0.5f) * vs, (y + 0.5f) * vs, 0.5f * vs});
        px[x] = pc.x, py[x] = pc.y, pz[x] = pc.z;
      }
      for (int z = 0; z < z_end; ++z) {
        Voxel* row = voxels + static_cast<size_t>(z) * n * n + static_cast<size_t>(y) * n;
        const Span sp = s.span[z];
        // ref's tests in two passes over the row: the pixel (vectorised), then the depth lookup
        // and update of the voxels inside the image.
#pragma omp simd
        for (int x = sp.lo; x < sp.hi; ++x) {
          const Vec3f pc{px[x], py[x], pz[x]};
          float u, v;
          integrate_pixel(K.fx, K.fy, K.cx, K.cy, pc, u, v);
          const bool in = !(pc.z < 0.0001f) & (u >= 0) & (u <= max_u) & (v >= 0) & (v <= max_v);
          // Truncate clamped copies (always in range: nothing to speculate), keep them if in.
          const float uc = u > 0 ? (u < max_u ? u : max_u) : 0, vc = v > 0 ? (v < max_v ? v : max_v) : 0;
          iu[x] = in ? static_cast<int>(uc) : -1;
          iv[x] = static_cast<int>(vc);
        }
        uint8_t* mask_row = masks ? masks + (static_cast<size_t>(z >> kSubBrickShift) * ns + (y >> kSubBrickShift)) * ns : nullptr;
        for (int x = sp.lo; x < sp.hi; ++x) {
          if (iu[x] < 0) continue;
          const float d = dpix[static_cast<size_t>(iv[x]) * dw + iu[x]];
          if (d == 0 || integrate_far_behind(d, pz[x], mu)) continue;  // ref would not update it
          Voxel& vox = row[x];
          float tsdf = vox.tsdf_float(), w = vox.weight;
          if (integrate_voxel(tsdf, w, integrate_sdf(d, Vec3f{px[x], py[x], pz[x]}), mu, max_w)) {
            vox.tsdf = Voxel::pack(tsdf);
            vox.weight = static_cast<int16_t>(w);
            if (mask_row && vox.tsdf < kSkipTsdfPacked)
              mask_row[x >> kSubBrickShift] |= static_cast<uint8_t>(brick_subset_bits(x, y, z, kSubBrickShift));
          }
        }
        // ref's pc = pc + dz, for the positions later slices still read.
        const Span nd = s.needed[z + 1];
#pragma omp simd
        for (int x = nd.lo; x < nd.hi; ++x) {
          const Vec3f pc = Vec3f{px[x], py[x], pz[x]} + dz;
          px[x] = pc.x, py[x] = pc.y, pz[x] = pc.z;
        }
      }
    }
  }
  if (track_occupancy) occ.cells_valid = false;
}

}  // namespace hf::fast
