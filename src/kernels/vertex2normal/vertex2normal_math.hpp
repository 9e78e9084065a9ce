#pragma once
// Surface normals from a vertex map by central differences (Newcombe 2011 eq. 5, SLAMBench
// vertex2normalKernel, SPEC vertex2normal).
#include <cmath>

#include "hlsfusion/vec.hpp"

namespace hf {

/// n = normalize(cross(down - up, right - left)); camera frame with y down, so for a surface
/// facing the camera n points back towards it. Invalid (x = invalid_x) when the centre or any of
/// the four neighbours has no depth (z = 0) or the cross product vanishes. SLAMBench skips the
/// centre test; we include it so a hole pixel never gets a normal its vertex cannot back.
template <class T>
inline Vec3<T> vertex2normal_pixel(const Vec3<T>& centre, const Vec3<T>& left, const Vec3<T>& right,
                                   const Vec3<T>& up, const Vec3<T>& down, T invalid_x) {
  const Vec3<T> invalid{invalid_x, T(0), T(0)};
  if (centre.z == T(0) || left.z == T(0) || right.z == T(0) || up.z == T(0) || down.z == T(0)) return invalid;
  const Vec3<T> n = cross(down - up, right - left);
  const T len2 = dot(n, n);
  if (!(len2 > T(0))) return invalid;
  using std::sqrt;
  const T inv_len = T(1) / sqrt(len2);
  return n * inv_len;
}

}  // namespace hf
