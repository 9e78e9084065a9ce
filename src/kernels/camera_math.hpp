#pragma once
// Camera helpers shared by kernels that project world points (track, integrate).
#include "hlsfusion/types.hpp"

namespace hf {

/// 3x4 matrix K [R^T | -R^T t] taking world points to (u z, v z, z) of a camera at `pose`
/// (camera to world) with intrinsics K.
inline Rigid<float> model_view(const Pose& pose, const Intrinsics& K) {
  Eigen::Matrix4d inv = pose.cast<double>().inverse();
  Eigen::Matrix4d k = Eigen::Matrix4d::Identity();
  k(0, 0) = K.fx;
  k(1, 1) = K.fy;
  k(0, 2) = K.cx;
  k(1, 2) = K.cy;
  return to_rigid(Pose((k * inv).cast<float>()));
}

}  // namespace hf
