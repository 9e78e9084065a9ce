#pragma once
// Surface prediction by ray marching the TSDF (Parker 1998; Newcombe 2011 sec. 3.4; SLAMBench
// raycastKernel, SPEC raycast). Templated on a voxel fetch so any storage layout works. The
// pieces the hw schedule shares (trilinear, ray_direction, ray_box) are in raycast_core.hpp.
#include <algorithm>
#include <cmath>

#include "hlsfusion/vec.hpp"
#include "kernels/raycast/raycast_core.hpp"

namespace hf {

/// tsdf at a point p (volume metres): voxel centres sit at (i + 0.5) * voxel size, indices clamped
/// to the volume (SLAMBench Volume::interp). fetch(x, y, z) returns the float tsdf of a voxel.
template <class Fetch>
HF_ALWAYS_INLINE float volume_interp(const Fetch& fetch, int n, float inv_voxel, const Vec3f& p) {
  const float sx = p.x * inv_voxel - 0.5f, sy = p.y * inv_voxel - 0.5f, sz = p.z * inv_voxel - 0.5f;
  const float bx = std::floor(sx), by = std::floor(sy), bz = std::floor(sz);
  // Clamped to [-1, n] before the cast, which is undefined for NaN or beyond int's range; the
  // indices below are clamped to [0, n - 1] anyway, so every other sample is unchanged (and NaN
  // gets index 0, what x86's conversion gave). max(-1, NaN) is -1: the NaN must be the second.
  const float lo = -1.0f, hi = static_cast<float>(n);
  const int ix = static_cast<int>(std::min(std::max(lo, bx), hi)), iy = static_cast<int>(std::min(std::max(lo, by), hi)),
            iz = static_cast<int>(std::min(std::max(lo, bz), hi));
  const int x0 = std::clamp(ix, 0, n - 1), x1 = std::clamp(ix + 1, 0, n - 1);
  const int y0 = std::clamp(iy, 0, n - 1), y1 = std::clamp(iy + 1, 0, n - 1);
  const int z0 = std::clamp(iz, 0, n - 1), z1 = std::clamp(iz + 1, 0, n - 1);
  const float c[2][2][2] = {{{fetch(x0, y0, z0), fetch(x1, y0, z0)}, {fetch(x0, y1, z0), fetch(x1, y1, z0)}},
                            {{fetch(x0, y0, z1), fetch(x1, y0, z1)}, {fetch(x0, y1, z1), fetch(x1, y1, z1)}}};
  return trilinear(c, sx - bx, sy - by, sz - bz);
}

/// Unnormalised tsdf gradient by central differences, one voxel apart, of the field that
/// interp(point) samples (volume_interp in ref; the fast schedule passes its SIMD sample).
template <class Interp>
inline Vec3f central_gradient(const Interp& interp, float voxel, const Vec3f& p) {
  auto at = [&](float dx, float dy, float dz) HF_LAMBDA_INLINE { return interp(Vec3f{p.x + dx, p.y + dy, p.z + dz}); };
  return {at(voxel, 0, 0) - at(-voxel, 0, 0), at(0, voxel, 0) - at(0, -voxel, 0), at(0, 0, voxel) - at(0, 0, -voxel)};
}

/// central_gradient of the trilinear field over fetch's voxels.
template <class Fetch>
inline Vec3f volume_gradient(const Fetch& fetch, int n, float inv_voxel, float voxel, const Vec3f& p) {
  return central_gradient([&](const Vec3f& q) { return volume_interp(fetch, n, inv_voxel, q); }, voxel, p);
}

/// A hit's normal: normalize(g), left as given (invalid) when the gradient g vanishes.
inline void surface_normal(const Vec3f& g, Vec3f& normal) {
  const float len2 = dot(g, g);
  if (len2 > 0) normal = g * (1.0f / std::sqrt(len2));
}

/// The surface sample of a hit at ray parameter t: vertex = origin + t dir and normal =
/// normalize(gradient), left as given (invalid) when the gradient vanishes.
template <class Fetch>
inline void raycast_surface(const Fetch& fetch, int n, float inv_voxel, float voxel, const Vec3f& origin,
                            const Vec3f& dir, float t, Vec3f& vertex, Vec3f& normal) {
  vertex = origin + dir * t;
  surface_normal(volume_gradient(fetch, n, inv_voxel, voxel, vertex), normal);
}

/// Marches origin + t dir from t_near: large steps while tsdf >= 0.8 (far from any surface),
/// then fine steps, until the sign changes from + to -; the crossing is interpolated linearly
/// between the last two samples. Returns t of the hit, or a negative value for no hit.
template <class Interp>
inline float raycast_march(const Interp& interp, const Vec3f& origin, const Vec3f& dir, float t_near, float t_far,
                           float fine_step, float coarse_step) {
  float t = t_near;
  float f_t = interp(origin + dir * t);
  if (!(f_t > 0)) return -1.0f;  // starting inside or behind a surface: no visible crossing
  float step = f_t < 0.8f ? fine_step : coarse_step;
  for (t += step; t < t_far; t += step) {
    const float f_tt = interp(origin + dir * t);
    if (f_tt < 0) return t + step * f_tt / (f_t - f_tt);
    if (f_tt < 0.8f) step = fine_step;
    f_t = f_tt;
  }
  return -1.0f;
}

// ---------------------------------------------------------------------------------------------
// Empty-space skipping (fast schedule). A sample is "far" from any surface when every voxel its
// trilinear interpolation reads has a packed tsdf >= kSkipTsdfPacked: a trilinear blend never
// leaves its corners' range (each lerp a + (b - a) f with f in [0, 1] stays within [a, b] after
// rounding; b - a is exact for corners within a factor 2 of each other, Sterbenz), so such a
// sample is >= 0.81 > 0.8 and raycast_march would neither stop nor switch to fine steps there.
// The volume is tiled in blocks of 2^s voxels per side (BrickOccupancy in types.hpp); a block of
// cells (cells whose lower corner voxel lies in the block) reads its own voxels plus the
// one-voxel-thick faces of its +x, +y, +z neighbours.

/// Packed tsdf at or above which a voxel cannot pull a sample below raycast_march's 0.8:
/// ceil(0.81 * 32766); the 0.01 margin absorbs any rounding of the interpolation.
constexpr int kSkipTsdfPacked = 26541;

/// Subsets of a block of 2^shift voxels per side whose occupancy is tracked: subset m (bit 0: x,
/// bit 1: y, bit 2: z) holds the voxels whose block-local coordinate is 0 on every axis in m
/// (m = 0: the whole block, m = 1: its x = 0 face, m = 3: its x = y = 0 edge, m = 7: its
/// corner). Returns the bit set {1 << m : voxel (x, y, z) lies in subset m}.
inline unsigned brick_subset_bits(int x, int y, int z, int shift) {
  // Every subset m of the voxel's own face set f is a subset it lies in.
  static constexpr unsigned char kSubsetsOf[8] = {0x01, 0x03, 0x05, 0x0F, 0x11, 0x33, 0x55, 0xFF};
  const int low = (1 << shift) - 1;
  const unsigned f = static_cast<unsigned>((x & low) == 0) | static_cast<unsigned>((y & low) == 0) << 1 |
                     static_cast<unsigned>((z & low) == 0) << 2;
  return kSubsetsOf[f];
}

/// Whether a block b of cells may read a voxel below kSkipTsdfPacked: its cells read voxels
/// [2^s b, 2^s (b + 1)] per axis (clamped to the volume), i.e. block b whole and, for each offset
/// d in {0, 1}^3 \ {0}, the subset d of block b + d. m_d is the voxel_masks byte of block b + d
/// (d = dx + 2 dy + 4 dz), 0 for a block outside the volume (the clamp reads inside).
inline bool cell_block_occupied(unsigned m0, unsigned m1, unsigned m2, unsigned m3, unsigned m4, unsigned m5,
                                unsigned m6, unsigned m7) {
  return ((m0 & 0x01) | (m1 & 0x02) | (m2 & 0x04) | (m3 & 0x08) | (m4 & 0x10) | (m5 & 0x20) | (m6 & 0x40) |
          (m7 & 0x80)) != 0;
}

/// The last term below `limit` of t_0 = t, t_(k+1) = fl(t_k + step): the float values the march
/// loop `for (; t < limit; t += step)` visits, so that skipping samples keeps ref's sample
/// positions bit for bit. One float addition per skipped sample: that is what replaces the
/// interpolation ref does there. Requires t < limit and t + step > t.
inline float float_steps_below(float t, float step, double limit) {
  for (float next = t + step; next < limit; next = t + step) t = next;
  return t;
}

/// raycast_march, with samples known to lie far from any surface left unevaluated: far(t)
/// returns a ray parameter L; L > t vouches that the samples at t and at every later t' < L have
/// interp(origin + dir t') >= 0.8 (L <= t: evaluate the sample). Same samples (the same float
/// additions of the step, stepped over by float_steps_below), same step switches and the same
/// result bit for bit as raycast_march: a vouched sample neither stops the march nor switches
/// to fine steps, and its value is computed only when the next sample crosses zero.
template <class Interp, class Far>
inline float raycast_march_skipping(const Interp& interp, const Far& far, const Vec3f& origin, const Vec3f& dir,
                                    float t_near, float t_far, float fine_step, float coarse_step) {
  float t = t_near;
  double vouched = far(t);
  bool known = !(vouched > t);  // whether f_t holds the value of the sample at t_prev
  float f_t = known ? interp(origin + dir * t) : 1.0f;
  if (!(f_t > 0)) return -1.0f;  // starting inside or behind a surface: no visible crossing
  float step = f_t < 0.8f ? fine_step : coarse_step;
  if (!known) t = float_steps_below(t, step, std::min<double>(vouched, t_far));
  float t_prev = t;
  for (t += step; t < t_far; t += step) {
    vouched = far(t);
    if (vouched > t) {
      // A stretch beyond the next sample: jump to its last sample (else only this one is vouched).
      if (vouched > static_cast<double>(t) + step) t = float_steps_below(t, step, std::min<double>(vouched, t_far));
      t_prev = t;
      known = false;
      continue;
    }
    const float f_tt = interp(origin + dir * t);
    if (f_tt < 0) {
      if (!known) f_t = interp(origin + dir * t_prev);
      return t + step * f_tt / (f_t - f_tt);
    }
    if (f_tt < 0.8f) step = fine_step;
    f_t = f_tt;
    known = true;
    t_prev = t;
  }
  return -1.0f;
}

}  // namespace hf
