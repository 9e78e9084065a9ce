#pragma once
// Back-projection of a depth map to camera-frame vertices (Newcombe 2011 eq. 4, SPEC depth2vertex).
#include "hlsfusion/vec.hpp"

namespace hf {

/// v = d K^-1 (x, y, 1) = (d (x - cx) / fx, d (y - cy) / fy, d); d = 0 -> v = 0.
/// inv_fx = 1 / fx, inv_fy = 1 / fy.
template <class T>
inline Vec3<T> depth2vertex_pixel(T d, T x, T y, T inv_fx, T inv_fy, T cx, T cy) {
  if (d > T(0)) return {d * ((x - cx) * inv_fx), d * ((y - cy) * inv_fy), d};
  return {T(0), T(0), T(0)};
}

}  // namespace hf
