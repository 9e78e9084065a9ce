#pragma once
// Real inputs of the hw track / reduce testbenches: frame pairs of the synthetic room rendered
// along the ICL-NUIM lr2 trajectory (noise-free and noisy), preprocessed by ref at 320x240 into
// three pyramid levels. The model maps are frame i's level-0 maps in world coordinates (seen from
// its ground-truth pose); the current frame is frame i + gap. Rendered once per process.
#include <memory>
#include <vector>

#include "hlsfusion/config.hpp"
#include "hlsfusion/kernels.hpp"
#include "kernels/kernel_test_util.hpp"
#include "kernels/ref.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf::test {

struct TrackLevel {
  Image<float> depth;
  Image<Vec3f> vertex, normal;
};

struct TrackFramePair {
  size_t index = 0, gap = 1;
  bool noisy = false;
  TrackLevel level[3];
  Image<Vec3f> model_vertex, model_normal;
  Pose model_pose, true_pose;
  Intrinsics K;

  /// Poses to track from: the model frame's (the ICP start), the true one, and one ~2 cm / 1
  /// degree off, so that every result code (-4, -5 included) is exercised.
  std::vector<Pose> poses() const {
    const Eigen::Matrix4d off = translation(0.012, -0.008, 0.014) * rotation(M_PI / 180, {0.3, 1, -0.2});
    return {model_pose, true_pose, (off * true_pose.cast<double>()).cast<float>()};
  }
};

inline void track_preprocess(const DepthFrame& f, const Intrinsics& K, TrackLevel (&L)[3]) {
  Image<float> raw;
  ref::mm2m_sample(raw, f.depth, Mm2mParams{2, f.units_per_metre});
  ref::bilateral_filter(L[0].depth, raw, BilateralParams{});
  for (int l = 1; l < 3; ++l) ref::half_sample(L[l].depth, L[l - 1].depth, HalfSampleParams{});
  for (int l = 0; l < 3; ++l) {
    ref::depth2vertex(L[l].vertex, L[l].depth, K.level(l));
    ref::vertex2normal(L[l].normal, L[l].vertex);
  }
}

inline std::vector<TrackFramePair> make_track_pairs(bool noisy, const std::vector<size_t>& frames, size_t gap) {
  io::SyntheticDataset data(synthetic_options(noisy));
  std::vector<TrackFramePair> pairs;
  for (size_t i : frames) {
    TrackFramePair p;
    p.index = i;
    p.gap = gap;
    p.noisy = noisy;
    p.K = data.info().camera.scaled(2.0f);
    p.model_pose = data.info().ground_truth[i].pose.cast<float>();
    p.true_pose = data.info().ground_truth[i + gap].pose.cast<float>();
    TrackLevel model[3];
    track_preprocess(data.frame(i), p.K, model);
    track_preprocess(data.frame(i + gap), p.K, p.level);
    p.model_vertex = model[0].vertex;
    p.model_normal = model[0].normal;
    to_world(p.model_vertex, p.model_normal, p.model_pose.cast<double>());
    pairs.push_back(std::move(p));
  }
  return pairs;
}

/// Consecutive frames 0/1, 300/301, 600/601 of the noise-free and the noisy sequence.
inline const std::vector<TrackFramePair>& track_pairs() {
  static const std::unique_ptr<std::vector<TrackFramePair>> pairs = [] {
    auto v = std::make_unique<std::vector<TrackFramePair>>();
    for (bool noisy : {false, true})
      for (TrackFramePair& p : make_track_pairs(noisy, {0, 300, 600}, 1)) v->push_back(std::move(p));
    return v;
  }();
  return *pairs;
}

}  // namespace hf::test
