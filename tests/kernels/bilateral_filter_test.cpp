// bilateral_filter against SPEC.md: w = gs(i) gs(j) exp(-(I_n - I_c)^2 / (2 e_d^2)),
// gs(i) = exp(-i^2 / (2 delta^2)), out = sum(w I_n) / sum(w) over non-zero neighbours; zero centre -> 0.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"
#include "support/compare.hpp"

namespace hf::test {
namespace {

/// Direct evaluation of the SPEC formula at an interior pixel, in double.
double bilateral_reference(const Image<float>& in, int x, int y, const BilateralParams& p) {
  const double c = in(x, y);
  if (c == 0) return 0;
  double t = 0, s = 0;
  for (int j = -p.radius; j <= p.radius; ++j) {
    for (int i = -p.radius; i <= p.radius; ++i) {
      const double n = in(x + i, y + j);
      if (n <= 0) continue;
      const double gs_i = std::exp(-(i * i) / (2.0 * p.gaussian_delta * p.gaussian_delta));
      const double gs_j = std::exp(-(j * j) / (2.0 * p.gaussian_delta * p.gaussian_delta));
      const double w = gs_i * gs_j * std::exp(-(n - c) * (n - c) / (2.0 * p.e_delta_m * p.e_delta_m));
      t += w * n;
      s += w;
    }
  }
  return t / s;
}

Image<float> random_depth(int w, int h, unsigned seed, double hole_fraction) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> depth(1.0f, 1.4f);
  std::uniform_real_distribution<double> u(0, 1);
  Image<float> img(w, h);
  for (float& v : img.data) v = u(rng) < hole_fraction ? 0.0f : depth(rng);
  return img;
}

class BilateralFilter : public ScheduleTest {};

TEST_P(BilateralFilter, ConstantImageUnchanged) {
  const Image<float> in(23, 17, 1.734f);
  Image<float> out;
  bilateral_filter(out, in, BilateralParams{}, GetParam());
  // hw: depth_t's 2^-10 m step, rounded (<= 4.9e-4 m).
  EXPECT_TRUE(images_near(out, in, tol(GetParam(), 1e-6, 4.9e-4)));
}

TEST_P(BilateralFilter, HolesStayZeroAndAreSkippedByNeighbours) {
  Image<float> in(24, 18, 1.5f);
  for (int y = 1; y < in.height; y += 4)
    for (int x = (y % 3); x < in.width; x += 5) in(x, y) = 0.0f;
  in(0, 0) = 0.0f;
  in(23, 17) = 0.0f;
  // A huge range sigma gives a zero neighbour almost full weight, so only skipping it keeps 1.5.
  for (float e_delta : {0.1f, 10.0f}) {
    SCOPED_TRACE("e_delta " + std::to_string(e_delta));
    BilateralParams p;
    p.e_delta_m = e_delta;
    Image<float> out;
    bilateral_filter(out, in, p, GetParam());
    EXPECT_TRUE(images_near(out, in, 1e-6));
  }
}

TEST_P(BilateralFilter, DepthStepEdgePreserved) {
  Image<float> in(20, 14);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) in(x, y) = x < 9 ? 1.0f : 2.0f;
  Image<float> out;
  bilateral_filter(out, in, BilateralParams{}, GetParam());
  EXPECT_TRUE(images_near(out, in, 1e-3));

  // With a 1 m range sigma the edge must blur: proves the range term is what preserved it.
  BilateralParams wide;
  wide.e_delta_m = 1.0f;
  bilateral_filter(out, in, wide, GetParam());
  EXPECT_GT(out(8, 7), 1.05f);
  EXPECT_LT(out(9, 7), 1.95f);
}

TEST_P(BilateralFilter, InteriorMatchesSpecFormula) {
  const Image<float> in = random_depth(21, 15, 7u, 0.1);
  for (float e_delta : {0.1f, 0.25f}) {
    SCOPED_TRACE("e_delta " + std::to_string(e_delta));
    BilateralParams p;
    p.e_delta_m = e_delta;
    Image<float> out;
    bilateral_filter(out, in, p, GetParam());
    ASSERT_EQ(out.width, in.width);
    ASSERT_EQ(out.height, in.height);
    for (int y = p.radius; y < in.height - p.radius; ++y)
      for (int x = p.radius; x < in.width - p.radius; ++x)
        // hw: the piecewise-linear range weight (src/hw/bilateral_exp_pwl.hpp) on this image's
        // 0.4 m jumps moves a pixel by up to 13 mm (measured); real frames: docs/RESULTS.md.
        ASSERT_NEAR(out(x, y), bilateral_reference(in, x, y, p), tol(GetParam(), 1e-5, 0.02))
            << "at (" << x << ", " << y << ")";
  }
}

TEST_P(BilateralFilter, HandComputedPixel) {
  // The 5x5 window around (3, 3) of a 7x7 image touches no border; it holds a hole and outliers.
  Image<float> in(7, 7, 0.0f);
  const float vals[5][5] = {{1.00f, 1.02f, 0.00f, 1.30f, 1.01f},
                            {0.98f, 1.05f, 1.10f, 1.04f, 1.00f},
                            {1.20f, 1.03f, 1.06f, 0.97f, 1.50f},
                            {1.01f, 0.00f, 1.02f, 1.08f, 1.04f},
                            {1.00f, 1.12f, 1.05f, 0.99f, 1.03f}};
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) in(1 + i, 1 + j) = vals[j][i];
  Image<float> out;
  bilateral_filter(out, in, BilateralParams{}, GetParam());
  const double expected = bilateral_reference(in, 3, 3, BilateralParams{});
  EXPECT_NEAR(out(3, 3), expected, tol(GetParam(), 1e-6, 1e-3));  // hw: depth_t step + pwl exp
  // The range weight must matter here: the plain Gaussian average differs by > 5 mm.
  BilateralParams flat;
  flat.e_delta_m = 100.0f;
  EXPECT_GT(std::fabs(expected - bilateral_reference(in, 3, 3, flat)), 5e-3);
}

TEST_P(BilateralFilter, ZeroCentreGivesZero) {
  Image<float> in(9, 9, 1.2f);
  in(4, 4) = 0.0f;
  Image<float> out;
  bilateral_filter(out, in, BilateralParams{}, GetParam());
  EXPECT_EQ(out(4, 4), 0.0f);
  EXPECT_NEAR(out(3, 4), 1.2f, tol(GetParam(), 1e-6, 4.9e-4));  // hw: depth_t's step
}

HF_INSTANTIATE_SCHEDULES(BilateralFilter);

}  // namespace
}  // namespace hf::test
