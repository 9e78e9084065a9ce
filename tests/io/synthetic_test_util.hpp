#pragma once
// Helpers for the synthetic-dataset tests.
#include <cmath>

#include "hlsfusion/types.hpp"

namespace hf::io::test {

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
