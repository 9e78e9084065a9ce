#pragma once
// Real inputs of the hw image-kernel testbenches (mm2m_sample .. vertex2normal): frames 0, 300 and
// 600 of the synthetic room rendered along the ICL-NUIM lr2 trajectory, noise-free and noisy,
// pushed through ref's preprocessing at ratio 2 (320x240, three levels), so each kernel is tested
// on the input it sees in the pipeline. Rendered once per process.
#include <memory>
#include <string>
#include <vector>

#include <cstdio>

#include "eval/kernel_error.hpp"
#include "hlsfusion/config.hpp"
#include "hlsfusion/kernels.hpp"
#include "kernels/ref.hpp"
#include "support/synthetic_fixture.hpp"

namespace hf::test {

constexpr int kImageLevels = 3;

struct ImageFrame {
  size_t index = 0;
  bool noisy = false;
  DepthFrame raw;
  Intrinsics K;                        ///< level 0 (320x240)
  Image<float> depth;                  ///< mm2m_sample
  Image<float> pyramid[kImageLevels];  ///< [0] bilateral_filter, [1], [2] half_sample
  Image<Vec3f> vertex[kImageLevels];
  Image<Vec3f> normal[kImageLevels];

  std::string name() const { return std::string(noisy ? "noisy" : "noise-free") + " frame " + std::to_string(index); }
};

inline const std::vector<ImageFrame>& image_frames() {
  static const std::unique_ptr<std::vector<ImageFrame>> frames = [] {
    auto v = std::make_unique<std::vector<ImageFrame>>();
    for (bool noisy : {false, true}) {
      io::SyntheticDataset ds(synthetic_options(noisy));
      for (size_t i : {0, 300, 600}) {
        ImageFrame f;
        f.index = i;
        f.noisy = noisy;
        f.raw = ds.frame(i);
        f.K = ds.info().camera.scaled(2.0f);
        ref::mm2m_sample(f.depth, f.raw.depth, Mm2mParams{2, f.raw.units_per_metre});
        ref::bilateral_filter(f.pyramid[0], f.depth, BilateralParams{});
        for (int l = 1; l < kImageLevels; ++l) ref::half_sample(f.pyramid[l], f.pyramid[l - 1], HalfSampleParams{});
        for (int l = 0; l < kImageLevels; ++l) {
          ref::depth2vertex(f.vertex[l], f.pyramid[l], f.K.level(l));
          ref::vertex2normal(f.normal[l], f.vertex[l]);
        }
        v->push_back(std::move(f));
      }
    }
    return v;
  }();
  return *frames;
}

/// "mean rel 0.0123 %, max abs 4.5e-04, 3 validity mismatches, 76543 elements" for messages.
inline std::string describe(const eval::KernelError& e) {
  char b[160];
  std::snprintf(b, sizeof b, "mean rel %.5f %%, max abs %.3e, %llu validity mismatches, %llu elements",
                e.mean_rel_error_pct, e.max_abs_error, static_cast<unsigned long long>(e.validity_mismatches),
                static_cast<unsigned long long>(e.elements));
  return b;
}

/// Sums per-frame comparisons into one figure: mean weighted by elements, max of maxima.
}  // namespace hf::test
