// Rendering of the synthetic room: exact depth against analytic ray/plane intersections, the
// valid-pixel fraction along the trajectory, determinism across runs and thread counts, the
// culling against the brute-force oracle, and the render time.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "io/synthetic/renderer.hpp"
#include "io/synthetic/synthetic.hpp"
#include "synthetic_test_util.hpp"

namespace hf::io {
namespace {

using test::kTrajectory;
using test::look_pose;
using test::render_options;

/// Where pixel (u, v)'s ray K^-1 (u, v, 1) meets the plane n . x = c: the ray parameter, which is
/// the depth along the optical axis because the direction's camera z is 1.
Eigen::Vector3f plane_hit(const Pose& pose, const Intrinsics& k, int u, int v, const Eigen::Vector3f& n, float c,
                          float& depth) {
  const Eigen::Vector3f d = pose.topLeftCorner<3, 3>() * Eigen::Vector3f((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0f);
  const Eigen::Vector3f o = pose.topRightCorner<3, 1>();
  depth = (c - n.dot(o)) / n.dot(d);
  return o + depth * d;
}

struct PlaneCheck {
  const char* name;
  Pose pose;
  Eigen::Vector3f normal;
  float offset;
  Eigen::Vector3f lo, hi;  ///< region of the plane known to be free of furniture in front of it
};

TEST(SyntheticRender, NoiseFreeDepthMatchesAnalyticPlanes) {
  const SyntheticOptions o = render_options(false);
  SyntheticScene scene;
  const PlaneCheck checks[] = {
      // Straight down at the floor (y = 1.3) between the coffee table, the ball and the boxes.
      {"floor", look_pose({0.0f, -0.2f, -1.6f}, 0, -90), {0, 1, 0}, 1.3f, {-0.6f, 1.2f, -2.2f}, {0.6f, 1.4f, -1.0f}},
      // Up and forward at the ceiling (y = -1.5), short of the beam.
      {"ceiling", look_pose({0.3f, -0.2f, -2.2f}, 10, 55), {0, 1, 0}, -1.5f, {-2.2f, -1.6f, -2.9f}, {2.2f, -1.4f, -1.1f}},
      // Fronto-parallel at the back wall (z = -3.0), between the leaning plank and the door.
      {"back wall", look_pose({0.15f, -0.3f, -1.0f}, 180, 0), {0, 0, 1}, -3.0f, {-0.5f, -1.45f, -3.1f}, {0.8f, 0.5f, -2.9f}},
      // The same wall seen obliquely (20 degrees of yaw, 10 of pitch).
      {"oblique wall", look_pose({0.3f, -0.3f, -1.0f}, 200, 10), {0, 0, 1}, -3.0f, {-0.5f, -1.45f, -3.1f}, {0.8f, 0.5f, -2.9f}},
  };
  for (const PlaneCheck& c : checks) {
    const Image<uint16_t> depth = synth::render_depth(scene, o, c.pose, 0);
    int checked = 0;
    double max_err = 0;
    for (int v = 0; v < o.height; ++v) {
      for (int u = 0; u < o.width; ++u) {
        float expected = 0;
        const Eigen::Vector3f x = plane_hit(c.pose, o.camera, u, v, c.normal, c.offset, expected);
        if (!(expected > 0.0f) || expected > o.noise.max_range_m) continue;
        if ((x.array() < c.lo.array()).any() || (x.array() > c.hi.array()).any()) continue;
        const uint16_t d = depth(u, v);
        ASSERT_NE(d, 0) << c.name << " pixel (" << u << ", " << v << ") expected " << expected << " m";
        const double err = std::abs(d / synth::kSyntheticUnitsPerMetre - expected);
        max_err = std::max(max_err, err);
        ASSERT_LT(err, 5e-4) << c.name << " pixel (" << u << ", " << v << "): " << d / 5000.0 << " m vs analytic "
                             << expected << " m";
        ++checked;
      }
    }
    EXPECT_GT(checked, 20000) << c.name;
    std::printf("%-12s %6d pixels, max |depth - analytic| = %.3f mm\n", c.name, checked, max_err * 1e3);
  }
}

TEST(SyntheticRender, EveryTwentiethViewIsMostlyValidWithoutNoise) {
  SyntheticDataset ds(render_options(false));
  double min_fraction = 1.0;
  size_t worst = 0;
  for (size_t i = 0; i < ds.size(); i += 20) {
    synth::RenderStats stats;
    const Image<uint16_t> d =
        synth::render_depth(ds.scene(), ds.options(), ds.info().ground_truth[i].pose.cast<float>(), i, &stats);
    size_t valid = 0;
    for (uint16_t z : d.data) valid += z != 0 && z >= 0.4f * 5000 && z <= 4.5f * 5000;
    const double fraction = static_cast<double>(valid) / d.size();
    EXPECT_GE(fraction, 0.6) << "frame " << i;
    EXPECT_LT(stats.budget_exhausted, d.size() / 1000) << "frame " << i;
    if (fraction < min_fraction) min_fraction = fraction, worst = i;
  }
  std::printf("lowest valid fraction %.3f (frame %zu)\n", min_fraction, worst);
}

TEST(SyntheticRender, FramesAreDeterministicAcrossRunsAndThreadCounts) {
  SyntheticDataset ds(render_options(true));
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const DepthFrame one = ds.frame(123);
  omp_set_num_threads(2);
  const DepthFrame two = ds.frame(123);
  const DepthFrame again = ds.frame(123);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.depth.data, two.depth.data);
  EXPECT_EQ(two.depth.data, again.depth.data);
  // A fresh dataset renders the same frame identically: no state carries between frames.
  SyntheticDataset fresh(render_options(true));
  EXPECT_EQ(fresh.frame(123).depth.data, one.depth.data);
  // Noise differs between frames and between seeds.
  SyntheticOptions other_seed = render_options(true);
  other_seed.noise.seed = 7;
  SyntheticDataset seeded(other_seed);
  EXPECT_NE(seeded.frame(123).depth.data, one.depth.data);
}

TEST(SyntheticRender, CullingMatchesBruteForce) {
  const SyntheticOptions o = render_options(true, 320, 240);
  SyntheticDataset ds(o);
  for (size_t i : {0u, 150u, 300u, 480u, 600u, 790u}) {
    const Pose p = ds.info().ground_truth[i].pose.cast<float>();
    const Image<uint16_t> culled = synth::render_depth(ds.scene(), o, p, i, nullptr, false);
    const Image<uint16_t> brute = synth::render_depth(ds.scene(), o, p, i, nullptr, true);
    size_t differ = 0;
    for (size_t k = 0; k < culled.size(); ++k) differ += culled.data[k] != brute.data[k];
    EXPECT_EQ(differ, 0u) << "frame " << i;
  }
}

TEST(SyntheticRender, FrameTimeOnOneCore) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  for (bool noise : {false, true}) {
    SyntheticDataset ds(render_options(noise));
    double total_ms = 0;
    int n = 0;
    for (size_t i = 0; i < ds.size(); i += 220) {
      const auto t0 = std::chrono::steady_clock::now();
      const DepthFrame f = ds.frame(i);
      total_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ++n;
      ASSERT_EQ(f.depth.size(), 640u * 480u);
    }
    const double mean = total_ms / n;
    std::printf("640x480, 1 thread, noise %s: %.1f ms per frame (mean of %d)\n", noise ? "on " : "off", mean, n);
    RecordProperty(noise ? "ms_per_frame_noise" : "ms_per_frame_exact", std::to_string(mean));
    // Timing is reported, not asserted: test machines are shared and noisy.
  }
  omp_set_num_threads(threads);
}

}  // namespace
}  // namespace hf::io
