#pragma once
// Shared set-up for tests that run on the synthetic room sequence.
#include <fstream>
#include <string>

#include "io/synthetic/synthetic.hpp"

namespace hf::test {

inline std::string lr2_trajectory_path() { return std::string(HF_SHARED_DIR) + "/data/icl_nuim_lr2.gt.freiburg"; }

inline io::SyntheticOptions synthetic_options(bool noise, const std::string& trajectory = lr2_trajectory_path()) {
  io::SyntheticOptions o;
  o.trajectory_path = trajectory;
  o.noise.enabled = noise;
  return o;
}

/// Config for a dataset, as `hlsfusion run` builds it (dataset size, camera, suggested start).
inline Config config_for(const io::DatasetInfo& info) {
  Config c;
  c.input_width = info.width;
  c.input_height = info.height;
  c.camera = info.camera;
  if (info.suggested_init_pose) c.init_pose = *info.suggested_init_pose;
  return c;
}

/// Writes a TUM trajectory file holding `n` copies of one pose (a static camera).
inline std::string write_static_trajectory(const std::string& path, size_t n, const TimedPose& pose) {
  std::ofstream out(path);
  const Eigen::Quaterniond q(pose.pose.topLeftCorner<3, 3>());
  for (size_t i = 0; i < n; ++i)
    out << i << " " << pose.pose(0, 3) << " " << pose.pose(1, 3) << " " << pose.pose(2, 3) << " " << q.x() << " "
        << q.y() << " " << q.z() << " " << q.w() << "\n";
  return path;
}

}  // namespace hf::test
