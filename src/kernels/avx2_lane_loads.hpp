#pragma once
// Per-lane loads for the fast schedule's AVX2 paths: elements at eight indices (32-bit words,
// 8-byte pairs, Vec3f) as one plain load per lane. On the machine this project is measured on
// (AMD Zen 3) AVX2's gather instructions are slower than the loads they stand for
// (docs/kernels.md: track's model lookups, the raycast's voxel and brick lookups; integrate's
// depth lookup measured the same either way and keeps its gather); the values are the same.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "kernels/simd_dispatch.hpp"

#if HF_HAVE_AVX2_PATHS
#include <immintrin.h>

namespace hf::fast {

/// base[index[k]] in lane k where mask's lane k is set, 0 elsewhere (what a masked gather of
/// 32-bit elements gives). Every index must be valid, set in the mask or not: the loads are not
/// masked, only their results.
HF_TARGET_AVX2 inline __m256i lane_load_epi32(const void* base, __m256i index, __m256i mask) {
  alignas(32) int32_t at[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at), index);
  const char* b = static_cast<const char*>(base);
  int32_t v[8];
  for (int k = 0; k < 8; ++k) std::memcpy(&v[k], b + 4 * static_cast<ptrdiff_t>(at[k]), 4);
  return _mm256_and_si256(_mm256_setr_epi32(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]), mask);
}

/// The 8-byte elements at byte offsets 4 at[k] from base, k = 0..3, as four 64-bit lanes
/// (a 64-bit gather with scale 4, unmasked: every index must be valid).
HF_TARGET_AVX2 inline __m256i lane_load_epi64x4(const void* base, const int32_t* at) {
  const char* b = static_cast<const char*>(base);
  long long v[4];
  for (int k = 0; k < 4; ++k) std::memcpy(&v[k], b + 4 * static_cast<ptrdiff_t>(at[k]), 8);
  return _mm256_setr_epi64x(v[0], v[1], v[2], v[3]);
}

/// lane_load_epi32 of floats: base[index[k]] where mask is set, +0.0 elsewhere.
HF_TARGET_AVX2 inline __m256 lane_load_ps(const float* base, __m256i index, __m256 mask) {
  return _mm256_castsi256_ps(lane_load_epi32(base, index, _mm256_castps_si256(mask)));
}

/// The Vec3f elements whose first floats are at[k] of m (a map of Vec3f), as x, y and z vectors: one
/// 16-byte load per lane (the element and the next one's x, unused) and a 4x4 transpose per half,
/// where three gathers would take the floats one by one. A lane at the map's last element would
/// read past its end, so such a vector is gathered instead.
HF_TARGET_AVX2 inline void lane_load_vec3(const float* m, __m256i at, int last, __m256& x, __m256& y, __m256& z) {
  alignas(32) int i[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(i), at);
  if (_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(at, _mm256_set1_epi32(last)))) != 0) {
    x = _mm256_i32gather_ps(m, at, 4), y = _mm256_i32gather_ps(m + 1, at, 4), z = _mm256_i32gather_ps(m + 2, at, 4);
    return;
  }
  const __m256 r0 = _mm256_loadu2_m128(m + i[4], m + i[0]), r1 = _mm256_loadu2_m128(m + i[5], m + i[1]),
               r2 = _mm256_loadu2_m128(m + i[6], m + i[2]), r3 = _mm256_loadu2_m128(m + i[7], m + i[3]);
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);  // x0 x1 y0 y1 / z0 z1 . .
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);  // x2 x3 y2 y3 / z2 z3 . .
  x = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  y = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  z = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
}

}  // namespace hf::fast
#endif
