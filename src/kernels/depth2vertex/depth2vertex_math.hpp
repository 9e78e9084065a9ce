#pragma once
// Back-projection of a depth map to camera-frame vertices (Newcombe 2011 eq. 4, SPEC depth2vertex).
#include "hlsfusion/vec.hpp"

namespace hf {

/// v = d K^-1 (x, y, 1) = (d (x - cx) / fx, d (y - cy) / fy, d); d = 0 -> v = 0.
/// inv_fx = 1 / fx, inv_fy = 1 / fy. T is the depth / pixel / vertex scalar; fixed-point callers
/// give the reciprocals (K) and the ray's x and y, (x - cx) / fx (R), their own precision
/// (hw_types.hpp kinv_t, ray_t). In float all three are float and the ray is rounded to float
/// exactly as in the single expression d * ((x - cx) * inv_fx).
template <class T, class R = T, class K = T>
inline Vec3<T> depth2vertex_pixel(T d, T x, T y, K inv_fx, K inv_fy, T cx, T cy) {
  if (d > T(0)) {
    const R rx = (x - cx) * inv_fx;
    const R ry = (y - cy) * inv_fy;
    return {T(d * rx), T(d * ry), d};
  }
  return {T(0), T(0), T(0)};
}

}  // namespace hf
