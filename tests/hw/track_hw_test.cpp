// C-simulation testbench of the hw track (src/kernels/track/track_hw.hpp) against ref on real
// frame pairs of the lr2-trajectory synthetic sequence, noise-free and noisy, at all three
// pyramid levels and from three poses; the scratchpad's misses; identical maps; stream hygiene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "eval/kernel_error.hpp"
#include "kernels/track/track_top.hpp"
#include "support/tracking_frames.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/ref.hpp"
#include "kernels/track/track_hw_options.hpp"

namespace hf::test {
namespace {

std::string name(const TrackFramePair& p, int level) {
  return std::string(p.noisy ? "noisy" : "clean") + " frame " + std::to_string(p.index) + " level " +
         std::to_string(level);
}

// Target: mean relative error of e and J over inliers <= 0.1 %, here over all 54 calls (the
// thesis's table averages over its test frames). Measured: 0.024 % overall; most calls
// 0.001-0.003 %, the worst 0.19 % (clean frame 300, level 0, true pose: there e is ~1e-6 on
// every pixel, comparable with ref's own float rounding of the world coordinates, ~5e-7 m, which the
// fixed point, exact to ~1e-9 m there, cannot reproduce). The largest
// |error| (0.82, a J entry) and the result-code mismatches (at most 1 pixel in any call)
// come from projections within ~1e-4 px of a half pixel, where ref's float u and the fixed-point
// u pick neighbouring model pixels, and from the -4 / -5 thresholds.
TEST(TrackHw, MatchesRefOnRealFrames) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  uint64_t lookups = 0, misses = 0, worst_mismatch = 0, elements = 0;
  double weighted_mean = 0, worst_mean = 0, worst_abs = 0;
  for (const TrackFramePair& p : track_pairs()) {
    for (int l = 0; l < 3; ++l) {
      for (const Pose& pose : p.poses()) {
        Image<TrackData> want, got;
        ref::track(want, p.level[l].vertex, p.level[l].normal, p.model_vertex, p.model_normal, pose, p.model_pose,
                   p.K, TrackParams{});
        hw::TrackMissStats s;
        hw::track_with_window(ctx, got, p.level[l].vertex, p.level[l].normal, p.model_vertex, p.model_normal, pose,
                              p.model_pose, p.K, TrackParams{}, hw::kTrackDefaultDy, &s);
        lookups += s.lookups;
        misses += s.misses;
        const eval::KernelError e = eval::compare_track(want, got);
        EXPECT_LE(e.mean_rel_error_pct, 0.5) << name(p, l);
        EXPECT_LE(e.max_abs_error, 2.0) << name(p, l);
        EXPECT_LE(e.validity_mismatches, 10u) << name(p, l);
        EXPECT_GT(e.elements, want.size() / 2) << name(p, l) << ": the pair must associate";
        weighted_mean += e.mean_rel_error_pct * e.elements;
        elements += e.elements;
        worst_mean = std::max(worst_mean, e.mean_rel_error_pct);
        worst_abs = std::max(worst_abs, e.max_abs_error);
        worst_mismatch = std::max(worst_mismatch, e.validity_mismatches);
      }
    }
  }
  const double mean = weighted_mean / double(elements);
  std::printf("[ track hw ] overall mean rel %.3g %% over %llu entries; worst call %.3g %%, max abs %.3g, "
              "mismatches %llu; scratchpad: %llu of %llu lookups missed (%.3g %%)\n",
              mean, static_cast<unsigned long long>(elements), worst_mean, worst_abs,
              static_cast<unsigned long long>(worst_mismatch), static_cast<unsigned long long>(misses),
              static_cast<unsigned long long>(lookups), lookups ? 100.0 * misses / lookups : 0.0);
  EXPECT_LE(mean, 0.1);   // the target
  EXPECT_LE(mean, 0.05);  // measured 0.024 %
}

// The current frame against its own maps from its own pose: every pixel with a normal projects
// onto itself, so ref and hw give the same codes and an error of zero up to rounding (ref's is
// the float rounding of the world transform, < 1e-6 m).
TEST(TrackHw, IdenticalMapsGiveZeroError) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const TrackFramePair& p = track_pairs().front();
  Image<Vec3f> mv = p.level[0].vertex, mn = p.level[0].normal;
  to_world(mv, mn, p.true_pose.cast<double>());
  Image<TrackData> want, got;
  ref::track(want, p.level[0].vertex, p.level[0].normal, mv, mn, p.true_pose, p.true_pose, p.K, TrackParams{});
  hw::track(ctx, got, p.level[0].vertex, p.level[0].normal, mv, mn, p.true_pose, p.true_pose, p.K, TrackParams{});
  size_t inliers = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got.data[i].result, want.data[i].result) << "pixel " << i;
    if (got.data[i].result != 1) continue;
    ++inliers;
    EXPECT_LE(std::fabs(got.data[i].error), 2e-6f) << "pixel " << i;
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(got.data[i].J[k], want.data[i].J[k], 1e-6f) << "pixel " << i;
  }
  EXPECT_GT(inliers, got.size() / 2);
}

// A large motion (frame 40 against frame 0's model, from its true pose, so that each pixel
// projects where the model saw it) with a small window: many projections land outside it. Each is counted (the call's stats and ctx.counters) and its pixel
// is invalid (-3); every other pixel is what the never-missing window gives.
TEST(TrackHw, ScratchpadMissesAreCountedAndInvalid) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  static const std::vector<TrackFramePair> far = make_track_pairs(true, {0}, 40);
  const TrackFramePair& p = far.front();
  Image<TrackData> small, wide, want;
  hw::TrackMissStats s_small, s_wide;
  const hw::HwCounters before = ctx.counters;
  hw::track_with_window(ctx, small, p.level[0].vertex, p.level[0].normal, p.model_vertex, p.model_normal, p.true_pose,
                        p.model_pose, p.K, TrackParams{}, 3, &s_small);
  EXPECT_EQ(ctx.counters.track_scratchpad_misses - before.track_scratchpad_misses, s_small.misses);
  EXPECT_EQ(ctx.counters.track_lookups - before.track_lookups, s_small.lookups);
  EXPECT_EQ(ctx.counters.calls[static_cast<int>(Kernel::track)] - before.calls[static_cast<int>(Kernel::track)], 1u);
  hw::track_with_window(ctx, wide, p.level[0].vertex, p.level[0].normal, p.model_vertex, p.model_normal, p.true_pose,
                        p.model_pose, p.K, TrackParams{}, hw::kTrackWideMaxDy, &s_wide);
  EXPECT_EQ(s_wide.misses, 0u);
  EXPECT_EQ(s_wide.lookups, s_small.lookups);
  EXPECT_GT(s_small.misses, s_small.lookups / 20) << "the motion must force misses";
  uint64_t lost = 0;
  for (size_t i = 0; i < small.size(); ++i) {
    if (small.data[i].result == wide.data[i].result) continue;
    ASSERT_EQ(small.data[i].result, kTrackNoModel) << "pixel " << i << ": a miss must give -3";
    ++lost;
  }
  EXPECT_GT(lost, 0u);
  EXPECT_LE(lost, s_small.misses);
  std::printf("[ track hw ] dy=3 over a 40-frame motion: %llu of %llu lookups missed, %llu results lost\n",
              static_cast<unsigned long long>(s_small.misses), static_cast<unsigned long long>(s_small.lookups),
              static_cast<unsigned long long>(lost));
  // The window that never misses is ref up to rounding (same bounds as on consecutive frames).
  ref::track(want, p.level[0].vertex, p.level[0].normal, p.model_vertex, p.model_normal, p.true_pose, p.model_pose,
             p.K, TrackParams{});
  const eval::KernelError e = eval::compare_track(want, wide);
  EXPECT_LE(e.mean_rel_error_pct, 0.5);
  EXPECT_LE(e.validity_mismatches, 10u);
}

// hw::track is the default window.
TEST(TrackHw, DefaultWindowIsTwentyRows) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const TrackFramePair& p = track_pairs().back();
  Image<TrackData> a, b;
  hw::track(ctx, a, p.level[1].vertex, p.level[1].normal, p.model_vertex, p.model_normal, p.true_pose, p.model_pose, p.K,
            TrackParams{});
  hw::track_with_window(ctx, b, p.level[1].vertex, p.level[1].normal, p.model_vertex, p.model_normal, p.true_pose,
                        p.model_pose, p.K, TrackParams{}, 20);
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.data[i].result, b.data[i].result);
    ASSERT_EQ(a.data[i].error, b.data[i].error);
  }
}

TEST(TrackHw, RejectsSizesBeyondTheDesign) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  const Image<Vec3f> big(641, 10, Vec3f{0, 0, 0}), ok(16, 8, Vec3f{0, 0, 0});
  Image<TrackData> out;
  EXPECT_THROW(hw::track(ctx, out, big, big, ok, ok, Pose::Identity(), Pose::Identity(), k320(), TrackParams{}),
               InputError);
  EXPECT_THROW(hw::track_with_window(ctx, out, ok, ok, ok, ok, Pose::Identity(), Pose::Identity(), k320(), TrackParams{},
                                     hw::kTrackWideMaxDy + 1),
               InputError);
}

// Every driver checks its streams after the top returns (StreamHygiene): a stream left holding
// data is an error naming the kernel, and a read from an empty stream throws inside the call.
TEST(TrackHw, StreamHygieneCatchesLeftoversAndEmptyReads) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  hw::StreamHygiene h("track");
  {
    hls::stream<hw::TrackWord> s("leftover");
    s.write(hw::TrackWord{});
  }
  EXPECT_THROW(h.check(), std::logic_error);
  hls::stream<hw::TrackInWord> empty_in;
  hls::stream<hw::TrackWord> out;
  hw::TrackHwParams p{};
  p.rows = p.cols = p.ref_rows = p.ref_cols = 1;
  hw::TrackInWord ref{};
  unsigned lookups = 0, misses = 0;
  EXPECT_THROW((hw::track_kernel<1, 1, 1, 1, 1>(empty_in, out, &ref, p, lookups, misses)), hls::csim::stream_error);
  hw::StreamHygiene clean("track");
  Image<TrackData> got;
  const TrackFramePair& fp = track_pairs().front();
  hw::track(ctx, got, fp.level[2].vertex, fp.level[2].normal, fp.model_vertex, fp.model_normal, fp.true_pose,
            fp.model_pose, fp.K, TrackParams{});
  EXPECT_NO_THROW(clean.check());
}

}  // namespace
}  // namespace hf::test
