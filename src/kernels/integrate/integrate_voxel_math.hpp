#pragma once
// TSDF fusion of one voxel (Curless & Levoy 1996; Newcombe 2011 eq. 9-11; SLAMBench
// integrateKernel, SPEC integrate): the synthesizable part of integrate's math. No <cmath>: the
// square root comes from the caller (std::sqrt in integrate_math.hpp, hls::sqrt in integrate_hw.hpp).
#include "hlsfusion/vec.hpp"

namespace hf {

/// Signed distance along the viewing ray from voxel centre p (camera frame) to the measured
/// surface: sdf = (D - z) * sqrt(1 + (x/z)^2 + (y/z)^2), D the depth at p's pixel; `root` is the
/// scalar's square root.
template <class T, class Sqrt>
inline T integrate_sdf(T depth, const Vec3<T>& p_cam, Sqrt root) {
  const T inv_z = T(1) / p_cam.z;
  const T a = p_cam.x * inv_z, b = p_cam.y * inv_z;
  const T r2 = T(1) + a * a + b * b;
  return (depth - p_cam.z) * root(r2);
}

/// Nearest-pixel coordinates of camera-frame point p, offset by half a pixel so that truncation
/// rounds: u = fx x/z + cx + 1/2, v = fy y/z + cy + 1/2 (SLAMBench integrateKernel). The float
/// operations are integrate_ref's, in its order, so every schedule picks the same pixel.
template <class T>
inline void integrate_pixel(T fx, T fy, T cx, T cy, const Vec3<T>& p_cam, T& u, T& v) {
  u = fx * p_cam.x / p_cam.z + cx + T(0.5);
  v = fy * p_cam.y / p_cam.z + cy + T(0.5);
}

/// Whether the voxel at depth z lies so far behind the measured depth D that integrate_voxel
/// rejects integrate_sdf(D, p) whatever p's ray factor r = sqrt(1 + a^2 + b^2) >= 1: sdf =
/// fl(D - z) r, so fl(D - z) <= 0 and fl(D - z) < -mu give sdf <= fl(D - z) < -mu (rounding is
/// monotone). A cheaper test with ref's outcome, for schedules that cull.
template <class T>
inline bool integrate_far_behind(T depth, T z, T mu) {
  const T d = depth - z;
  return d <= T(0) && d < -mu;
}

/// Running weighted average of the truncated sdf: only where sdf > -mu (not far behind the
/// surface); tsdf = clamp((w tsdf + min(1, sdf/mu)) / (w + 1), -1, 1), w = min(w + 1, max_w).
/// Returns false (voxel untouched) when sdf <= -mu.
template <class T>
inline bool integrate_voxel(T& tsdf, T& weight, T sdf, T mu, T max_weight) {
  if (!(sdf > -mu)) return false;
  T f = sdf / mu;
  if (f > T(1)) f = T(1);
  T t = (weight * tsdf + f) / (weight + T(1));
  if (t < T(-1)) t = T(-1);
  if (t > T(1)) t = T(1);
  tsdf = t;
  weight = weight + T(1);
  if (weight > max_weight) weight = max_weight;
  return true;
}

}  // namespace hf
