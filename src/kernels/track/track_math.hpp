#pragma once
// Projective data association and point-to-plane ICP residuals (Newcombe 2011 sec. 3.5,
// SLAMBench trackKernel, SPEC track). track_associate is the whole per-pixel chain every schedule
// runs (ref, fast and the synthesizable hw design), templated on the scalars and on how the
// model maps are read, as raycast's march is templated on its sample fetch.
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

/// One pixel's projective association and residual, SLAMBench trackKernel's chain: no input
/// (`input_valid` false: the pixel has no normal) -> -1; p = T v, projected by `view` into the
/// ref_w x ref_h model image (track_project, in the scalar P) -> -2 outside; the model pixel
/// read by `model.lookup(px, py, ref_vertex, ref_normal)`, false where the model has nothing
/// there -> -3; else track_residual's code (-4, -5, or 1 with error and J filled). T is the
/// scalar of the transform and the residual; the model accessor decides storage, windows and
/// conversions (ref and fast read images; the hw design reads its scratchpad and may miss).
template <class T, class P, class Model>
HF_ALWAYS_INLINE int track_associate(bool input_valid, const Vec3<T>& vertex, const Vec3<T>& normal, const Rigid<T>& pose,
                           const Rigid<P>& view, int ref_w, int ref_h, Model& model, T dist_threshold,
                           T normal_threshold, T& error, T (&J)[6]) {
  if (!input_valid) return kTrackNoInput;
  const Vec3<T> p_world = transform(pose, vertex);
  const Vec3<P> p_proj = {P(p_world.x), P(p_world.y), P(p_world.z)};
  int px = 0, py = 0;
  if (!track_project(view, p_proj, ref_w, ref_h, px, py)) return kTrackOutsideImage;
  Vec3<T> ref_vertex, ref_normal;
  if (!model.lookup(px, py, ref_vertex, ref_normal)) return kTrackNoModel;
  return track_residual(p_world, rotate(pose, normal), ref_vertex, ref_normal, dist_threshold, normal_threshold,
                        error, J);
}

}  // namespace hf
