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

#include "kernels/avx2_lane_loads.hpp"
#include "kernels/fast.hpp"
#include "kernels/raycast/raycast_math.hpp"
#include "kernels/raycast/raycast_simd.hpp"
#include "kernels/input_checks.hpp"
#include "kernels/simd_dispatch.hpp"

#if HF_HAVE_AVX2_PATHS
#include <immintrin.h>
#endif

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

  RayAxis() = default;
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
    // Slices of bricks in parallel, each thread into its own bounds, merged by min: the same
    // bounds in any order and on any number of threads.
    const size_t tiles = bound_.size();
#pragma omp parallel
    {
      static thread_local std::vector<double> own;
      own.assign(tiles, kInf);
#pragma omp for schedule(dynamic, 1) nowait
      for (int bz = 0; bz < nb; ++bz) {
        for (int by = 0; by < nb; ++by) {
          const size_t row = (static_cast<size_t>(bz) * nb + by) * nb;
          for (int bx = 0; bx < nb; ++bx) {
            if (occ.distance[row + bx] != 0) continue;
            for (unsigned bits = occ.sub_cells[row + bx]; bits; bits &= bits - 1) {
              const int k = __builtin_ctz(bits);
              const int sx = 2 * bx + (k & 1), sy = 2 * by + (k >> 1 & 1), sz = 2 * bz + (k >> 2 & 1);
              rasterize(Eigen::Vector3d(lo_edge(sx), lo_edge(sy), lo_edge(sz)),
                        Eigen::Vector3d(hi_edge(sx), hi_edge(sy), hi_edge(sz)), R, A, t, K, width, height, near_m,
                        own.data());
            }
          }
        }
      }
#pragma omp critical(hf_raycast_tile_bounds)
      for (size_t i = 0; i < tiles; ++i) bound_[i] = std::min(bound_[i], own[i]);
    }
  }

  /// Lowers the bounds (`bound`, one per tile) of the tiles the box [lo, hi] (volume metres) may
  /// cover to its nearest camera depth; R, A = |R|, t: the world-to-camera transform.
  void rasterize(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Matrix3d& R,
                 const Eigen::Matrix3d& A, const Eigen::Vector3d& t, const Intrinsics& K, int width, int height,
                 float near_m, double* bound) const {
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
        double& dst = bound[static_cast<size_t>(ty) * tw_ + tx];
        dst = std::min(dst, b);
      }
  }

  /// The bound for pixel (x, y): samples with t below it are vouched for.
  double at(int x, int y) const { return bound_[static_cast<size_t>(y / kTile) * tw_ + x / kTile]; }

 private:
  int tw_ = 0, th_ = 0;
  std::vector<double> bound_;
};

/// What every ray of one call reads: the volume, its empty-space cache, the camera centre, the
/// steps. Shared by the scalar march and the AVX2 packet march.
struct MarchContext {
  const Voxel* vox;
  int n, nb;
  const uint8_t* distance;
  const uint8_t* sub_cells;
  float voxel, inv_voxel, max_cell;
  double voxel_d;  ///< the voxel pitch the cell index uses
  Vec3f origin;
  float fine, coarse;

  HF_ALWAYS_INLINE float interp(const Vec3f& q) const { return voxel_interp(vox, n, inv_voxel, q); }
  /// The cell coordinate exactly as volume_interp clamps it: floor(s) clamped to [0, n - 1]
  /// equals the truncation of s clamped to [0, n - 1] (they differ only below 0).
  HF_ALWAYS_INLINE int cell(float s) const {
    s = s > 0 ? s : 0;  // also maps NaN to 0
    return static_cast<int>(s < max_cell ? s : max_cell);
  }
};

/// One ray's far(t) for raycast_march_skipping: how far the samples from t on are vouched for.
struct RayFar {
  const MarchContext& c;
  Vec3f dir;
  double tile_bound;
  // The ray's axes for the cube skips, set up on the first one (most rays take none).
  mutable RayAxis ax, ay, az;
  mutable bool axes = false;

  RayFar(const MarchContext& context, const Vec3f& direction, double bound)
      : c(context), dir(direction), tile_bound(bound) {}

  HF_ALWAYS_INLINE double operator()(float t) const {
    if (t < tile_bound) return tile_bound;  // nearer than every occupied sub-brick in view
    const Vec3f q = c.origin + dir * t;
    const int cx = c.cell(q.x * c.inv_voxel - 0.5f), cy = c.cell(q.y * c.inv_voxel - 0.5f),
              cz = c.cell(q.z * c.inv_voxel - 0.5f);
    const int bx = cx >> kShift, by = cy >> kShift, bz = cz >> kShift;
    const size_t bi = (static_cast<size_t>(bz) * c.nb + by) * c.nb + bx;
    if (const int r = c.distance[bi] - 1; r >= 1) {
      const double vouched = cube(t, bx, by, bz, r);
      if (vouched > t) return vouched;  // else within the margin of a face: test this sample
    }
    // Near a surface: this sample alone, by its sub-brick of cells.
    const int bit = ((cx >> kSubShift) & 1) | ((cy >> kSubShift) & 1) << 1 | ((cz >> kSubShift) & 1) << 2;
    if (c.sub_cells[bi] >> bit & 1) return -kInf;  // may read a voxel near a surface: evaluate
    return just_above(t);
  }
  /// The cube of bricks [b - r, b + r]^3 is empty: the end of the ray's stretch inside it when
  /// t lies in that stretch, else -inf. b - r may be negative: multiply, since a left shift of a
  /// negative int is undefined.
  double cube(float t, int bx, int by, int bz, int r) const {
    if (!axes) {
      ax = RayAxis(c.origin.x, dir.x, c.voxel_d), ay = RayAxis(c.origin.y, dir.y, c.voxel_d);
      az = RayAxis(c.origin.z, dir.z, c.voxel_d);
      axes = true;
    }
    constexpr int kBrick = 1 << kShift;
    const int nb = c.nb;
    double t_lo = -kInf, t_hi = kInf;
    ax.narrow((bx - r) * kBrick, (bx + r + 1) * kBrick, bx - r <= 0, bx + r >= nb - 1, t_lo, t_hi);
    ay.narrow((by - r) * kBrick, (by + r + 1) * kBrick, by - r <= 0, by + r >= nb - 1, t_lo, t_hi);
    az.narrow((bz - r) * kBrick, (bz + r + 1) * kBrick, bz - r <= 0, bz + r >= nb - 1, t_lo, t_hi);
    return t >= t_lo && t_hi > t ? t_hi : -kInf;
  }
  /// A vouch for the sample at t alone.
  static double just_above(float t) {
    return static_cast<double>(t) + (std::fabs(static_cast<double>(t)) + 1.0) * 1e-12;
  }
};

/// The vertex and normal of a ray's hit at t (raycast_surface, the gradient's samples in SIMD).
HF_ALWAYS_INLINE void surface_at(const MarchContext& c, const Vec3f& dir, float t, Vec3f& vertex, Vec3f& normal) {
  vertex = c.origin + dir * t;
  surface_normal(central_gradient([&c](const Vec3f& q) HF_LAMBDA_INLINE { return c.interp(q); }, c.voxel, vertex),
                 normal);
}

#if HF_HAVE_AVX2_PATHS
// Helpers of the AVX2 paths (lambdas would not inherit the target).
/// Lanes with 0 <= i < last as unsigned compares (cvttps gives INT_MIN for NaN).
HF_TARGET_AVX2 inline __m256i below_last(__m256i i, __m256i last) {
  const __m256i bias = _mm256_set1_epi32(INT32_MIN);
  return _mm256_cmpgt_epi32(_mm256_xor_si256(last, bias), _mm256_xor_si256(i, bias));
}
/// The voxel pairs (x0, x1) at base + offset of the lanes of `lanes`, as voxel_interp's floats:
/// one 8-byte load per lane (the other lanes read voxel `offset`, unused), then the two tsdf of
/// each pair into lanes order. Eight plain loads measured faster than two 64-bit gathers.
HF_TARGET_AVX2 inline void tsdf_pair(const Voxel* vox, int offset, __m256i base, __m256i lanes, __m256& x0,
                                     __m256& x1) {
  alignas(32) int at[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at), _mm256_and_si256(base, lanes));
  static_assert(sizeof(Voxel) == 4, "voxel indices are 4-byte offsets");
  const __m256i lo = lane_load_epi64x4(vox + offset, at), hi = lane_load_epi64x4(vox + offset, at + 4);
  // 32-bit words: voxel x0 (tsdf | weight << 16) then x1, per lane: lanes 0-3 in lo, 4-7 in hi.
  const __m256 l = _mm256_castsi256_ps(lo), h = _mm256_castsi256_ps(hi);
  const __m256i w0 = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(l, h, 0x88)), 0xD8),
                w1 = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(l, h, 0xDD)), 0xD8);
  const __m256 scale = _mm256_set1_ps(1.0f / Voxel::kScale);
  x0 = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(w0, 16), 16)), scale);
  x1 = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(w1, 16), 16)), scale);
}
/// a + (b - a) t, trilinear()'s lerp.
HF_TARGET_AVX2 inline __m256 lerp8(__m256 a, __m256 b, __m256 t) {
  return _mm256_add_ps(a, _mm256_mul_ps(_mm256_sub_ps(b, a), t));
}

/// voxel_interp for eight points at once (lanes of `todo`), with AVX2: each lane the same
/// operations on the same operands in the same order as voxel_interp's SSE path (and so as
/// volume_interp). Lanes whose cell touches the volume's faces (or NaN) use voxel_interp itself.
HF_TARGET_AVX2 HF_ALWAYS_INLINE __m256 interp8(const MarchContext& c, __m256 px, __m256 py, __m256 pz, unsigned todo) {
  const __m256 inv = _mm256_set1_ps(c.inv_voxel), half = _mm256_set1_ps(0.5f);
  const __m256 sx = _mm256_sub_ps(_mm256_mul_ps(px, inv), half), sy = _mm256_sub_ps(_mm256_mul_ps(py, inv), half),
               sz = _mm256_sub_ps(_mm256_mul_ps(pz, inv), half);
  const __m256 bx = _mm256_floor_ps(sx), by = _mm256_floor_ps(sy), bz = _mm256_floor_ps(sz);
  const __m256 fx = _mm256_sub_ps(sx, bx), fy = _mm256_sub_ps(sy, by), fz = _mm256_sub_ps(sz, bz);
  const __m256i ix = _mm256_cvttps_epi32(bx), iy = _mm256_cvttps_epi32(by), iz = _mm256_cvttps_epi32(bz);
  // Interior cells: 0 <= i < n - 1 on every axis, as unsigned compares (cvttps gives INT_MIN for NaN).
  const __m256i last = _mm256_set1_epi32(c.n - 1);
  const __m256i inside =
      _mm256_and_si256(_mm256_and_si256(below_last(ix, last), below_last(iy, last)), below_last(iz, last));
  const unsigned fast = todo & static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(inside)));
  const __m256i lanes = _mm256_and_si256(
      inside, _mm256_cmpgt_epi32(_mm256_and_si256(_mm256_set1_epi32(static_cast<int>(todo)),
                                                  _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128)),
                                 _mm256_setzero_si256()));
  const int row = c.n, slice = c.n * c.n;
  const __m256i base = _mm256_add_epi32(ix, _mm256_add_epi32(_mm256_mullo_epi32(iy, _mm256_set1_epi32(row)),
                                                              _mm256_mullo_epi32(iz, _mm256_set1_epi32(slice))));
  __m256 c000, c001, c010, c011, c100, c101, c110, c111;
  tsdf_pair(c.vox, 0, base, lanes, c000, c001);
  tsdf_pair(c.vox, row, base, lanes, c010, c011);
  tsdf_pair(c.vox, slice, base, lanes, c100, c101);
  tsdf_pair(c.vox, slice + row, base, lanes, c110, c111);
  const __m256 x00 = lerp8(c000, c001, fx), x01 = lerp8(c010, c011, fx), x10 = lerp8(c100, c101, fx),
               x11 = lerp8(c110, c111, fx);
  __m256 f = lerp8(lerp8(x00, x01, fy), lerp8(x10, x11, fy), fz);
  if (const unsigned slow = todo & ~fast) {  // cells on the volume's faces: the clamping path
    alignas(32) float out[8], qx[8], qy[8], qz[8];
    _mm256_store_ps(out, f);
    _mm256_store_ps(qx, px);
    _mm256_store_ps(qy, py);
    _mm256_store_ps(qz, pz);
    for (unsigned m = slow; m; m &= m - 1) {
      const int l = __builtin_ctz(m);
      out[l] = c.interp(Vec3f{qx[l], qy[l], qz[l]});
    }
    f = _mm256_load_ps(out);
  }
  return f;
}

/// The lanes set in bits, as a vector mask.
HF_TARGET_AVX2 inline __m256 lane_mask(unsigned bits) {
  return _mm256_castsi256_ps(_mm256_cmpgt_epi32(
      _mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits)), _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128)),
      _mm256_setzero_si256()));
}

/// raycast_march_skipping for eight rays at once (pixels x0..x0 + 7 of one row), with AVX2: the
/// loop's bookkeeping, far()'s usual cases (the tile bound, the cell, brick and sub-brick of each
/// sample) and the interpolations run in the lanes; the first sample, cube skips, jumps and the
/// crossing per lane in scalar code. Each lane visits the samples its ray visits in
/// raycast_march_skipping, by the same float additions, and evaluates them by the same
/// interpolation, so t is the scalar march's bit for bit; only which samples are vouched for may
/// differ (a vouch is a proof, so that changes nothing). packed[b] = distance << 8 | sub_cells.
/// Writes t_hit (negative: no hit) for every lane of `live`.
HF_TARGET_AVX2 void march_packet(const MarchContext& c, const uint32_t* packed, const RayFar (&rays)[8],
                                 const float (&t_near)[8], const float (&t_far)[8], unsigned live,
                                 float (&t_hit)[8]) {
  alignas(32) float t[8], step[8], f_t[8], t_prev[8], dx[8], dy[8], dz[8], bound[8], tf[8], known[8];
  alignas(32) float limit[8];
  unsigned active = 0, jumping = 0;
  for (int k = 0; k < 8; ++k) {
    t_hit[k] = -1.0f;
    dx[k] = rays[k].dir.x, dy[k] = rays[k].dir.y, dz[k] = rays[k].dir.z;
    tf[k] = t_far[k];
    // The tile bound as the largest float at or below it: t below that is below the bound.
    const float b = static_cast<float>(rays[k].tile_bound);
    bound[k] = static_cast<double>(b) <= rays[k].tile_bound ? b : std::nextafter(b, -kInf);
    t[k] = step[k] = f_t[k] = t_prev[k] = known[k] = 0;
    limit[k] = -kInf;  // not jumping (set below where the lane jumps): no term is below it
    if (!(live >> k & 1)) continue;
    // raycast_march_skipping's first sample, as it is written there.
    const float tk = t_near[k];
    const double vouched = rays[k](tk);
    const bool kn = !(vouched > tk);
    f_t[k] = kn ? c.interp(c.origin + rays[k].dir * tk) : 1.0f;
    if (!(f_t[k] > 0)) continue;  // starting inside or behind a surface: no visible crossing
    step[k] = f_t[k] < 0.8f ? c.fine : c.coarse;
    t[k] = tk;
    known[k] = kn ? 1.0f : 0.0f;
    active |= 1u << k;
    if (kn) continue;
    // float_steps_below(t, step, L) for L = min(vouched, t_far), below in the lanes: for float
    // next, next < L exactly when next < L rounded up to a float.
    const double L = std::min<double>(vouched, t_far[k]);
    float lf = static_cast<float>(L);
    if (static_cast<double>(lf) < L) lf = std::nextafter(lf, kInf);
    limit[k] = lf;
    jumping |= 1u << k;
  }
  {
    // The first jumps: t += step while t + step stays below the limit, all lanes together. Each
    // lane's terms t_k = fl(t_(k-1) + step) increase, so the one it stops at is its last term
    // below the limit: the additions run on unconditionally (one dependent addition per step)
    // and the last term below the limit is kept beside them, off that chain, instead of a blend
    // on it. Lanes not jumping have limit -inf, so they keep their t.
    const __m256 S = _mm256_load_ps(step), L = _mm256_load_ps(limit);
    __m256 kept = _mm256_load_ps(t), run = kept;
    for (;;) {
      run = _mm256_add_ps(run, S);
      const __m256 below = _mm256_cmp_ps(run, L, _CMP_LT_OQ);
      if (!_mm256_movemask_ps(below)) break;
      kept = _mm256_blendv_ps(kept, run, below);
    }
    _mm256_store_ps(t, kept);
    _mm256_store_ps(t_prev, kept);
  }
  const __m256 ox = _mm256_set1_ps(c.origin.x), oy = _mm256_set1_ps(c.origin.y), oz = _mm256_set1_ps(c.origin.z),
               inv_voxel = _mm256_set1_ps(c.inv_voxel), half = _mm256_set1_ps(0.5f), zero = _mm256_setzero_ps(),
               max_cell = _mm256_set1_ps(c.max_cell), fine = _mm256_set1_ps(c.fine), skip = _mm256_set1_ps(0.8f);
  const __m256 DX = _mm256_load_ps(dx), DY = _mm256_load_ps(dy), DZ = _mm256_load_ps(dz), TF = _mm256_load_ps(tf),
               TB = _mm256_load_ps(bound);
  const __m256i nb = _mm256_set1_epi32(c.nb), one = _mm256_set1_epi32(1);
  __m256 T = _mm256_load_ps(t), S = _mm256_load_ps(step), F = _mm256_load_ps(f_t), P = _mm256_load_ps(t_prev),
         KN = _mm256_cmp_ps(_mm256_load_ps(known), zero, _CMP_NEQ_OQ);
  while (active) {
    // for (t += step; t < t_far; ...): the lanes still marching take their next sample. Every
    // lane adds its step, so that the addition does not wait for the mask; a lane that has
    // finished never reads its t again (its cell is clamped into the volume and its loads and
    // interpolations are masked off like before).
    T = _mm256_add_ps(T, S);
    active &= static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(T, TF, _CMP_LT_OQ)));
    if (!active) break;
    const __m256 lanes = lane_mask(active);
    // far(t): the tile bound, else the sample's cell, brick and sub-brick.
    const __m256 qx = _mm256_add_ps(ox, _mm256_mul_ps(DX, T)), qy = _mm256_add_ps(oy, _mm256_mul_ps(DY, T)),
                 qz = _mm256_add_ps(oz, _mm256_mul_ps(DZ, T));
    const __m256i cx = _mm256_cvttps_epi32(
                      _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(_mm256_mul_ps(qx, inv_voxel), half), zero), max_cell)),
                  cy = _mm256_cvttps_epi32(
                      _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(_mm256_mul_ps(qy, inv_voxel), half), zero), max_cell)),
                  cz = _mm256_cvttps_epi32(
                      _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(_mm256_mul_ps(qz, inv_voxel), half), zero), max_cell));
    const __m256i bi = _mm256_add_epi32(
        _mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(_mm256_srai_epi32(cz, kShift), nb),
                                            _mm256_srai_epi32(cy, kShift)),
                           nb),
        _mm256_srai_epi32(cx, kShift));
    // Every lane's cell is clamped into the volume, so every brick index is valid.
    const __m256i word = lane_load_epi32(packed, bi, _mm256_castps_si256(lanes));
    const __m256i bit = _mm256_or_si256(
        _mm256_or_si256(_mm256_and_si256(_mm256_srai_epi32(cx, kSubShift), one),
                        _mm256_slli_epi32(_mm256_and_si256(_mm256_srai_epi32(cy, kSubShift), one), 1)),
        _mm256_slli_epi32(_mm256_and_si256(_mm256_srai_epi32(cz, kSubShift), one), 2));
    const unsigned occupied = static_cast<unsigned>(_mm256_movemask_ps(
        _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_srlv_epi32(word, bit), one), one))));
    const unsigned cube = static_cast<unsigned>(_mm256_movemask_ps(
        _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_srli_epi32(word, 8), _mm256_set1_epi32(1)))));  // r >= 1
    const unsigned tile = static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(T, TB, _CMP_LT_OQ)));
    const unsigned by_tile = active & tile, by_cube = active & ~tile & cube;
    unsigned eval = active & ~tile & ~cube & occupied;
    // A sample vouched for alone (its sub-brick is empty): keep it, value unknown.
    const __m256 single = lane_mask(active & ~tile & ~cube & ~occupied);
    P = _mm256_blendv_ps(P, T, single);
    KN = _mm256_andnot_ps(single, KN);
    if (by_tile | by_cube) {
      // The tile bound or a cube (the scalar far decides): jump to the stretch's last sample.
      _mm256_store_ps(t, T);
      _mm256_store_ps(step, S);
      _mm256_store_ps(t_prev, P);
      _mm256_store_ps(known, KN);
      for (unsigned m = by_tile | by_cube; m; m &= m - 1) {
        const int l = __builtin_ctz(m);
        const float tl = t[l];
        const double vouched = by_tile >> l & 1 ? rays[l].tile_bound : rays[l](tl);
        if (!(vouched > tl)) {  // the cube's far evaluates this sample after all
          eval |= 1u << l;
          continue;
        }
        if (vouched > static_cast<double>(tl) + step[l])
          t[l] = float_steps_below(tl, step[l], std::min<double>(vouched, t_far[l]));
        t_prev[l] = t[l];
        known[l] = 0;
      }
      T = _mm256_load_ps(t);
      P = _mm256_load_ps(t_prev);
      KN = _mm256_load_ps(known);
    }
    if (!eval) continue;
    // The evaluated samples: a crossing ends the lane's march, a value below 0.8 switches it to
    // fine steps; the value is kept as f_t.
    const __m256 E = lane_mask(eval);
    const __m256 f_tt = interp8(c, qx, qy, qz, eval);
    const unsigned crossing = eval & static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(f_tt, zero, _CMP_LT_OQ)));
    if (crossing) {
      alignas(32) float ff[8], fv[8];
      _mm256_store_ps(t, T);
      _mm256_store_ps(step, S);
      _mm256_store_ps(t_prev, P);
      _mm256_store_ps(ff, f_tt);
      _mm256_store_ps(fv, F);
      const unsigned not_known = static_cast<unsigned>(~_mm256_movemask_ps(KN));
      for (unsigned m = crossing; m; m &= m - 1) {
        const int l = __builtin_ctz(m);
        const float prev = not_known >> l & 1 ? c.interp(c.origin + rays[l].dir * t_prev[l]) : fv[l];
        t_hit[l] = t[l] + step[l] * ff[l] / (prev - ff[l]);
      }
      active &= ~crossing;
    }
    // The switch to fine steps happens once per ray: taken as a branch, so that in the usual
    // case the next t (t + step) does not wait for this sample's value and the next samples'
    // loads can start while it is interpolated.
    const unsigned to_fine = static_cast<unsigned>(_mm256_movemask_ps(_mm256_and_ps(
        _mm256_and_ps(E, _mm256_cmp_ps(f_tt, skip, _CMP_LT_OQ)), _mm256_cmp_ps(S, fine, _CMP_NEQ_UQ))));
    if (to_fine) S = _mm256_blendv_ps(S, fine, lane_mask(to_fine));
    F = _mm256_blendv_ps(F, f_tt, E);
    KN = _mm256_or_ps(KN, E);
    P = _mm256_blendv_ps(P, T, E);
  }
}

/// surface_at for the lanes of `hits` (t_hit their crossings), with AVX2: vertex = origin + dir
/// t, the six central-difference samples through interp8, normal = g / |g| unless g vanishes;
/// the same operations as surface_at in each lane. Writes vertex[k], normal[k] of those lanes.
HF_TARGET_AVX2 void surface_packet(const MarchContext& c, const RayFar (&rays)[8], const float (&t_hit)[8],
                                   unsigned hits, Vec3f* vertex, Vec3f* normal) {
  alignas(32) float dx[8], dy[8], dz[8];
  for (int k = 0; k < 8; ++k) dx[k] = rays[k].dir.x, dy[k] = rays[k].dir.y, dz[k] = rays[k].dir.z;
  const __m256 T = _mm256_loadu_ps(t_hit);
  const __m256 px = _mm256_add_ps(_mm256_set1_ps(c.origin.x), _mm256_mul_ps(_mm256_load_ps(dx), T)),
               py = _mm256_add_ps(_mm256_set1_ps(c.origin.y), _mm256_mul_ps(_mm256_load_ps(dy), T)),
               pz = _mm256_add_ps(_mm256_set1_ps(c.origin.z), _mm256_mul_ps(_mm256_load_ps(dz), T));
  const __m256 v = _mm256_set1_ps(c.voxel), mv = _mm256_set1_ps(-c.voxel), zero = _mm256_setzero_ps();
  // central_gradient: at(d) = interp(p + d), each coordinate plus its offset (0 for the others).
  const __m256 qx0 = _mm256_add_ps(px, zero), qy0 = _mm256_add_ps(py, zero), qz0 = _mm256_add_ps(pz, zero);
  const __m256 gx = _mm256_sub_ps(interp8(c, _mm256_add_ps(px, v), qy0, qz0, hits),
                                  interp8(c, _mm256_add_ps(px, mv), qy0, qz0, hits));
  const __m256 gy = _mm256_sub_ps(interp8(c, qx0, _mm256_add_ps(py, v), qz0, hits),
                                  interp8(c, qx0, _mm256_add_ps(py, mv), qz0, hits));
  const __m256 gz = _mm256_sub_ps(interp8(c, qx0, qy0, _mm256_add_ps(pz, v), hits),
                                  interp8(c, qx0, qy0, _mm256_add_ps(pz, mv), hits));
  // surface_normal: len2 = g . g; normal = g * (1 / sqrt(len2)) where len2 > 0.
  const __m256 len2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(gx, gx), _mm256_mul_ps(gy, gy)), _mm256_mul_ps(gz, gz));
  const __m256 inv = _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_sqrt_ps(len2));
  const unsigned valid = hits & static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(len2, zero, _CMP_GT_OQ)));
  alignas(32) float out[6][8];
  _mm256_store_ps(out[0], px);
  _mm256_store_ps(out[1], py);
  _mm256_store_ps(out[2], pz);
  _mm256_store_ps(out[3], _mm256_mul_ps(gx, inv));
  _mm256_store_ps(out[4], _mm256_mul_ps(gy, inv));
  _mm256_store_ps(out[5], _mm256_mul_ps(gz, inv));
  for (unsigned m = hits; m; m &= m - 1) {
    const int k = __builtin_ctz(m);
    vertex[k] = Vec3f{out[0][k], out[1][k], out[2][k]};
    if (valid >> k & 1) normal[k] = Vec3f{out[3][k], out[4][k], out[5][k]};
  }
}
#endif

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
  const BrickOccupancy& occ = vol.occupancy;
  const float voxel = vol.voxel_size_m(), inv_voxel = 1.0f / voxel;
  const Rigid<float> T = to_rigid(pose);
  const MarchContext c{vol.voxels.data(), vol.resolution,   occ.bricks, occ.distance.data(),   occ.sub_cells.data(),
                       voxel,             inv_voxel,        static_cast<float>(vol.resolution - 1),
                       1.0 / inv_voxel,   Vec3f{T.t[0], T.t[1], T.t[2]}, voxel, 0.75f * p.mu_m};
  const Vec3f origin = c.origin;
  if (std::isfinite(dot(origin, origin))) check_steps(origin, vol.size_m, voxel, c.coarse, p.far_m);
  // The packet march's view of the cache: one word per brick, distance << 8 | sub_cells.
  const bool avx2 = use_avx2();
  static thread_local std::vector<uint32_t> packed_cache;
  if (avx2) {
    packed_cache.resize(occ.distance.size());
    for (size_t i = 0; i < packed_cache.size(); ++i)
      packed_cache[i] = static_cast<uint32_t>(occ.distance[i]) << 8 | occ.sub_cells[i];
  }
  [[maybe_unused]] const uint32_t* packed = packed_cache.data();
  auto ray = [&](int x, int y, float& t_near, float& t_far, bool& live) HF_LAMBDA_INLINE {
    const Vec3f dir = ray_direction(T, static_cast<float>(x), static_cast<float>(y), K.fx, K.fy, K.cx, K.cy);
    live = ray_box(origin, dir, vol.size_m, p.near_m, p.far_m, t_near, t_far);
    return RayFar{c, dir, tiles.at(x, y)};
  };
#pragma omp parallel for schedule(dynamic, 1)
  for (int y = 0; y < height; ++y) {
    int x = 0;
#if HF_HAVE_AVX2_PATHS
    if (avx2) {
      for (; x + 8 <= width; x += 8) {
        float t_near[8], t_far[8], t_hit[8];
        bool lv[8];
        const RayFar rays[8] = {ray(x, y, t_near[0], t_far[0], lv[0]),         ray(x + 1, y, t_near[1], t_far[1], lv[1]),
                                ray(x + 2, y, t_near[2], t_far[2], lv[2]), ray(x + 3, y, t_near[3], t_far[3], lv[3]),
                                ray(x + 4, y, t_near[4], t_far[4], lv[4]), ray(x + 5, y, t_near[5], t_far[5], lv[5]),
                                ray(x + 6, y, t_near[6], t_far[6], lv[6]), ray(x + 7, y, t_near[7], t_far[7], lv[7])};
        unsigned live = 0;
        for (int k = 0; k < 8; ++k) live |= static_cast<unsigned>(lv[k]) << k;
        march_packet(c, packed, rays, t_near, t_far, live, t_hit);
        unsigned hits = 0;
        for (int k = 0; k < 8; ++k) {
          vertex(x + k, y) = Vec3f{0, 0, 0};
          normal(x + k, y) = Vec3f{kInvalidNormal, 0, 0};
          hits |= static_cast<unsigned>(lv[k] && !(t_hit[k] < 0)) << k;
        }
        if (hits) surface_packet(c, rays, t_hit, hits, &vertex(x, y), &normal(x, y));
      }
    }
#endif
    for (; x < width; ++x) {
      vertex(x, y) = Vec3f{0, 0, 0};
      normal(x, y) = Vec3f{kInvalidNormal, 0, 0};
      float t_near, t_far;
      bool live;
      const RayFar far = ray(x, y, t_near, t_far, live);
      if (!live) continue;
      auto interp = [&c](const Vec3f& q) HF_LAMBDA_INLINE { return c.interp(q); };
      const float t = raycast_march_skipping(interp, far, origin, far.dir, t_near, t_far, c.fine, c.coarse);
      if (t < 0) continue;
      surface_at(c, far.dir, t, vertex(x, y), normal(x, y));
    }
  }
}

}  // namespace hf::fast
