// Fast raycast: rows in parallel, and empty-space skipping. Volume::occupancy says which blocks
// of trilinear cells may read a voxel below kSkipTsdfPacked (4^3 sub-bricks) and, per 8^3 brick,
// how many bricks away the nearest such block is. A sample in an empty region is never
// interpolated (raycast_march_skipping), and the march jumps over the whole empty cube of bricks
// around it in a few float operations. Every sample that is interpolated is ref's sample at
// ref's t, computed with SSE4.1 by ref's own operations (raycast_simd.hpp), so the maps equal
// ref's bit for bit; only the work differs.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "kernels/fast.hpp"
#include "kernels/raycast/raycast_math.hpp"
#include "kernels/raycast/raycast_simd.hpp"
#include "kernels/input_checks.hpp"

namespace hf::fast {
namespace {

constexpr int kShift = BrickOccupancy::kShift, kSubShift = BrickOccupancy::kSubShift;
constexpr int kSub = 1 << kSubShift;
constexpr double kInf = std::numeric_limits<double>::infinity();

void check_inputs(const Volume& vol, const RaycastParams& p, int width, int height) {
  check_volume_shape("raycast", vol);
  if (!(vol.size_m > 0) || !std::isfinite(vol.size_m))
    throw InputError("raycast: volume size " + std::to_string(vol.size_m) + " m must be positive and finite");
  // A zero or NaN step would march forever (ref would hang).
  if (!(p.mu_m > 0) || !std::isfinite(p.mu_m))
    throw InputError("raycast: mu_m " + std::to_string(p.mu_m) + " must be positive and finite");
  if (std::isnan(p.near_m) || std::isnan(p.far_m)) throw InputError("raycast: near_m / far_m must not be NaN");
  if (width < 0 || height < 0) throw InputError("raycast: negative image size");
}

/// A ray's t stays below min(far, the box's exit), and the box's exit is below |origin| + 2 size
/// (dir has camera z = 1, so |dir| >= 1); a step under a float ulp there would never advance
/// (ref would march forever too).
void check_steps(const Vec3f& origin, float size, float voxel, float coarse, float far) {
  const float max_t = std::fmin(std::fabs(far), std::sqrt(dot(origin, origin)) + 2 * size);
  if (!(std::fmin(voxel, coarse) > max_t * 2.4e-7f))
    throw InputError("raycast: steps (voxel " + std::to_string(voxel) + " m, 0.75 mu " + std::to_string(coarse) +
                     " m) too small to advance a ray " + std::to_string(max_t) + " m long in float");
}

/// Recomputes every sub-brick's voxel mask from the voxels (after writes the cache did not see).
void rescan_masks(const Volume& vol) {
  BrickOccupancy& occ = vol.occupancy;
  const int n = vol.resolution;
  occ.reset(n);
  const int ns = occ.sub_bricks;
  const Voxel* vox = vol.voxels.data();
  uint8_t* masks = occ.voxel_masks.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int sz = 0; sz < ns; ++sz) {  // a thread owns a layer of sub-bricks: no shared writes
    for (int z = sz * kSub; z < std::min(n, (sz + 1) * kSub); ++z) {
      for (int y = 0; y < n; ++y) {
        const Voxel* row = vox + static_cast<size_t>(z) * n * n + static_cast<size_t>(y) * n;
        uint8_t* mask_row = masks + (static_cast<size_t>(sz) * ns + (y >> kSubShift)) * ns;
        for (int sx = 0; sx < ns; ++sx) {
          const int x0 = sx * kSub, x1 = std::min(n, x0 + kSub);
          bool any = false;
          for (int x = x0; x < x1; ++x) any |= row[x].tsdf < kSkipTsdfPacked;
          if (!any) continue;
          unsigned bits = 0;
          for (int x = x0; x < x1; ++x)
            if (row[x].tsdf < kSkipTsdfPacked) bits |= brick_subset_bits(x, y, z, kSubShift);
          mask_row[sx] |= static_cast<uint8_t>(bits);
        }
      }
    }
  }
  occ.masks_valid = true;
  occ.cells_valid = false;
}

/// Derives what the march reads from the voxel masks: which sub-bricks of cells may read a
/// voxel below kSkipTsdfPacked (sub_cells), and per brick the Chebyshev distance to the nearest
/// brick holding one (distance), so that every brick less than that distance away is empty.
void derive_cells(const Volume& vol) {
  BrickOccupancy& occ = vol.occupancy;
  const int nb = occ.bricks, ns = occ.sub_bricks;
  const uint8_t* masks = occ.voxel_masks.data();
  uint8_t* sub = occ.sub_cells.data();
  uint8_t* dist = occ.distance.data();
  auto at = [nb](int i, int j, int k) { return (static_cast<size_t>(k) * nb + j) * nb + i; };
  // Sub-bricks of cells, a row at a time so that it vectorises; missing neighbours are zeros.
  static thread_local std::vector<uint8_t> occupied, zero;
  occupied.resize(static_cast<size_t>(ns) * ns * ns);
  zero.assign(ns + 1, 0);
  uint8_t* sub_occ = occupied.data();
  const uint8_t* zeros = zero.data();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < ns; ++k) {
    for (int j = 0; j < ns; ++j) {
      auto row = [&](int jj, int kk) { return jj < ns && kk < ns ? masks + (static_cast<size_t>(kk) * ns + jj) * ns : zeros; };
      const uint8_t *r00 = row(j, k), *r01 = row(j + 1, k), *r10 = row(j, k + 1), *r11 = row(j + 1, k + 1);
      uint8_t* out = sub_occ + (static_cast<size_t>(k) * ns + j) * ns;
#pragma omp simd
      for (int i = 0; i < ns - 1; ++i)
        out[i] = cell_block_occupied(r00[i], r00[i + 1], r01[i], r01[i + 1], r10[i], r10[i + 1], r11[i], r11[i + 1]);
      const int i = ns - 1;  // no +x neighbour
      out[i] = cell_block_occupied(r00[i], 0, r01[i], 0, r10[i], 0, r11[i], 0);
    }
  }
  // Per brick: its sub-bricks' bits, then along x the 1D distance to the nearest occupied brick.
#pragma omp parallel for schedule(static)
  for (int bz = 0; bz < nb; ++bz) {
    for (int by = 0; by < nb; ++by) {
      // Bit dx + 2 dy + 4 dz from sub-brick (2 bx + dx, 2 by + dy, 2 bz + dz); missing ones are 0.
      auto row = [&](int dy, int dz) {
        const int j = 2 * by + dy, k = 2 * bz + dz;
        return j < ns && k < ns ? sub_occ + (static_cast<size_t>(k) * ns + j) * ns : zeros;
      };
      const uint8_t *r00 = row(0, 0), *r10 = row(1, 0), *r01 = row(0, 1), *r11 = row(1, 1);
      for (int bx = 0; bx < nb; ++bx) {
        const int i = 2 * bx, i1 = std::min(2 * bx + 1, ns);  // index ns reads a zero (padding)
        auto at_i1 = [&](const uint8_t* r) { return i1 < ns ? r[i1] : 0; };
        sub[at(bx, by, bz)] = static_cast<uint8_t>(r00[i] | at_i1(r00) << 1 | r10[i] << 2 | at_i1(r10) << 3 |
                                                   r01[i] << 4 | at_i1(r01) << 5 | r11[i] << 6 | at_i1(r11) << 7);
      }
      uint8_t* line = dist + at(0, by, bz);
      const uint8_t* sub_line = sub + at(0, by, bz);
      int d = 255;
      for (int bx = 0; bx < nb; ++bx) {
        d = sub_line[bx] ? 0 : std::min(d + 1, 255);
        line[bx] = static_cast<uint8_t>(d);
      }
      d = 255;
      for (int bx = nb - 1; bx >= 0; --bx) {
        d = std::min(d + 1, static_cast<int>(line[bx]));
        line[bx] = static_cast<uint8_t>(d);
      }
    }
  }
  // The L-infinity distance transform is separable: after x, d(x, y, z) = min_y' max(|y - y'|,
  // d(x, y', z)) along y (into tmp), then the same along z (back); x is the contiguous axis.
  static thread_local std::vector<uint8_t> tmp;
  tmp.resize(occ.distance.size());
  auto min_max_pass = [nb](const uint8_t* in, uint8_t* out, size_t stride_line, size_t stride_other) {
#pragma omp parallel for schedule(static)
    for (int o = 0; o < nb; ++o) {
      for (int l = 0; l < nb; ++l) {
        uint8_t* dst = out + o * stride_other + l * stride_line;
        // l2 = l gives d <= in(l), so a line l2 at least max_bx in(l) away cannot lower any d.
        const uint8_t* own = in + o * stride_other + l * stride_line;
        int reach = 0;
        for (int bx = 0; bx < nb; ++bx) {
          dst[bx] = own[bx];
          reach = std::max(reach, static_cast<int>(own[bx]));
        }
        for (int l2 = std::max(0, l - reach + 1); l2 < std::min(nb, l + reach); ++l2) {
          const uint8_t* src = in + o * stride_other + l2 * stride_line;
          const uint8_t gap = static_cast<uint8_t>(std::min(std::abs(l - l2), 255));
#pragma omp simd
          for (int bx = 0; bx < nb; ++bx) dst[bx] = std::min(dst[bx], std::max(gap, src[bx]));
        }
      }
    }
  };
  const size_t row = nb, slice = static_cast<size_t>(nb) * nb;
  min_max_pass(dist, tmp.data(), row, slice);  // lines along y, one per (x, z)
  min_max_pass(tmp.data(), dist, slice, row);  // lines along z, one per (x, y)
  occ.cells_valid = true;
}

void update_occupancy(const Volume& vol) {
  const BrickOccupancy& occ = vol.occupancy;
  const int n = vol.resolution;
  const int nb = (n + (1 << kShift) - 1) >> kShift, ns = (n + kSub - 1) >> kSubShift;
  const size_t bricks = static_cast<size_t>(nb) * nb * nb, subs = static_cast<size_t>(ns) * ns * ns;
  if (!occ.masks_valid || occ.bricks != nb || occ.sub_bricks != ns || occ.voxel_masks.size() != subs ||
      occ.sub_cells.size() != bricks || occ.distance.size() != bricks)
    rescan_masks(vol);
  if (!occ.cells_valid) derive_cells(vol);
}

/// One axis of a ray, for the parameter interval over which it stays inside a range of cells.
/// A sample at t has cell coordinate sx = p / voxel - 0.5 with p = o + t d, so the face sx = c
/// is crossed at t = c k1 + k0 (k1 = voxel / d, k0 = (voxel / 2 - o) / d). Faces are pulled
/// inwards by 1 % of a voxel (km), so that samples computed in float inside the interval
/// (position error ~1e-4 voxel) fall inside the range.
struct RayAxis {
  double k0 = 0, k1 = 0, km = 0;
  bool moves = false, up = false;  // d != 0 (else the coordinate stays the sample's), d > 0

  RayAxis(float o, float d, double voxel) {
    constexpr double kMargin = 0.01;  // voxels
    moves = d != 0;
    if (!moves) return;
    up = d > 0;
    const double inv = 1.0 / d;
    k1 = voxel * inv;
    k0 = (0.5 * voxel - o) * inv;
    km = kMargin * std::fabs(k1);
  }
  /// Narrows [t_lo, t_hi) to where the cell coordinate lies in [lo, hi); a side whose block is
  /// the outermost extends to infinity (the interpolation clamps to the volume).
  void narrow(int lo, int hi, bool lo_outer, bool hi_outer, double& t_lo, double& t_hi) const {
    if (!moves) return;
    const double t_in = (up ? lo_outer : hi_outer) ? -kInf : (up ? lo : hi) * k1 + k0 + km;
    const double t_out = (up ? hi_outer : lo_outer) ? kInf : (up ? hi : lo) * k1 + k0 - km;
    t_lo = std::max(t_lo, t_in);
    t_hi = std::min(t_hi, t_out);
  }
};

/// Per 8x8-pixel tile of the image, a ray parameter below which no sample of any ray through the
/// tile lies in a brick of cells that may read a voxel near a surface (occupancy distance 0): the
/// occupied sub-bricks' boxes, seen from the camera, projected and z-buffered by their nearest depth.
/// A ray's parameter is its sample's camera depth (the direction has camera z = 1), so every
/// sample with t below its tile's bound lies outside all those bricks and is vouched for. Boxes
/// are the positions whose (clamped) cell lies in the brick, widened by 1 % of a voxel; bounds
/// are lowered by 1e-4 m + 1e-5 t, far more than the float error of a sample's position.
class TileBounds {
 public:
  static constexpr int kTile = 8;

  /// Fills the bounds for a width x height image seen from `pose` with intrinsics K.
  void build(const Volume& vol, const Intrinsics& K, const Pose& pose, int width, int height, float near_m) {
    tw_ = (width + kTile - 1) / kTile;
    th_ = (height + kTile - 1) / kTile;
    bound_.assign(static_cast<size_t>(tw_) * th_, kInf);
    const BrickOccupancy& occ = vol.occupancy;
    const int nb = occ.bricks, n = vol.resolution;
    const double v = static_cast<double>(vol.size_m) / n;
    const Eigen::Matrix4d to_cam = pose.cast<double>().inverse();
    const Eigen::Matrix3d R = to_cam.topLeftCorner<3, 3>(), A = R.cwiseAbs();
    const Eigen::Vector3d t = to_cam.topRightCorner<3, 1>();
    if (!R.allFinite() || !t.allFinite()) return;  // no bounds: every ray marches as before
    // Sub-brick s of cells covers positions [(4 s + 1/2) v, (4 s + 4 + 1/2) v) per axis, and the
    // outermost ones also what the cell index clamps to them (up to the volume's faces).
    const int ns = occ.sub_bricks;
    auto lo_edge = [&](int s) { return s == 0 ? -0.01 * v : (kSub * s + 0.49) * v; };
    auto hi_edge = [&](int s) { return s >= ns - 1 ? (n + 0.01) * v : (kSub * s + kSub + 0.51) * v; };
    for (int bz = 0; bz < nb; ++bz) {
      for (int by = 0; by < nb; ++by) {
        const size_t row = (static_cast<size_t>(bz) * nb + by) * nb;
        for (int bx = 0; bx < nb; ++bx) {
          if (occ.distance[row + bx] != 0) continue;
          for (unsigned bits = occ.sub_cells[row + bx]; bits; bits &= bits - 1) {
            const int k = __builtin_ctz(bits);
            const int sx = 2 * bx + (k & 1), sy = 2 * by + (k >> 1 & 1), sz = 2 * bz + (k >> 2 & 1);
            rasterize(Eigen::Vector3d(lo_edge(sx), lo_edge(sy), lo_edge(sz)),
                      Eigen::Vector3d(hi_edge(sx), hi_edge(sy), hi_edge(sz)), R, A, t, K, width, height, near_m);
          }
        }
      }
    }
  }

  /// Lowers the bounds of the tiles the box [lo, hi] (volume metres) may cover to its nearest
  /// camera depth; R, A = |R|, t: the world-to-camera transform.
  void rasterize(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Matrix3d& R,
                 const Eigen::Matrix3d& A, const Eigen::Vector3d& t, const Intrinsics& K, int width, int height,
                 float near_m) {
    const Eigen::Vector3d c = R * (0.5 * (lo + hi)) + t, h = A * (0.5 * (hi - lo));
    const double z0 = c.z() - h.z(), z1 = c.z() + h.z();
    if (z1 < 0.5 * near_m) return;  // wholly nearer than any sample (t >= near)
    int u0 = 0, u1 = tw_ - 1, v0 = 0, v1 = th_ - 1;
    if (z0 > 1e-3) {
      // The box's pixel rectangle: extremes of f x / z + c over its corners (z > 0).
      const double xs[2] = {c.x() - h.x(), c.x() + h.x()}, ys[2] = {c.y() - h.y(), c.y() + h.y()}, zs[2] = {z0, z1};
      double pu0 = kInf, pu1 = -kInf, pv0 = kInf, pv1 = -kInf;
      for (double z : zs) {
        for (double x : xs) pu0 = std::min(pu0, K.fx * x / z + K.cx), pu1 = std::max(pu1, K.fx * x / z + K.cx);
        for (double y : ys) pv0 = std::min(pv0, K.fy * y / z + K.cy), pv1 = std::max(pv1, K.fy * y / z + K.cy);
      }
      if (pu1 < -1 || pv1 < -1 || pu0 > width || pv0 > height) return;  // outside the image
      u0 = std::max(0, static_cast<int>(std::floor(pu0 - 1)) / kTile);
      u1 = std::min(tw_ - 1, static_cast<int>(std::ceil(std::min<double>(pu1 + 1, width))) / kTile);
      v0 = std::max(0, static_cast<int>(std::floor(pv0 - 1)) / kTile);
      v1 = std::min(th_ - 1, static_cast<int>(std::ceil(std::min<double>(pv1 + 1, height))) / kTile);
    }
    const double b = z0 - 1e-4 - 1e-5 * std::fabs(z0);
    for (int ty = v0; ty <= v1; ++ty)
      for (int tx = u0; tx <= u1; ++tx) {
        double& dst = bound_[static_cast<size_t>(ty) * tw_ + tx];
        dst = std::min(dst, b);
      }
  }

  /// The bound for pixel (x, y): samples with t below it are vouched for.
  double at(int x, int y) const { return bound_[static_cast<size_t>(y / kTile) * tw_ + x / kTile]; }

 private:
  int tw_ = 0, th_ = 0;
  std::vector<double> bound_;
};

}  // namespace

void raycast(Image<Vec3f>& vertex, Image<Vec3f>& normal, int width, int height, const Volume& vol,
             const Intrinsics& K, const Pose& pose, const RaycastParams& p) {
  check_inputs(vol, p, width, height);
  vertex.resize(width, height);
  normal.resize(width, height);
  update_occupancy(vol);
  static thread_local TileBounds tile_cache;  // the calling thread's; read by the workers below
  const TileBounds& tiles = tile_cache;
  tile_cache.build(vol, K, pose, width, height, p.near_m);
  const int n = vol.resolution, nb = vol.occupancy.bricks;
  const uint8_t* distance = vol.occupancy.distance.data();
  const uint8_t* sub_cells = vol.occupancy.sub_cells.data();
  const Voxel* vox = vol.voxels.data();
  const float voxel = vol.voxel_size_m(), inv_voxel = 1.0f / voxel, max_cell = static_cast<float>(n - 1);
  const double voxel_d = 1.0 / inv_voxel;  // the voxel pitch the cell index uses
  auto interp = [&](const Vec3f& q) HF_LAMBDA_INLINE { return voxel_interp(vox, n, inv_voxel, q); };
  const Rigid<float> T = to_rigid(pose);
  const Vec3f origin{T.t[0], T.t[1], T.t[2]};
  if (std::isfinite(dot(origin, origin))) check_steps(origin, vol.size_m, voxel, 0.75f * p.mu_m, p.far_m);
#pragma omp parallel for schedule(dynamic, 1)
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      vertex(x, y) = Vec3f{0, 0, 0};
      normal(x, y) = Vec3f{kInvalidNormal, 0, 0};
      const Vec3f dir = ray_direction(T, static_cast<float>(x), static_cast<float>(y), K.fx, K.fy, K.cx, K.cy);
      float t_near, t_far;
      if (!ray_box(origin, dir, vol.size_m, p.near_m, p.far_m, t_near, t_far)) continue;
      const RayAxis ax(origin.x, dir.x, voxel_d), ay(origin.y, dir.y, voxel_d), az(origin.z, dir.z, voxel_d);
      // The cell coordinate exactly as volume_interp clamps it: floor(s) clamped to [0, n - 1]
      // equals the truncation of s clamped to [0, n - 1] (they differ only below 0).
      auto cell = [max_cell](float s) {
        s = s > 0 ? s : 0;  // also maps NaN to 0
        return static_cast<int>(s < max_cell ? s : max_cell);
      };
      // Returns how far the samples from t on are vouched for (see raycast_march_skipping).
      const double tile_bound = tiles.at(x, y);
      auto far = [&](float t) HF_LAMBDA_INLINE -> double {
        if (t < tile_bound) return tile_bound;  // nearer than every occupied brick in view
        const Vec3f q = origin + dir * t;
        const int cx = cell(q.x * inv_voxel - 0.5f), cy = cell(q.y * inv_voxel - 0.5f),
                  cz = cell(q.z * inv_voxel - 0.5f);
        const int bx = cx >> kShift, by = cy >> kShift, bz = cz >> kShift;
        const size_t bi = (static_cast<size_t>(bz) * nb + by) * nb + bx;
        if (const int r = distance[bi] - 1; r >= 1) {
          // The cube of bricks [b - r, b + r]^3 is empty: vouch for the ray's stretch inside it.
          // b - r may be negative: multiply, since a left shift of a negative int is undefined.
          constexpr int kBrick = 1 << kShift;
          double t_lo = -kInf, t_hi = kInf;
          ax.narrow((bx - r) * kBrick, (bx + r + 1) * kBrick, bx - r <= 0, bx + r >= nb - 1, t_lo, t_hi);
          ay.narrow((by - r) * kBrick, (by + r + 1) * kBrick, by - r <= 0, by + r >= nb - 1, t_lo, t_hi);
          az.narrow((bz - r) * kBrick, (bz + r + 1) * kBrick, bz - r <= 0, bz + r >= nb - 1, t_lo, t_hi);
          if (t >= t_lo && t_hi > t) return t_hi;  // else within the margin of a face: test this sample
        }
        // Near a surface: this sample alone, by its sub-brick of cells.
        const int bit = ((cx >> kSubShift) & 1) | ((cy >> kSubShift) & 1) << 1 | ((cz >> kSubShift) & 1) << 2;
        if (sub_cells[bi] >> bit & 1) return -kInf;  // may read a voxel near a surface: evaluate
        return static_cast<double>(t) + (std::fabs(static_cast<double>(t)) + 1.0) * 1e-12;  // just above t
      };
      const float t = raycast_march_skipping(interp, far, origin, dir, t_near, t_far, voxel, 0.75f * p.mu_m);
      if (t < 0) continue;
      vertex(x, y) = origin + dir * t;  // raycast_surface, with the gradient's samples in SIMD
      surface_normal(central_gradient(interp, voxel, vertex(x, y)), normal(x, y));
    }
  }
}

}  // namespace hf::fast
