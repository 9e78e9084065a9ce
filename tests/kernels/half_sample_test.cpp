// half_sample (SLAMBench halfSampleRobustImage): each output pixel averages the pixels of its 2x2
// block within 3 * e_delta of the block's top-left pixel, which always counts.
#include <gtest/gtest.h>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"
#include "support/compare.hpp"

namespace hf::test {
namespace {

/// A 2x2 image holding one block: top-left a, top-right b, bottom-left c, bottom-right d.
Image<float> block(float a, float b, float c, float d) {
  Image<float> in(2, 2);
  in(0, 0) = a;
  in(1, 0) = b;
  in(0, 1) = c;
  in(1, 1) = d;
  return in;
}

float half_of(const Image<float>& in, float e_delta, Schedule s) {
  Image<float> out;
  half_sample(out, in, HalfSampleParams{e_delta}, s);
  EXPECT_EQ(out.width, 1);
  EXPECT_EQ(out.height, 1);
  return out.empty() ? -1.0f : out(0, 0);
}

class HalfSample : public ScheduleTest {};

TEST_P(HalfSample, ConstantImageUnchangedAtHalfSize) {
  const Image<float> in(32, 18, 2.25f);
  Image<float> out;
  half_sample(out, in, HalfSampleParams{}, GetParam());
  EXPECT_TRUE(images_near(out, Image<float>(16, 9, 2.25f), 1e-6));
}

TEST_P(HalfSample, OddSizesRoundDown) {
  Image<float> out;
  half_sample(out, Image<float>(9, 7, 1.0f), HalfSampleParams{}, GetParam());
  EXPECT_EQ(out.width, 4);
  EXPECT_EQ(out.height, 3);
}

/// hw: hs_depth_t's 2^-16 m step (1.5e-5), rounded, and the 1/3 multiply.
double half_sample_tol(Schedule s) { return tol(s, 1e-6, 1.6e-5); }

TEST_P(HalfSample, AveragesBlocksIndependently) {
  Image<float> in(4, 2);
  const float v[2][4] = {{1.0f, 1.1f, 2.0f, 2.2f}, {1.2f, 1.3f, 2.1f, 2.3f}};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) in(x, y) = v[y][x];
  Image<float> out;
  half_sample(out, in, HalfSampleParams{}, GetParam());
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_NEAR(out(0, 0), 1.15f, half_sample_tol(GetParam()));
  EXPECT_NEAR(out(1, 0), 2.15f, half_sample_tol(GetParam()));
}

TEST_P(HalfSample, OutlierBeyondThreeSigmaDropped) {
  const Schedule s = GetParam();
  EXPECT_NEAR(half_of(block(1.0f, 1.1f, 1.2f, 1.5f), 0.1f, s), 1.1f, half_sample_tol(GetParam()));   // 1.5 is 0.5 away
  EXPECT_NEAR(half_of(block(1.0f, 0.6f, 1.0f, 1.0f), 0.1f, s), 1.0f, half_sample_tol(GetParam()));   // 0.6 is 0.4 away
  EXPECT_NEAR(half_of(block(1.0f, 1.25f, 1.0f, 1.0f), 0.1f, s), 1.0625f, half_sample_tol(GetParam()));  // 0.25 counts
  // The threshold follows e_delta: at 0.2 (0.6 m) the 0.5 m pixel is kept.
  EXPECT_NEAR(half_of(block(1.0f, 1.1f, 1.2f, 1.5f), 0.2f, s), 1.2f, half_sample_tol(GetParam()));
}

TEST_P(HalfSample, TopLeftPixelAlwaysCounts) {
  const Schedule s = GetParam();
  // The other three agree with each other but not with the top-left: only it remains.
  EXPECT_NEAR(half_of(block(2.0f, 1.0f, 1.0f, 1.0f), 0.1f, s), 2.0f, half_sample_tol(GetParam()));
}

TEST_P(HalfSample, AllZeroBlockGivesZero) {
  const Schedule s = GetParam();
  EXPECT_EQ(half_of(block(0.0f, 0.0f, 0.0f, 0.0f), 0.1f, s), 0.0f);
  // A valid top-left with holes: the holes are more than 0.3 m away and are dropped.
  EXPECT_NEAR(half_of(block(1.0f, 0.0f, 0.0f, 1.1f), 0.1f, s), 1.05f, half_sample_tol(GetParam()));
}

HF_INSTANTIATE_SCHEDULES(HalfSample);

}  // namespace
}  // namespace hf::test
