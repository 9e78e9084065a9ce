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
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "kernels/fast.hpp"
#include "kernels/integrate/integrate_math.hpp"
#include "kernels/integrate/integrate_saturation.hpp"
#include "kernels/raycast/raycast_math.hpp"
#include "kernels/input_checks.hpp"
#include "kernels/simd_dispatch.hpp"

#if HF_HAVE_AVX2_PATHS
#include <immintrin.h>
#endif

namespace hf::fast {
namespace {

constexpr int kRows = 8;  // rows of voxels per parallel task: a whole number of sub-bricks
constexpr int kSubBrickShift = BrickOccupancy::kSubShift;
static_assert(kRows % (1 << kSubBrickShift) == 0, "a sub-brick's masks must have a single writer");
constexpr int kBrickShift = BrickOccupancy::kShift;
static_assert(kRows == 1 << kBrickShift, "a block of rows is one row of saturated bricks (single writer)");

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

/// Per-thread buffers for a block of kRows rows of voxels, sized once per resolution; row r of
/// the block is at offset r * n (positions, pixels) or r * (n + 1) (spans).
struct BlockScratch {
  std::vector<float> px, py, pz;  // camera-frame position of voxel x of the current slice (SoA)
  std::vector<int> iu, iv;        // its pixel, iu = -1 when it fails ref's pixel tests
  std::vector<Span> span;         // x range to visit in slice z
  std::vector<Span> needed;       // hull of span[z..n): positions that must still be advanced
  std::vector<uint8_t> skip;      // per brick of the current slab: saturated and free in this frame
  std::vector<uint8_t> touched;   // per brick of the current slab: may have been updated
  int n = 0;
  void size_for(int res) {
    if (n != res) {
      n = res;
      skip.assign(static_cast<size_t>((res + (1 << kBrickShift) - 1) >> kBrickShift), 0);
      touched.assign(skip.size(), 0);
      const size_t cells = static_cast<size_t>(kRows) * res, spans = static_cast<size_t>(kRows) * (res + 1);
      px.assign(cells, 0);
      py.assign(cells, 0);
      pz.assign(cells, 0);
      iu.assign(cells, -1);
      iv.assign(cells, 0);
      span.assign(spans, Span{});
      needed.assign(spans, Span{});
    }
  }
};

/// ref's pc = pc + dz over [lo, hi) of one row's positions.
void advance(float* px, float* py, float* pz, int lo, int hi, const Vec3f& dz) {
#pragma omp simd
  for (int x = lo; x < hi; ++x) {
    const Vec3f pc = Vec3f{px[x], py[x], pz[x]} + dz;
    px[x] = pc.x, py[x] = pc.y, pz[x] = pc.z;
  }
}

#if HF_HAVE_AVX2_PATHS
/// The first k lanes (1 <= k <= 8) as a mask.
HF_TARGET_AVX2 inline __m256i first_lanes(int k) {
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(k), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}

/// advance with AVX2: the same three additions per voxel, eight voxels per instruction.
HF_TARGET_AVX2 void advance_avx2(float* px, float* py, float* pz, int lo, int hi, const Vec3f& dz) {
  const __m256 ax = _mm256_set1_ps(dz.x), ay = _mm256_set1_ps(dz.y), az = _mm256_set1_ps(dz.z);
  int x = lo;
  for (; x + 8 <= hi; x += 8) {
    _mm256_storeu_ps(px + x, _mm256_add_ps(_mm256_loadu_ps(px + x), ax));
    _mm256_storeu_ps(py + x, _mm256_add_ps(_mm256_loadu_ps(py + x), ay));
    _mm256_storeu_ps(pz + x, _mm256_add_ps(_mm256_loadu_ps(pz + x), az));
  }
  if (x < hi) {  // the last 1-7 positions, masked
    const __m256i m = first_lanes(hi - x);
    _mm256_maskstore_ps(px + x, m, _mm256_add_ps(_mm256_maskload_ps(px + x, m), ax));
    _mm256_maskstore_ps(py + x, m, _mm256_add_ps(_mm256_maskload_ps(py + x, m), ay));
    _mm256_maskstore_ps(pz + x, m, _mm256_add_ps(_mm256_maskload_ps(pz + x, m), az));
  }
}
#endif

/// What one row of voxels needs besides its positions: the camera, the depth image, the limits.
struct RowConsts {
  float fx, fy, cx, cy, max_u, max_v, mu, max_w;
  const float* depth;
  int depth_width;
};

/// Records a voxel's new tsdf in the raycast's empty-space cache (one writer per sub-brick).
inline void mark_occupied(uint8_t* mask_row, const Voxel& v, int x, int y, int z) {
  if (mask_row && v.tsdf < kSkipTsdfPacked)
    mask_row[x >> kSubBrickShift] |= static_cast<uint8_t>(brick_subset_bits(x, y, z, kSubBrickShift));
}

/// ref's tests and update for voxels [lo, hi) of one (y, z) row, scalar: the pixel of each
/// position in a vectorised pass, then the depth lookup and update of those inside the image.
void update_row(Voxel* row, const float* px, const float* py, const float* pz, int* iu, int* iv, int lo, int hi,
                const RowConsts& c, uint8_t* mask_row, int y, int z) {
  const float max_u = c.max_u, max_v = c.max_v;
#pragma omp simd
  for (int x = lo; x < hi; ++x) {
    const Vec3f pc{px[x], py[x], pz[x]};
    float u, v;
    integrate_pixel(c.fx, c.fy, c.cx, c.cy, pc, u, v);
    const bool in = !(pc.z < 0.0001f) & (u >= 0) & (u <= max_u) & (v >= 0) & (v <= max_v);
    // Truncate clamped copies (always in range: nothing to speculate), keep them if in.
    const float uc = u > 0 ? (u < max_u ? u : max_u) : 0, vc = v > 0 ? (v < max_v ? v : max_v) : 0;
    iu[x] = in ? static_cast<int>(uc) : -1;
    iv[x] = static_cast<int>(vc);
  }
  for (int x = lo; x < hi; ++x) {
    if (iu[x] < 0) continue;
    const float d = c.depth[static_cast<size_t>(iv[x]) * c.depth_width + iu[x]];
    if (d == 0 || integrate_far_behind(d, pz[x], c.mu)) continue;  // ref would not update it
    Voxel& vox = row[x];
    float tsdf = vox.tsdf_float(), w = vox.weight;
    if (integrate_voxel(tsdf, w, integrate_sdf(d, Vec3f{px[x], py[x], pz[x]}), c.mu, c.max_w)) {
      vox.tsdf = Voxel::pack(tsdf);
      vox.weight = static_cast<int16_t>(w);
      mark_occupied(mask_row, vox, x, y, z);
    }
  }
}

#if HF_HAVE_AVX2_PATHS
static_assert(sizeof(Voxel) == 4 && offsetof(Voxel, tsdf) == 0 && offsetof(Voxel, weight) == 2,
              "the AVX2 row reads a voxel as one 32-bit lane: tsdf low, weight high");

/// update_row over [lo, lo + 8k), eight voxels per step with AVX2: every lane runs ref's
/// operations on ref's operands in ref's order (integrate_pixel, the pixel tests, the depth
/// gather, integrate_far_behind, integrate_sdf, integrate_voxel, Voxel::pack), so each voxel
/// gets the value update_row gives it. One shortcut, exact: a lane with fl(D - z) > mu > 0 has
/// sdf = fl(fl(D - z) r) >= fl(D - z) (r = sqrt(1 + a^2 + b^2) >= 1, rounding is monotone), so
/// sdf / mu > 1 and integrate_voxel's f is 1; when every candidate lane is such free space the
/// square root and two divisions are not computed. Does the whole row (the last vector masked);
/// returns hi.
HF_TARGET_AVX2 int update_row_avx2(Voxel* row, const float* px, const float* py, const float* pz, int lo, int hi,
                                   const RowConsts& c, uint8_t* mask_row, int y, int z) {
  const __m256 fx = _mm256_set1_ps(c.fx), fy = _mm256_set1_ps(c.fy), cx = _mm256_set1_ps(c.cx),
               cy = _mm256_set1_ps(c.cy), half = _mm256_set1_ps(0.5f), zero = _mm256_setzero_ps(),
               one = _mm256_set1_ps(1.0f), minus_one = _mm256_set1_ps(-1.0f), max_u = _mm256_set1_ps(c.max_u),
               max_v = _mm256_set1_ps(c.max_v), min_z = _mm256_set1_ps(0.0001f), mu = _mm256_set1_ps(c.mu),
               neg_mu = _mm256_set1_ps(-c.mu), max_w = _mm256_set1_ps(c.max_w),
               inv_scale = _mm256_set1_ps(1.0f / Voxel::kScale), scale = _mm256_set1_ps(Voxel::kScale);
  const __m256i width = _mm256_set1_epi32(c.depth_width), low16 = _mm256_set1_epi32(0xFFFF),
                skip = _mm256_set1_epi32(kSkipTsdfPacked);
  const bool shortcut = c.mu > 0;
  for (int x = lo; x < hi; x += 8) {
    // Eight voxels, or the row's last 1-7 (masked loads and store; the other lanes fail `in`).
    const bool full = x + 8 <= hi;
    const __m256i lanes = full ? _mm256_set1_epi32(-1) : first_lanes(hi - x);
    const __m256 X = _mm256_maskload_ps(px + x, lanes), Y = _mm256_maskload_ps(py + x, lanes),
                 Z = _mm256_maskload_ps(pz + x, lanes);
    // integrate_pixel: u = fx x / z + cx + 1/2, v likewise; then !(z < 1e-4) and u, v in range.
    const __m256 u = _mm256_add_ps(_mm256_add_ps(_mm256_div_ps(_mm256_mul_ps(fx, X), Z), cx), half);
    const __m256 v = _mm256_add_ps(_mm256_add_ps(_mm256_div_ps(_mm256_mul_ps(fy, Y), Z), cy), half);
    __m256 in = _mm256_and_ps(_mm256_cmp_ps(Z, min_z, _CMP_NLT_UQ), _mm256_cmp_ps(u, zero, _CMP_GE_OQ));
    in = _mm256_and_ps(in, _mm256_cmp_ps(u, max_u, _CMP_LE_OQ));
    in = _mm256_and_ps(in, _mm256_cmp_ps(v, zero, _CMP_GE_OQ));
    in = _mm256_and_ps(in, _mm256_cmp_ps(v, max_v, _CMP_LE_OQ));
    in = _mm256_and_ps(in, _mm256_castsi256_ps(lanes));
    if (_mm256_movemask_ps(in) == 0) continue;
    // In-image lanes have u in [0, max_u]: the clamp changes nothing there and keeps the others'
    // (unused) indices inside the image.
    const __m256i iu = _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(u, zero), max_u));
    const __m256i iv = _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(v, zero), max_v));
    const __m256i at = _mm256_add_epi32(_mm256_mullo_epi32(iv, width), iu);
    const __m256 d = _mm256_mask_i32gather_ps(zero, c.depth, at, in, 4);
    // d == 0 and integrate_far_behind skip a lane (a NaN depth passes here and fails below).
    const __m256 diff = _mm256_sub_ps(d, Z);
    const __m256 behind =
        _mm256_and_ps(_mm256_cmp_ps(diff, zero, _CMP_LE_OQ), _mm256_cmp_ps(diff, neg_mu, _CMP_LT_OQ));
    const __m256 cand = _mm256_andnot_ps(behind, _mm256_and_ps(in, _mm256_cmp_ps(d, zero, _CMP_NEQ_UQ)));
    const int cand_bits = _mm256_movemask_ps(cand);
    if (cand_bits == 0) continue;
    __m256 f, update;
    if (shortcut && (_mm256_movemask_ps(_mm256_cmp_ps(diff, mu, _CMP_GT_OQ)) & cand_bits) == cand_bits) {
      f = one;
      update = cand;
    } else {
      // integrate_sdf: (D - z) sqrt(1 + (x/z)^2 + (y/z)^2); integrate_voxel: sdf > -mu, min(1, sdf / mu).
      const __m256 inv_z = _mm256_div_ps(one, Z);
      const __m256 a = _mm256_mul_ps(X, inv_z), b = _mm256_mul_ps(Y, inv_z);
      const __m256 r2 = _mm256_add_ps(_mm256_add_ps(one, _mm256_mul_ps(a, a)), _mm256_mul_ps(b, b));
      const __m256 sdf = _mm256_mul_ps(diff, _mm256_sqrt_ps(r2));
      update = _mm256_and_ps(cand, _mm256_cmp_ps(sdf, neg_mu, _CMP_GT_OQ));
      const __m256 q = _mm256_div_ps(sdf, mu);
      f = _mm256_blendv_ps(q, one, _mm256_cmp_ps(q, one, _CMP_GT_OQ));
      if (_mm256_movemask_ps(update) == 0) continue;
    }
    // integrate_voxel: t = clamp((w tsdf + f) / (w + 1), -1, 1), w = min(w + 1, max_w); pack.
    Voxel* at_row = row + x;
    int* const at_int = reinterpret_cast<int*>(at_row);
    const __m256i old = full ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(at_row))
                             : _mm256_maskload_epi32(at_int, lanes);
    const __m256 tsdf = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(old, 16), 16)), inv_scale);
    const __m256 w = _mm256_cvtepi32_ps(_mm256_srai_epi32(old, 16));
    __m256 t = _mm256_div_ps(_mm256_add_ps(_mm256_mul_ps(w, tsdf), f), _mm256_add_ps(w, one));
    t = _mm256_blendv_ps(t, minus_one, _mm256_cmp_ps(t, minus_one, _CMP_LT_OQ));
    t = _mm256_blendv_ps(t, one, _mm256_cmp_ps(t, one, _CMP_GT_OQ));
    __m256 w1 = _mm256_add_ps(w, one);
    w1 = _mm256_blendv_ps(w1, max_w, _mm256_cmp_ps(w1, max_w, _CMP_GT_OQ));
    const __m256i packed = _mm256_cvttps_epi32(_mm256_mul_ps(t, scale));
    const __m256i fresh =
        _mm256_or_si256(_mm256_and_si256(packed, low16), _mm256_slli_epi32(_mm256_cvttps_epi32(w1), 16));
    const __m256i upd = _mm256_castps_si256(update);
    const __m256i result = _mm256_blendv_epi8(old, fresh, upd);
    if (full) _mm256_storeu_si256(reinterpret_cast<__m256i*>(at_row), result);
    else _mm256_maskstore_epi32(at_int, lanes, result);
    if (mask_row) {
      int marks = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_and_si256(upd, _mm256_cmpgt_epi32(skip, packed))));
      while (marks) {
        const int i = __builtin_ctz(marks);
        marks &= marks - 1;
        mask_row[(x + i) >> kSubBrickShift] |= static_cast<uint8_t>(brick_subset_bits(x + i, y, z, kSubBrickShift));
      }
    }
  }
  return hi;
}
#endif

}  // namespace

void integrate(Volume& vol, const Image<float>& depth, const Intrinsics& K, const Pose& pose,
               const IntegrateParams& p) {
  check_volume_shape("integrate", vol);
  check_image_shape("integrate", "depth image", depth);
  vol.saturated.skipped_last_call = 0;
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
  double P0[3], E[3][3];  // exact camera-frame centre of voxel (x, y, z): P0 + E (x, y, z)
  for (int i = 0; i < 3; ++i) {
    P0[i] = world_to_cam.t[i];
    for (int j = 0; j < 3; ++j) {
      P0[i] += world_to_cam.r[i][j] * 0.5 * vs;
      E[i][j] = world_to_cam.r[i][j] * static_cast<double>(vs);
    }
  }
  Frustum fr;
  fr.n = n;
  {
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
  const RowConsts rc{K.fx, K.fy, K.cx, K.cy, max_u, max_v, mu, max_w, dpix, depth.width};
  const bool avx2 = use_avx2();
  static thread_local BlockScratch scratch;

  // Saturated bricks (integrate_saturation.hpp) that see only free space this frame are skipped;
  // every other brick the frame may touch loses its flag and is tested again after its slab.
  // The proof needs mu > 0 (f = 1 beyond mu).
  const bool skip_saturated = mu > 0 && std::isfinite(mu);
  const int nb = (n + (1 << kBrickShift) - 1) >> kBrickShift;
  uint8_t* saturated = nullptr;
  uint16_t* witness = nullptr;
  static thread_local DepthTileMinima tiles;
  FreeSpaceTest free_test{};
  const FreeSpaceFixedPoints* fixed = nullptr;
  if (skip_saturated) {
    fixed = &free_space_fixed_points(p.max_weight);
    SaturatedBricks& sat = vol.saturated;
    if (!sat.valid || sat.weight != p.max_weight || sat.bricks != nb ||
        sat.flags.size() != static_cast<size_t>(nb) * nb * nb || sat.witness.size() != sat.flags.size())
      rescan_saturated(vol, *fixed);
    saturated = sat.flags.data();
    witness = sat.witness.data();
    // Only bricks flagged now can be skipped in this call (a flag set during it is for a slab
    // already done): without any, the depth tiles are not needed.
    const bool any_flagged = std::find(sat.flags.begin(), sat.flags.end(), 1) != sat.flags.end();
    if (any_flagged) tiles.build(depth);
    free_test = FreeSpaceTest{{P0[0], P0[1], P0[2]}, {{E[0][0], E[0][1], E[0][2]}, {E[1][0], E[1][1], E[1][2]},
                              {E[2][0], E[2][1], E[2][2]}}, delta, fx, fy, cu, cv, depth.width, depth.height,
                              static_cast<double>(mu), any_flagged ? &tiles : nullptr};
  } else {
    vol.saturated.valid = false;  // this call's changes are not tracked
  }

  // A thread owns a block of kRows rows, so each sub-brick's mask has a single writer, and walks
  // it slice by slice: the block's rows of one slice are kRows KiB-sized rows side by side in
  // memory. Results do not depend on the thread count or the order: every voxel is computed by
  // itself, its position carried along z by ref's additions.
  const int blocks = (n + kRows - 1) / kRows;
  long long skipped = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : skipped)
  for (int block = 0; block < blocks; ++block) {
    BlockScratch& s = scratch;
    s.size_for(n);
    const int y0 = block * kRows, rows = std::min(n, y0 + kRows) - y0;
    int z_end[kRows], block_end = 0;
    for (int r = 0; r < rows; ++r) {
      const int y = y0 + r;
      Span* span = &s.span[static_cast<size_t>(r) * (n + 1)];
      Span* needed = &s.needed[static_cast<size_t>(r) * (n + 1)];
      z_end[r] = 0;
      for (int z = 0; z < n; ++z) {
        span[z] = fr.row(y, z);
        if (!span[z].empty()) z_end[r] = z + 1;
      }
      block_end = std::max(block_end, z_end[r]);
      if (z_end[r] == 0) continue;
      // needed[z]: hull of span[z..z_end), the x whose position must be carried to slice z.
      needed[z_end[r]] = Span{n, 0};
      for (int z = z_end[r] - 1; z >= 0; --z) {
        const Span a = span[z], b = needed[z + 1];
        needed[z] = a.empty() ? b : Span{std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
      }
      float *px = &s.px[static_cast<size_t>(r) * n], *py = &s.py[static_cast<size_t>(r) * n],
            *pz = &s.pz[static_cast<size_t>(r) * n];
      for (int x = needed[0].lo; x < needed[0].hi; ++x) {
        const Vec3f pc = transform(world_to_cam, Vec3f{(x + 0.5f) * vs, (y + 0.5f) * vs, 0.5f * vs});
        px[x] = pc.x, py[x] = pc.y, pz[x] = pc.z;
      }
    }
    const int by = y0 >> kBrickShift;
    bool slab_skips = false;  // whether the current slab skips any brick
    for (int z = 0; z < block_end; ++z) {
      const int bz = z >> kBrickShift;
      uint8_t* saturated_row = saturated ? saturated + (static_cast<size_t>(bz) * nb + by) * nb : nullptr;
      if (saturated_row && (z & ((1 << kBrickShift) - 1)) == 0) {
        // A new slab of bricks: which of them this frame leaves alone, which it may change.
        std::fill(s.skip.begin(), s.skip.end(), 0);
        slab_skips = false;
        std::fill(s.touched.begin(), s.touched.end(), 0);
        const int z1 = std::min(block_end, z + (1 << kBrickShift));
        Span hull{n, 0};  // of the slab's spans: the bricks it visits lie within
        for (int r = 0; r < rows; ++r)
          for (int zz = z; zz < std::min(z1, z_end[r]); ++zz) {
            const Span sp = s.span[static_cast<size_t>(r) * (n + 1) + zz];
            if (!sp.empty()) hull = Span{std::min(hull.lo, sp.lo), std::max(hull.hi, sp.hi)};
          }
        const int b_lo = hull.lo >> kBrickShift, b_hi = hull.empty() ? b_lo : ((hull.hi - 1) >> kBrickShift) + 1;
        for (int b = b_lo; b < b_hi; ++b) {
          s.touched[b] = 1;
          if (!saturated_row[b]) continue;
          const int x0 = b << kBrickShift;
          if (free_test.tiles && free_test.all_free(x0, std::min(n, x0 + (1 << kBrickShift)) - 1, y0, y0 + rows - 1,
                                                    z, std::min(n, z + (1 << kBrickShift)) - 1)) {
            s.skip[b] = 1;
            s.touched[b] = 0;
            slab_skips = true;
            ++skipped;
          } else {
            saturated_row[b] = 0;  // it may change: tested again once the slab is done
          }
        }
      }
      for (int r = 0; r < rows; ++r) {
        if (z >= z_end[r]) continue;
        const int y = y0 + r;
        const Span sp = s.span[static_cast<size_t>(r) * (n + 1) + z];
        const Span nd = s.needed[static_cast<size_t>(r) * (n + 1) + z + 1];
        float *px = &s.px[static_cast<size_t>(r) * n], *py = &s.py[static_cast<size_t>(r) * n],
              *pz = &s.pz[static_cast<size_t>(r) * n];
        int *iu = &s.iu[static_cast<size_t>(r) * n], *iv = &s.iv[static_cast<size_t>(r) * n];
        Voxel* row = voxels + static_cast<size_t>(z) * n * n + static_cast<size_t>(y) * n;
        uint8_t* mask_row = masks ? masks + (static_cast<size_t>(z >> kSubBrickShift) * ns + (y >> kSubBrickShift)) * ns : nullptr;
        // The span's runs of bricks that are not skipped.
        const bool skips = slab_skips && saturated_row;
        for (int lo = sp.lo; lo < sp.hi;) {
          if (skips && s.skip[lo >> kBrickShift]) {
            lo = std::min(sp.hi, ((lo >> kBrickShift) + 1) << kBrickShift);
            continue;
          }
          int hi = lo;
          while (hi < sp.hi && !(skips && s.skip[hi >> kBrickShift]))
            hi = skips ? std::min(sp.hi, ((hi >> kBrickShift) + 1) << kBrickShift) : sp.hi;
          int x0 = lo;
#if HF_HAVE_AVX2_PATHS
          if (avx2) x0 = update_row_avx2(row, px, py, pz, lo, hi, rc, mask_row, y, z);
#endif
          update_row(row, px, py, pz, iu, iv, x0, hi, rc, mask_row, y, z);
          lo = hi;
        }
        // ref's pc = pc + dz, for the positions later slices still read.
#if HF_HAVE_AVX2_PATHS
        if (avx2) {
          advance_avx2(px, py, pz, nd.lo, nd.hi, dz);
          continue;
        }
#endif
        advance(px, py, pz, nd.lo, nd.hi, dz);
      }
      if (saturated_row && ((z & ((1 << kBrickShift) - 1)) == (1 << kBrickShift) - 1 || z == block_end - 1)) {
        // The slab is done: the bricks it may have changed are saturated again or not.
        // Each test starts at the voxel that failed the last one (usually failing there again).
        uint16_t* witness_row = witness + (static_cast<size_t>(bz) * nb + by) * nb;
        for (int b = 0; b < nb; ++b)
          if (s.touched[b] && !saturated_row[b]) saturated_row[b] = brick_saturated(vol, b, by, bz, *fixed, witness_row[b]);
      }
    }
  }
  if (track_occupancy) occ.cells_valid = false;
  vol.saturated.skipped_last_call = skipped;
}

}  // namespace hf::fast
