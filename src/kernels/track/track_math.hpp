#pragma once
// Projective data association and point-to-plane ICP residuals (Newcombe 2011 sec. 3.5,
// SLAMBench trackKernel, SPEC track).
#include "hlsfusion/vec.hpp"

namespace hf {

/// Association outcome codes (SLAMBench).
enum TrackResult : int {
  kTrackInlier = 1,
  kTrackNoInput = -1,
  kTrackOutsideImage = -2,
  kTrackNoModel = -3,
  kTrackTooFar = -4,
  kTrackNormalMismatch = -5,
};

/// Where the current frame's point lands in the model image: p_world = T v; the model's camera
/// sees it at K (R_ref^T (p_world - t_ref)) = view * p_world. Returns false when behind the
/// model camera or outside [0, w-1] x [0, h-1]; otherwise the integer pixel is floor(u + 0.5).
template <class T>
inline bool track_project(const Rigid<T>& view, const Vec3<T>& p_world, int width, int height, int& px, int& py) {
  const Vec3<T> q = transform(view, p_world);
  if (!(q.z > T(0))) return false;
  const T u = q.x / q.z + T(0.5), v = q.y / q.z + T(0.5);
  if (!(u >= T(0) && u <= T(width - 1) && v >= T(0) && v <= T(height - 1))) return false;
  px = static_cast<int>(u);
  py = static_cast<int>(v);
  return true;
}

/// Point-to-plane residual for one association (Newcombe 2011 eq. 16-17):
/// e = n_ref . (v_ref - p), J = [n_ref, p x n_ref] with p = T v in world coordinates; xi solves
/// J xi ~ e for the left-multiplied update exp(xi) T. Returns the result code.
template <class T>
inline int track_residual(const Vec3<T>& p_world, const Vec3<T>& n_world, const Vec3<T>& ref_vertex,
                          const Vec3<T>& ref_normal, T dist_threshold, T normal_threshold, T& error, T (&J)[6]) {
  const Vec3<T> diff = ref_vertex - p_world;
  if (dot(diff, diff) > dist_threshold * dist_threshold) return kTrackTooFar;
  if (dot(n_world, ref_normal) < normal_threshold) return kTrackNormalMismatch;
  error = dot(ref_normal, diff);
  const Vec3<T> c = cross(p_world, ref_normal);
  J[0] = ref_normal.x;
  J[1] = ref_normal.y;
  J[2] = ref_normal.z;
  J[3] = c.x;
  J[4] = c.y;
  J[5] = c.z;
  return kTrackInlier;
}

}  // namespace hf
