#pragma once
// Real inputs of the integrate / raycast tests: the raw (unfiltered, as the pipeline integrates)
// depth of synthetic frames along the ICL-NUIM lr2 trajectory at 320x240, with their ground-truth
// poses in the volume frame (the dataset's suggested start, as `hlsfusion run` places it).
#include <vector>

#include "hlsfusion/config.hpp"  // synthetic_fixture.hpp uses Config
#include "hlsfusion/kernels.hpp"
#include "kernels/ref.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf::test {

struct DepthSequence {
  Intrinsics K;  ///< of the 320x240 compute size
  std::vector<Image<float>> depth;
  std::vector<Pose> pose;
};

/// Frames 0, stride, 2 stride, ... (`frames` of them) of the noisy or noise-free sequence, in a
/// volume of side volume_size_m.
inline DepthSequence make_depth_sequence(bool noisy, int frames, int stride, float volume_size_m) {
  DepthSequence s;
  io::SyntheticDataset ds(synthetic_options(noisy));
  s.K = ds.info().camera.scaled(2.0f);
  Pose start = Pose::Identity();
  start.topRightCorner<3, 1>() = *ds.info().suggested_init_pose * volume_size_m;
  const Eigen::Matrix4d first_inv = ds.info().ground_truth[0].pose.inverse();
  for (int i = 0; i < frames; ++i) {
    const size_t f = static_cast<size_t>(i) * stride;
    const DepthFrame frame = ds.frame(f);
    Image<float> d;
    ref::mm2m_sample(d, frame.depth, Mm2mParams{2, frame.units_per_metre});
    s.depth.push_back(std::move(d));
    s.pose.push_back(start * (first_inv * ds.info().ground_truth[f].pose).cast<float>());
  }
  return s;
}

}  // namespace hf::test
