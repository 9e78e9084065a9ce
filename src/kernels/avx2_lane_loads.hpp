#pragma once
// Per-lane loads for the fast schedule's AVX2 paths: eight 32-bit elements at eight indices, as
// one plain load per lane. On the machines this project is measured on (AMD Zen 3) AVX2's gather
// instructions are slower than the eight loads they stand for (docs/kernels.md: track's model
// lookups and raycast's voxel and brick lookups; integrate's depth lookup measured the same either
// way and keeps its gather); the values are the same.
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

}  // namespace hf::fast
#endif
