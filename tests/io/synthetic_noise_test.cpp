// The Kinect v1 noise model of the synthetic dataset: disparity noise statistics against the
// model's prediction, noise off = exact, independent dropout, grazing-angle dropout and the
// projector-shadow side of depth edges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/synthetic/renderer.hpp"
#include "io/synthetic/sensor_noise.hpp"
#include "io/synthetic/synthetic.hpp"
#include "synthetic_test_util.hpp"

namespace hf::io {
namespace {

using test::look_pose;
using test::render_options;

/// Only the mechanism under test: every other noise source off.
NoiseModel only(bool disparity, float dropout, bool grazing, bool shadows) {
  NoiseModel n;
  n.enabled = true;
  if (!disparity) n.disparity_sigma_px = n.disparity_quant_px = 0.0f;
  n.dropout_prob = dropout;
  if (!grazing) n.grazing_ramp_start_deg = n.grazing_angle_deg = 90.0f;
  n.edge_shadows = shadows;
  n.min_range_m = 0.01f;
  return n;
}

TEST(SyntheticNoise, DisparityModelIsTheKinectOrderOfMagnitude) {
  const float fb = 481.2f * 0.075f;
  const NoiseModel nm;
  const float sd = 1.0f / 6.0f;
  // sigma_z = z^2 / (f b) sigma_d: 4.6 mm at 1 m, 18.5 mm at 2 m at SPEC's 1/6 px.
  EXPECT_NEAR(synth::predicted_sigma_z(1.0f, fb, sd), 1.0f / fb / 6.0f, 1e-6f);
  EXPECT_NEAR(synth::predicted_sigma_z(2.0f, fb, sd), 0.0185f, 2e-4f);
  // The default (1/18 px plus 1/8 px quantisation) models the real sensor: within 35 % of
  // Nguyen et al. 2012's measured 1.9 mm at 1 m, 6.1 mm at 2 m, 14 mm at 3 m (SPEC.md).
  for (float z : {1.0f, 2.0f, 3.0f}) {
    const float ratio = synth::predicted_sigma_z(z, fb, nm.disparity_sigma_px, nm.disparity_quant_px) /
                        synth::nguyen_sigma_z(z);
    EXPECT_GT(ratio, 0.75f) << z;
    EXPECT_LT(ratio, 1.35f) << z;
  }
  // Quantisation to 1/8 px: the depth is f b over a multiple of 1/8 px, so depths come in steps
  // of about z^2 / (f b) / 8, ~1.4 cm at 2 m.
  const float z0 = synth::disparity_noisy_depth(2.0f, fb, 0.0f, 0.125f, 0.0f);
  EXPECT_NEAR(fb / z0, 0.125f * std::round(fb / 2.0f / 0.125f), 1e-4f);
  const float z_next = synth::disparity_noisy_depth(2.0f, fb, 0.125f, 0.125f, 1.0f);  // one step nearer
  EXPECT_NEAR(z0 - z_next, 4.0f / fb / 8.0f, 1e-3f);
  EXPECT_EQ(synth::disparity_noisy_depth(2.0f, fb, 1.0f, 0.0f, -100.0f), 0.0f);  // disparity <= 0: no data
}

/// Renders the back wall fronto-parallel from `distance` m with default noise and without, and
/// returns the std of the depth error over the wall window where both are valid.
void wall_noise(float distance, double& std_m, double& mean_m, double& mean_z, size_t& n) {
  SyntheticScene scene;
  const Pose pose = look_pose({0.15f, -0.3f, -3.0f + distance}, 180, 0);
  const SyntheticOptions exact_opts = render_options(false), noisy_opts = render_options(true);
  const Image<uint16_t> exact = synth::render_depth(scene, exact_opts, pose, 0);
  const Image<uint16_t> noisy = synth::render_depth(scene, noisy_opts, pose, 0);
  double s = 0, s2 = 0, sz = 0;
  n = 0;
  // The central window sees only the wall between the plank and the door (x -0.4..0.7 m at 2 m).
  for (int v = 150; v < 330; ++v) {
    for (int u = 250; u < 390; ++u) {
      const uint16_t a = exact(u, v), b = noisy(u, v);
      if (a == 0 || b == 0) continue;
      const double e = (static_cast<double>(b) - a) / synth::kSyntheticUnitsPerMetre;
      s += e, s2 += e * e, sz += a / synth::kSyntheticUnitsPerMetre;
      ++n;
    }
  }
  mean_m = s / n;
  std_m = std::sqrt(s2 / n - mean_m * mean_m);
  mean_z = sz / n;
}

TEST(SyntheticNoise, DepthErrorStdMatchesTheDisparityModel) {
  const NoiseModel nm;
  const float fb = 481.2f * nm.baseline_m;
  for (float distance : {1.0f, 2.0f}) {
    double sd = 0, mean = 0, z = 0;
    size_t n = 0;
    wall_noise(distance, sd, mean, z, n);
    ASSERT_GT(n, 15000u);
    EXPECT_NEAR(z, distance, 0.01);
    // First-order propagation: sigma_z = z^2 / (f b) sqrt(sigma_d^2 + q^2 / 12).
    const double predicted = synth::predicted_sigma_z(static_cast<float>(z), fb, nm.disparity_sigma_px, nm.disparity_quant_px);
    std::printf("wall at %.2f m: std %.2f mm, predicted %.2f mm (Nguyen 2012: %.2f mm), mean %.2f mm, %zu px\n", z,
                sd * 1e3, predicted * 1e3, synth::nguyen_sigma_z(static_cast<float>(z)) * 1e3, mean * 1e3, n);
    EXPECT_GT(sd, predicted / 2);  // the brief's bound
    EXPECT_LT(sd, predicted * 2);
    EXPECT_NEAR(sd / predicted, 1.0, 0.1);  // and in fact much closer
    EXPECT_LT(std::abs(mean), 0.1 * predicted);
  }
}

TEST(SyntheticNoise, NoiseOffIsExactWhateverTheOtherSettings) {
  SyntheticScene scene;
  const Pose pose = look_pose({0.2f, -0.2f, -1.2f}, 150, 5);
  SyntheticOptions a = render_options(false), b = render_options(false);
  b.noise.disparity_sigma_px = 1.0f;
  b.noise.dropout_prob = 0.5f;
  b.noise.lateral_sigma_px = 2.0f;
  b.noise.seed = 99;
  const Image<uint16_t> da = synth::render_depth(scene, a, pose, 3), db = synth::render_depth(scene, b, pose, 3);
  EXPECT_EQ(da.data, db.data);
  size_t valid = 0;
  for (uint16_t d : da.data) valid += d != 0;
  EXPECT_GT(valid, da.size() * 9 / 10);
}

TEST(SyntheticNoise, IndependentDropoutMatchesItsProbability) {
  SyntheticScene scene;
  const Pose pose = look_pose({0.2f, -0.2f, -1.2f}, 150, 5);
  SyntheticOptions exact = render_options(false), drop = render_options(true);
  drop.noise = only(false, 0.1f, false, false);
  const Image<uint16_t> a = synth::render_depth(scene, exact, pose, 5), b = synth::render_depth(scene, drop, pose, 5);
  size_t valid = 0, dropped = 0, changed = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a.data[k] == 0) continue;
    ++valid;
    if (b.data[k] == 0) ++dropped;
    else if (std::abs(static_cast<int>(a.data[k]) - b.data[k]) > 1) ++changed;
  }
  ASSERT_GT(valid, 200000u);
  const double fraction = static_cast<double>(dropped) / valid;
  EXPECT_NEAR(fraction, 0.1, 0.005);  // binomial std is 0.0006 here
  EXPECT_EQ(changed, 0u);             // without disparity noise the surviving depths are exact
}

TEST(SyntheticNoise, GrazingSurfacesDropOutBetweenTheRampAngles) {
  SyntheticScene scene;
  // Looking forward and up at the ceiling from 0.6 m below it: incidence runs from ~30 to ~80
  // degrees within range.
  const Pose pose = look_pose({0.3f, -0.9f, -2.6f}, 10, 35);
  SyntheticOptions exact = render_options(false), graze = render_options(true);
  graze.noise = only(false, 0.0f, true, false);
  const Image<uint16_t> a = synth::render_depth(scene, exact, pose, 1), b = synth::render_depth(scene, graze, pose, 1);
  const Intrinsics& k = exact.camera;
  size_t low = 0, low_missing = 0, high = 0, high_missing = 0, mid = 0, mid_missing = 0;
  for (int v = 0; v < exact.height; ++v) {
    for (int u = 0; u < exact.width; ++u) {
      const Eigen::Vector3f d = pose.topLeftCorner<3, 3>() * Eigen::Vector3f((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1);
      const float t = (-1.5f - pose(1, 3)) / d.y();  // the ceiling plane y = -1.5
      if (t <= 0 || a(u, v) == 0 || std::abs(a(u, v) / 5000.0f - t) > 1e-3f) continue;  // not the ceiling
      const float theta = std::acos(std::abs(d.normalized().y())) * 180.0f / static_cast<float>(M_PI);
      const bool missing = b(u, v) == 0;
      if (theta < 59.0f) ++low, low_missing += missing;
      else if (theta > 75.5f) ++high, high_missing += missing;
      else if (theta > 66.0f && theta < 69.0f) ++mid, mid_missing += missing;
    }
  }
  ASSERT_GT(low, 1000u);
  ASSERT_GT(high, 100u);
  ASSERT_GT(mid, 500u);
  EXPECT_EQ(low_missing, 0u);
  // All of them but the odd pixel on the beam's side faces right at the ceiling, whose depth
  // matches the ceiling's to 1 mm while its normal faces the camera.
  EXPECT_GE(high_missing, high - high / 1000);
  // Probability (theta - 60) / 15 averages 0.5 over 66..69 degrees.
  EXPECT_NEAR(static_cast<double>(mid_missing) / mid, 0.5, 0.06);
}

/// Fraction of the newly missing pixels with a visible occluder on the given side (+1: right,
/// -1: left) of the same row: a nearer pixel u' whose offset |u' - u| is at most the disparity
/// difference f b (1/z' - 1/z) (+2 px), i.e. one that hides u from a projector on that side.
double shadow_side_fraction(const Image<uint16_t>& exact, const Image<uint16_t>& shadowed, int side, size_t& missing) {
  const float fb = 481.2f * 0.075f;
  size_t with_occluder = 0;
  missing = 0;
  for (int v = 0; v < exact.height; ++v) {
    for (int u = 0; u < exact.width; ++u) {
      if (exact(u, v) == 0 || shadowed(u, v) != 0) continue;
      ++missing;
      const float z = exact(u, v) / 5000.0f;
      for (int du = 1; du <= static_cast<int>(fb / 0.4f); ++du) {
        const int x = u + side * du;
        if (x < 0 || x >= exact.width) break;
        const float zx = exact(x, v) / 5000.0f;
        if (zx > 0.0f && zx < z && du <= fb * (1.0f / zx - 1.0f / z) + 2.0f) {
          ++with_occluder;
          break;
        }
      }
    }
  }
  return missing ? static_cast<double>(with_occluder) / missing : 0.0;
}

TEST(SyntheticNoise, ProjectorShadowsFallOnTheFarSideOfDepthEdges) {
  SyntheticDataset ds(render_options(false));
  const Pose pose = ds.info().ground_truth[480].pose.cast<float>();  // door, plant, boxes, plank
  SyntheticOptions shadow = render_options(true);
  shadow.noise = only(false, 0.0f, false, true);
  const Image<uint16_t> exact = synth::render_depth(ds.scene(), ds.options(), pose, 480);
  const Image<uint16_t> right = synth::render_depth(ds.scene(), shadow, pose, 480);
  shadow.noise.baseline_m = -0.075f;  // projector on the other side
  const Image<uint16_t> left = synth::render_depth(ds.scene(), shadow, pose, 480);
  size_t n_right = 0, n_left = 0;
  const double right_ok = shadow_side_fraction(exact, right, +1, n_right);
  const double left_ok = shadow_side_fraction(exact, left, -1, n_left);
  std::printf("projector shadows: %zu px (+x projector), %zu px (-x); occluder on the projector side: %.3f, %.3f\n",
              n_right, n_left, right_ok, left_ok);
  EXPECT_GT(n_right, 500u);
  EXPECT_GT(n_left, 300u);
  EXPECT_LT(n_right, exact.size() / 10);
  EXPECT_GT(right_ok, 0.9);
  EXPECT_GT(left_ok, 0.9);
  // A projector on the right does not shadow the pixels a left one does: the two sets differ.
  size_t both = 0;
  for (size_t k = 0; k < exact.size(); ++k) both += exact.data[k] && !right.data[k] && !left.data[k];
  EXPECT_LT(both, std::min(n_right, n_left) / 2);
}

}  // namespace
}  // namespace hf::io
