#pragma once
// The fast raycast's trilinear samples of the packed voxels, with SSE4.1 (x86-64-v2, as this
// project builds on x86-64): bit for bit volume_interp over Voxel::tsdf_float,
// with the arithmetic in vector instructions. IEEE mulps/subps/addps/roundps/cvtdq2ps round each
// lane exactly as mulss/subss/addss/floorf/cvtsi2ss do, and every value below goes through the
// same operations on the same operands in the same order as in volume_interp and trilinear(), so
// only the instruction count differs (volume_fast_test.cpp checks the maps bit for bit). Without
// SSE4.1 the function is volume_interp itself.
#include <cstddef>

#include "hlsfusion/types.hpp"
#include "kernels/raycast/raycast_math.hpp"

#if defined(__SSE4_1__)
#include <smmintrin.h>
#endif

namespace hf {

/// volume_interp(fetch = tsdf_float of vox[x + y n + z n^2], n, inv_voxel, p).
HF_ALWAYS_INLINE float voxel_interp(const Voxel* vox, int n, float inv_voxel, const Vec3f& p) {
  auto fetch = [vox, n](int x, int y, int z) {
    return vox[static_cast<size_t>(x) + static_cast<size_t>(y) * n + static_cast<size_t>(z) * n * n].tsdf_float();
  };
#if defined(__SSE4_1__)
  const __m128 s = _mm_sub_ps(_mm_mul_ps(_mm_setr_ps(p.x, p.y, p.z, 0.0f), _mm_set1_ps(inv_voxel)), _mm_set1_ps(0.5f));
  const __m128 b = _mm_floor_ps(s), f = _mm_sub_ps(s, b);
  const __m128i i = _mm_cvttps_epi32(b);
  const unsigned ix = static_cast<unsigned>(_mm_cvtsi128_si32(i)), iy = static_cast<unsigned>(_mm_extract_epi32(i, 1)),
                 iz = static_cast<unsigned>(_mm_extract_epi32(i, 2));
  const unsigned last = static_cast<unsigned>(n - 1);
  // Cells touching the volume's faces (or NaN: cvttps gives INT_MIN) clamp an index: scalar path.
  if (!(ix < last && iy < last && iz < last)) return volume_interp(fetch, n, inv_voxel, p);
  const size_t row = static_cast<size_t>(n), slice = row * row;
  const Voxel* v = vox + ix + iy * row + iz * slice;
  // Each load is the voxel pair (x0, x1) of one (y, z) row: {tsdf, weight} int16 pairs.
  auto pair = [](const Voxel* at) { return _mm_loadl_epi64(reinterpret_cast<const __m128i*>(at)); };
  const __m128i z0 = _mm_unpacklo_epi64(pair(v), pair(v + row));                 // x0y0 x1y0 x0y1 x1y1
  const __m128i z1 = _mm_unpacklo_epi64(pair(v + slice), pair(v + row + slice));  // the same at z1
  auto tsdf = [](__m128i pairs) {  // sign-extended low int16 of each lane, times 1 / kScale
    return _mm_mul_ps(_mm_cvtepi32_ps(_mm_srai_epi32(_mm_slli_epi32(pairs, 16), 16)), _mm_set1_ps(1.0f / Voxel::kScale));
  };
  const __m128 c0 = tsdf(z0), c1 = tsdf(z1);
  auto lerp = [](__m128 a, __m128 bb, __m128 t) { return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(bb, a), t)); };
  // x: (x00, x01, x10, x11) = lerp of (c000, c010, c100, c110) to (c001, c011, c101, c111).
  const __m128 x = lerp(_mm_shuffle_ps(c0, c1, _MM_SHUFFLE(2, 0, 2, 0)), _mm_shuffle_ps(c0, c1, _MM_SHUFFLE(3, 1, 3, 1)),
                        _mm_shuffle_ps(f, f, _MM_SHUFFLE(0, 0, 0, 0)));
  // y: (y0, y1) = lerp of (x00, x10) to (x01, x11).
  const __m128 y = lerp(_mm_shuffle_ps(x, x, _MM_SHUFFLE(2, 0, 2, 0)), _mm_shuffle_ps(x, x, _MM_SHUFFLE(3, 1, 3, 1)),
                        _mm_shuffle_ps(f, f, _MM_SHUFFLE(1, 1, 1, 1)));
  const float y0 = _mm_cvtss_f32(y), y1 = _mm_cvtss_f32(_mm_shuffle_ps(y, y, _MM_SHUFFLE(1, 1, 1, 1)));
  const float fz = _mm_cvtss_f32(_mm_shuffle_ps(f, f, _MM_SHUFFLE(2, 2, 2, 2)));
  return y0 + (y1 - y0) * fz;
#else
  return volume_interp(fetch, n, inv_voxel, p);
#endif
}

}  // namespace hf
