// track and the fused track + reduce of the fast schedule. Rows run in parallel (OpenMP); every
// pixel does exactly ref's float operations in ref's order (the same math calls), so track's output
// equals ref's bit for bit. The fused kernel writes no per-pixel image: each row sums its inliers'
// products in double, in four lanes by pixel position (reduce_rows.hpp), into the row's own slot;
// the rows are then added in row order. The sums are therefore the same for any thread count or
// schedule, and differ from ref's single running double sum only by rounding (measured ~1e-13
// relative). The association itself stays scalar: a 4-lane SSE2 version measured no faster (the
// 24 broadcast pose coefficients and the AoS transposes spill the 16 registers).
#include <string>

#include "kernels/camera_math.hpp"
#include "kernels/avx2_lane_loads.hpp"
#include "kernels/fast.hpp"
#include "kernels/reduce/reduce_math.hpp"
#include "kernels/reduce/reduce_rows.hpp"
#include "kernels/simd_dispatch.hpp"
#include "kernels/track/track_math.hpp"

#if HF_HAVE_AVX2_PATHS
#include <immintrin.h>
#endif

namespace hf::fast {

namespace {

/// What stays fixed over one call: the pose estimate, the model camera, the thresholds.
struct TrackFrame {
  Rigid<float> T;     ///< current camera to world
  Rigid<float> view;  ///< world to the model camera's (u z, v z, z)
  const Vec3f* ref_vertex;
  const Vec3f* ref_normal;
  int ref_w, ref_h;
  float dist, normal_thr;
};

TrackFrame make_frame(const Image<Vec3f>& vertex, const Image<Vec3f>& normal, const Image<Vec3f>& ref_vertex,
                      const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
                      const Intrinsics& ref_K, const TrackParams& p, const char* kernel) {
  auto size = [](const Image<Vec3f>& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); };
  if (vertex.width < 0 || vertex.height < 0 || ref_vertex.width < 0 || ref_vertex.height < 0)
    throw InputError(std::string(kernel) + ": negative image size (vertex map " + size(vertex) + ", model " +
                     size(ref_vertex) + ")");
  if (normal.width != vertex.width || normal.height != vertex.height || normal.size() != vertex.size() ||
      vertex.size() != static_cast<size_t>(vertex.width) * static_cast<size_t>(vertex.height))
    throw InputError(std::string(kernel) + ": normal map is " + size(normal) + ", vertex map " + size(vertex));
  if (ref_normal.width != ref_vertex.width || ref_normal.height != ref_vertex.height ||
      ref_normal.size() != ref_vertex.size() ||
      ref_vertex.size() != static_cast<size_t>(ref_vertex.width) * static_cast<size_t>(ref_vertex.height))
    throw InputError(std::string(kernel) + ": model normal map is " + size(ref_normal) + ", model vertex map " +
                     size(ref_vertex));
  return {to_rigid(pose),    model_view(ref_pose, ref_K), ref_vertex.data.data(), ref_normal.data.data(),
          ref_vertex.width,  ref_vertex.height,           p.dist_threshold_m,     p.normal_threshold};
}

/// The model maps by pointer, as track_associate reads them (a pixel without a normal has no data).
struct ModelMaps {
  const Vec3f* vertex;
  const Vec3f* normal;
  int width;
  [[gnu::always_inline]] bool lookup(int px, int py, Vec3f& v, Vec3f& n) const {
    const size_t i = static_cast<size_t>(py) * width + px;
    n = normal[i];
    if (!valid_normal(n)) return false;
    v = vertex[i];
    return true;
  }
};

/// One pixel's association: ref's chain (track_associate) with ref's arguments. Fills error and J
/// on an inlier only. Always inlined: as a call it costs 60 % (measured 13 vs 8 ns per pixel).
[[gnu::always_inline]] inline int track_pixel(const TrackFrame& f, const Vec3f& v, const Vec3f& n, float& error,
                                              float (&J)[6]) {
  const ModelMaps model{f.ref_vertex, f.ref_normal, f.ref_w};
  return track_associate(valid_normal(n), v, n, f.T, f.view, f.ref_w, f.ref_h, model, f.dist, f.normal_thr, error, J);
}

#if HF_HAVE_AVX2_PATHS
/// Lanes of a, b and c permuted by ia, ib, ic, then taken from b where MB has a bit, from c where
/// MC has one, else from a.
template <int MB, int MC>
HF_TARGET_AVX2 inline __m256 pick3(__m256 a, __m256 b, __m256 c, __m256i ia, __m256i ib, __m256i ic) {
  const __m256 from_a = _mm256_permutevar8x32_ps(a, ia), from_b = _mm256_permutevar8x32_ps(b, ib),
               from_c = _mm256_permutevar8x32_ps(c, ic);
  return _mm256_blend_ps(_mm256_blend_ps(from_a, from_b, MB), from_c, MC);
}

/// Eight consecutive Vec3f (24 floats from p, in a, b, c) as three vectors of x, y and z: element
/// k of x is float 3k, of y 3k + 1, of z 3k + 2.
HF_TARGET_AVX2 inline void load_soa8(const Vec3f* p, __m256& x, __m256& y, __m256& z) {
  const float* f = &p->x;
  const __m256 a = _mm256_loadu_ps(f), b = _mm256_loadu_ps(f + 8), c = _mm256_loadu_ps(f + 16);
  x = pick3<0x38, 0xC0>(a, b, c, _mm256_setr_epi32(0, 3, 6, 0, 0, 0, 0, 0), _mm256_setr_epi32(0, 0, 0, 1, 4, 7, 0, 0),
                        _mm256_setr_epi32(0, 0, 0, 0, 0, 0, 2, 5));
  y = pick3<0x18, 0xE0>(a, b, c, _mm256_setr_epi32(1, 4, 7, 0, 0, 0, 0, 0), _mm256_setr_epi32(0, 0, 0, 2, 5, 0, 0, 0),
                        _mm256_setr_epi32(0, 0, 0, 0, 0, 0, 3, 6));
  z = pick3<0x1C, 0xE0>(a, b, c, _mm256_setr_epi32(2, 5, 0, 0, 0, 0, 0, 0), _mm256_setr_epi32(0, 0, 0, 3, 6, 0, 0, 0),
                        _mm256_setr_epi32(0, 0, 0, 0, 0, 1, 4, 7));
}

/// a r0 + b r1 + c r2 + t, in transform()'s order (no contraction).
HF_TARGET_AVX2 inline __m256 affine_row(const float (&r)[3], float t, __m256 a, __m256 b, __m256 c) {
  const __m256 s = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(r[0]), a), _mm256_mul_ps(_mm256_set1_ps(r[1]), b)),
                                 _mm256_mul_ps(_mm256_set1_ps(r[2]), c));
  return _mm256_add_ps(s, _mm256_set1_ps(t));
}
HF_TARGET_AVX2 inline __m256 linear_row(const float (&r)[3], __m256 a, __m256 b, __m256 c) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(r[0]), a), _mm256_mul_ps(_mm256_set1_ps(r[1]), b)),
                       _mm256_mul_ps(_mm256_set1_ps(r[2]), c));
}
HF_TARGET_AVX2 inline __m256 dot8(__m256 ax, __m256 ay, __m256 az, __m256 bx, __m256 by, __m256 bz) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ax, bx), _mm256_mul_ps(ay, by)), _mm256_mul_ps(az, bz));
}

/// track_pixel for pixels [0, 8k) of a row, eight at a time with AVX2, each octet's products added
/// to the row's lane sums as reduce_rows.hpp defines them (failed lanes as zeros) and its codes
/// counted. Every lane runs track_associate's operations on its operands in its order: identical
/// codes, errors and J, and the same sums as the scalar loop's RowSums::add_inlier.
/// Returns the first x left for the scalar loop.
HF_TARGET_AVX2 int track_row_avx2(const TrackFrame& f, const Vec3f* v, const Vec3f* n, int w,
                                  fast_detail::RowSums& r) {
  const __m256 invalid = _mm256_set1_ps(kInvalidNormal), zero = _mm256_setzero_ps(), half = _mm256_set1_ps(0.5f),
               max_u = _mm256_set1_ps(static_cast<float>(f.ref_w - 1)),
               max_v = _mm256_set1_ps(static_cast<float>(f.ref_h - 1)),
               dist2 = _mm256_set1_ps(f.dist * f.dist), normal_thr = _mm256_set1_ps(f.normal_thr);
  const __m256i ref_w = _mm256_set1_epi32(f.ref_w), three = _mm256_set1_epi32(3);
  const float* ref_v = &f.ref_vertex->x;
  const float* ref_n = &f.ref_normal->x;
  const int last = 3 * (f.ref_w * f.ref_h - 1);  // the last model element's first float
  int inliers = 0, too_far_count = 0, mismatch_count = 0, other_count = 0;
  int x = 0;
  for (; x + 8 <= w; x += 8) {
    __m256 vx, vy, vz, nx, ny, nz;
    load_soa8(v + x, vx, vy, vz);
    load_soa8(n + x, nx, ny, nz);
    const __m256 has_input = _mm256_cmp_ps(nx, invalid, _CMP_NEQ_UQ);
    // p = T v; q = view p; u = q.x / q.z + 1/2, v = q.y / q.z + 1/2 (track_project).
    const __m256 px = affine_row(f.T.r[0], f.T.t[0], vx, vy, vz), py = affine_row(f.T.r[1], f.T.t[1], vx, vy, vz),
                 pz = affine_row(f.T.r[2], f.T.t[2], vx, vy, vz);
    const __m256 qx = affine_row(f.view.r[0], f.view.t[0], px, py, pz),
                 qy = affine_row(f.view.r[1], f.view.t[1], px, py, pz),
                 qz = affine_row(f.view.r[2], f.view.t[2], px, py, pz);
    const __m256 u = _mm256_add_ps(_mm256_div_ps(qx, qz), half), vv = _mm256_add_ps(_mm256_div_ps(qy, qz), half);
    __m256 inside = _mm256_and_ps(_mm256_cmp_ps(qz, zero, _CMP_GT_OQ), _mm256_cmp_ps(u, zero, _CMP_GE_OQ));
    inside = _mm256_and_ps(inside, _mm256_cmp_ps(u, max_u, _CMP_LE_OQ));
    inside = _mm256_and_ps(inside, _mm256_cmp_ps(vv, zero, _CMP_GE_OQ));
    inside = _mm256_and_ps(inside, _mm256_cmp_ps(vv, max_v, _CMP_LE_OQ));
    inside = _mm256_and_ps(inside, has_input);
    // The model pixel (int) u, (int) v of the lanes inside; the others read pixel 0, unused.
    const __m256i iu = _mm256_cvttps_epi32(_mm256_and_ps(u, inside)), iv = _mm256_cvttps_epi32(_mm256_and_ps(vv, inside));
    const __m256i at = _mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(iv, ref_w), iu), three);
    __m256 rnx, rny, rnz, rvx, rvy, rvz;
    lane_load_vec3(ref_n, at, last, rnx, rny, rnz);
    lane_load_vec3(ref_v, at, last, rvx, rvy, rvz);
    const __m256 has_model = _mm256_and_ps(inside, _mm256_cmp_ps(rnx, invalid, _CMP_NEQ_UQ));
    // track_residual: diff = v_ref - p; |diff|^2 > d^2 -> -4; R n . n_ref < thr -> -5; else e, J.
    const __m256 dx = _mm256_sub_ps(rvx, px), dy = _mm256_sub_ps(rvy, py), dz = _mm256_sub_ps(rvz, pz);
    const __m256 too_far = _mm256_cmp_ps(dot8(dx, dy, dz, dx, dy, dz), dist2, _CMP_GT_OQ);
    const __m256 wx = linear_row(f.T.r[0], nx, ny, nz), wy = linear_row(f.T.r[1], nx, ny, nz),
                 wz = linear_row(f.T.r[2], nx, ny, nz);
    const __m256 mismatch = _mm256_cmp_ps(dot8(wx, wy, wz, rnx, rny, rnz), normal_thr, _CMP_LT_OQ);
    // Codes by precedence: -1, -2, -3, -4, -5, else 1.
    __m256i c = _mm256_set1_epi32(kTrackInlier);
    c = _mm256_blendv_epi8(c, _mm256_set1_epi32(kTrackNormalMismatch), _mm256_castps_si256(mismatch));
    c = _mm256_blendv_epi8(c, _mm256_set1_epi32(kTrackTooFar), _mm256_castps_si256(too_far));
    c = _mm256_blendv_epi8(c, _mm256_set1_epi32(kTrackNoModel), _mm256_castps_si256(_mm256_andnot_ps(has_model, inside)));
    c = _mm256_blendv_epi8(c, _mm256_set1_epi32(kTrackOutsideImage),
                           _mm256_castps_si256(_mm256_andnot_ps(inside, has_input)));
    c = _mm256_blendv_epi8(c, _mm256_set1_epi32(kTrackNoInput), _mm256_castps_si256(_mm256_xor_ps(
                                                                    has_input, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))));
    // The octet's products in two groups of four lanes (pixels x..x+3 pair with x+4..x+7), failed
    // lanes zeroed: their products add nothing. float -> double is exact.
    const __m256 inlier = _mm256_castsi256_ps(_mm256_cmpeq_epi32(c, _mm256_set1_epi32(kTrackInlier)));
    const __m256 jf[6] = {rnx, rny, rnz, _mm256_sub_ps(_mm256_mul_ps(py, rnz), _mm256_mul_ps(pz, rny)),
                          _mm256_sub_ps(_mm256_mul_ps(pz, rnx), _mm256_mul_ps(px, rnz)),
                          _mm256_sub_ps(_mm256_mul_ps(px, rny), _mm256_mul_ps(py, rnx))};
    const __m256 ef = _mm256_and_ps(dot8(rnx, rny, rnz, dx, dy, dz), inlier);
    const fast_detail::Lane4 ea = _mm256_cvtps_pd(_mm256_castps256_ps128(ef)),
                             eb = _mm256_cvtps_pd(_mm256_extractf128_ps(ef, 1));
    fast_detail::Lane4 ja[6], jb[6];
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) {
      const __m256 jk = _mm256_and_ps(jf[k], inlier);
      ja[k] = _mm256_cvtps_pd(_mm256_castps256_ps128(jk));
      jb[k] = _mm256_cvtps_pd(_mm256_extractf128_ps(jk, 1));
    }
    fast_detail::add_pair_products(r.acc, 0, ea, ja, eb, jb);
    const int in_bits = _mm256_movemask_ps(inlier);
    const int far_bits = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(c, _mm256_set1_epi32(kTrackTooFar))));
    const int mismatch_bits =
        _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(c, _mm256_set1_epi32(kTrackNormalMismatch))));
    inliers += __builtin_popcount(static_cast<unsigned>(in_bits));
    too_far_count += __builtin_popcount(static_cast<unsigned>(far_bits));
    mismatch_count += __builtin_popcount(static_cast<unsigned>(mismatch_bits));
    other_count += 8 - __builtin_popcount(static_cast<unsigned>(in_bits | far_bits | mismatch_bits));
  }
  r.add_counts(inliers, too_far_count, mismatch_count, other_count);
  return x;
}
#endif

}  // namespace

void track(Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p) {
  const TrackFrame f = make_frame(vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p, "track");
  out.resize(vertex.width, vertex.height);
  const int w = vertex.width, h = vertex.height;
  // Pixels are independent, so the schedule cannot change the output; dynamic keeps both threads
  // busy when another process takes one of the two cores for a while.
#pragma omp parallel for schedule(dynamic, 8)
  for (int y = 0; y < h; ++y) {
    const Vec3f* v = &vertex.data[static_cast<size_t>(y) * w];
    const Vec3f* n = &normal.data[static_cast<size_t>(y) * w];
    TrackData* t = &out.data[static_cast<size_t>(y) * w];
    for (int x = 0; x < w; ++x) {
      TrackData d{};
      d.result = track_pixel(f, v[x], n[x], d.error, d.J);
      t[x] = d;
    }
  }
}

void track_reduce(ReduceSums& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
                  const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose,
                  const Pose& ref_pose, const Intrinsics& ref_K, const TrackParams& p) {
  const TrackFrame f = make_frame(vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p, "track_reduce");
  const int w = vertex.width, h = vertex.height;
  const bool avx2 = use_avx2() && !ref_vertex.empty();
  double* rows = fast_detail::thread_row_sums(h);
  // Each row's sums land in its own slot, so any schedule gives the same result; dynamic lets a
  // thread that was descheduled by another process fall behind without stalling the other.
#pragma omp parallel for schedule(dynamic, 8)
  for (int y = 0; y < h; ++y) {
    const Vec3f* v = &vertex.data[static_cast<size_t>(y) * w];
    const Vec3f* n = &normal.data[static_cast<size_t>(y) * w];
    fast_detail::RowSums r;
    int x = 0;
#if HF_HAVE_AVX2_PATHS
    if (avx2) x = track_row_avx2(f, v, n, w, r);
#endif
    for (; x < w; ++x) {
      float e, J[6];
      const int code = track_pixel(f, v[x], n[x], e, J);
      if (code == kTrackInlier) r.add_inlier(x, e, J);
      else r.add_failure(code);
    }
    r.finish(&rows[32 * static_cast<size_t>(y)]);
  }
  double s[32];
  reduce_combine(s, rows, h);
  for (int k = 0; k < 32; ++k) out.v[k] = s[k];
}

}  // namespace hf::fast
