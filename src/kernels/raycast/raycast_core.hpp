#pragma once
// The part of raycast's math that every schedule shares, the hw schedule included: plain C++ on
// the scalar type (no STL, no Eigen), so that it sits in the include closure of the HLS top.
// raycast_math.hpp builds the float march of ref and fast on it.
#include "hlsfusion/vec.hpp"

// The march calls the interpolation ~60 times per ray; GCC's heuristics would leave it out of
// line (HF_ALWAYS_INLINE, vec.hpp).

namespace hf {

/// Trilinear interpolation of c[z][y][x] at fractional offsets (fx, fy, fz) in [0, 1).
template <class T>
HF_ALWAYS_INLINE T trilinear(const T (&c)[2][2][2], T fx, T fy, T fz) {
  const T x00 = c[0][0][0] + (c[0][0][1] - c[0][0][0]) * fx, x01 = c[0][1][0] + (c[0][1][1] - c[0][1][0]) * fx;
  const T x10 = c[1][0][0] + (c[1][0][1] - c[1][0][0]) * fx, x11 = c[1][1][0] + (c[1][1][1] - c[1][1][0]) * fx;
  const T y0 = x00 + (x01 - x00) * fy, y1 = x10 + (x11 - x10) * fy;
  return y0 + (y1 - y0) * fz;
}

/// World-frame direction of the ray through pixel (x, y): R K^-1 (x, y, 1). Its camera-z is 1, so
/// the ray parameter is depth along the optical axis (SLAMBench).
inline Vec3f ray_direction(const Rigid<float>& T, float x, float y, float fx, float fy, float cx, float cy) {
  return rotate(T, Vec3f{(x - cx) / fx, (y - cy) / fy, 1.0f});
}

/// One slab of ray_box: narrows [t_near, t_far] to where o + t d lies in [0, size]; false when a
/// ray parallel to the slab lies outside it. (max/min written out as std::max / std::min
/// evaluate them, NaN cases included.)
inline bool ray_slab(float o, float d, float size, float& t_near, float& t_far) {
  if (d == 0.0f) return !(o < 0 || o > size);
  const float inv = 1.0f / d;
  float t0 = -o * inv, t1 = (size - o) * inv;
  if (t0 > t1) {
    const float tmp = t0;
    t0 = t1;
    t1 = tmp;
  }
  t_near = t_near < t0 ? t0 : t_near;  // std::max(t_near, t0)
  t_far = t1 < t_far ? t1 : t_far;     // std::min(t_far, t1)
  return true;
}

/// Ray parameter interval [t_near, t_far] of origin + t dir inside the box [0, size]^3, clipped
/// to [near, far] (slab method). Returns false when empty.
inline bool ray_box(const Vec3f& origin, const Vec3f& dir, float size, float near, float far, float& t_near,
                    float& t_far) {
  t_near = near;
  t_far = far;
  return ray_slab(origin.x, dir.x, size, t_near, t_far) && ray_slab(origin.y, dir.y, size, t_near, t_far) &&
         ray_slab(origin.z, dir.z, size, t_near, t_far) && t_near < t_far;
}

}  // namespace hf
