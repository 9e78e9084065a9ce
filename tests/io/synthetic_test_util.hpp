#pragma once
// Helpers for the synthetic-dataset tests.
#include <cmath>
#include <string>

#include "hlsfusion/types.hpp"
#include "io/synthetic/synthetic.hpp"

namespace hf::io::test {

/// The ICL-NUIM living room kt2 trajectory (shared/data/) the synthetic sequence follows.
inline const std::string kTrajectory = HF_SHARED_DIR "/data/icl_nuim_lr2.gt.freiburg";

/// The synthetic sequence along kTrajectory at 640x480, or at `width` x `height` with the camera
/// scaled to match.
inline SyntheticOptions render_options(bool noise, int width = 640, int height = 480) {
  SyntheticOptions o;
  o.trajectory_path = kTrajectory;
  o.noise.enabled = noise;
  o.width = width;
  o.height = height;
  o.camera = o.camera.scaled(640.0f / static_cast<float>(width));
  return o;
}

/// Camera at `pos` turned by yaw (about world y, 0 = looking along +z) then pitched up.
inline Pose look_pose(const Eigen::Vector3f& pos, float yaw_deg, float pitch_up_deg) {
  const float k = static_cast<float>(M_PI) / 180.0f;
  Pose p = Pose::Identity();
  p.topLeftCorner<3, 3>() = (Eigen::AngleAxisf(yaw_deg * k, Eigen::Vector3f::UnitY()) *
                             Eigen::AngleAxisf(pitch_up_deg * k, Eigen::Vector3f::UnitX()))
                                .toRotationMatrix();
  p.topRightCorner<3, 1>() = pos;
  return p;
}

}  // namespace hf::io::test
