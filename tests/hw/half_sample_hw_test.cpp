// hw half_sample (src/kernels/half_sample/half_sample_hw.hpp) against ref on the lr2-trajectory
// frames, both pyramid steps (320x240 -> 160x120 -> 80x60) with ref's input at each: the thesis's
// 0.01 % mean relative error; plus the rules of the block mean on analytic blocks.
#include <gtest/gtest.h>

#include <stdexcept>

#include "eval/kernel_error.hpp"
#include "hw/image_frames.hpp"
#include "kernels/hw.hpp"
#include "kernels/ref.hpp"

namespace hf::test {
namespace {

TEST(HalfSampleHw, MeetsTheThesisTargetOnLr2Frames) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  for (bool noisy : {false, true}) {
    eval::KernelError total;
    for (const ImageFrame& f : image_frames()) {
      if (f.noisy != noisy) continue;
      for (int l = 1; l < kImageLevels; ++l) {
        Image<float> out;
        ASSERT_NO_THROW(hw::half_sample(ctx, out, f.pyramid[l - 1], HalfSampleParams{}));  // streams drained
        eval::merge(total, eval::compare_depth(f.pyramid[l], out));
      }
    }
    std::printf("half_sample, %s: %s\n", noisy ? "noisy" : "noise-free", describe(total).c_str());
    RecordProperty(noisy ? "noisy" : "noise_free", describe(total));
    SCOPED_TRACE(describe(total));
    EXPECT_GT(total.elements, 50000u);
    // Thesis target 0.01 %; measured 0.0002 % both, max abs 1.9e-5 m (hs_depth_t's rounding of
    // the input and the 3 e_delta limit), no validity mismatches.
    EXPECT_LE(total.mean_rel_error_pct, 0.01);
    EXPECT_LE(total.max_abs_error, 1e-4);
    EXPECT_LE(total.validity_mismatches, 10u);
  }
}

TEST(HalfSampleHw, ConstantImageStaysConstant) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  for (int w : {2, 6, 8, 13, 320}) {
    const Image<float> in(w, 10, 2.25f);  // a multiple of hs_depth_t's step: exact
    Image<float> out;
    hw::half_sample(ctx, out, in, HalfSampleParams{});
    ASSERT_EQ(out.width, w / 2);
    ASSERT_EQ(out.height, 5);
    for (float v : out.data) ASSERT_EQ(v, 2.25f) << "width " << w;
  }
}

TEST(HalfSampleHw, DividesByEachCount) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  // One 2x2 block per count: top-left 1.0 m, the others near (kept) or 1 m away (dropped).
  const float far = 2.0f;
  const float blocks[4][4] = {{1.0f, far, far, far},         // count 1
                              {1.0f, 1.25f, far, far},       // count 2
                              {1.0f, 1.25f, 1.125f, far},    // count 3
                              {1.0f, 1.25f, 1.125f, 0.875f}};  // count 4
  Image<float> in(8, 2);
  for (int b = 0; b < 4; ++b) {
    in(2 * b, 0) = blocks[b][0];
    in(2 * b + 1, 0) = blocks[b][1];
    in(2 * b, 1) = blocks[b][2];
    in(2 * b + 1, 1) = blocks[b][3];
  }
  Image<float> ref, out;
  ref::half_sample(ref, in, HalfSampleParams{});
  hw::half_sample(ctx, out, in, HalfSampleParams{});
  EXPECT_EQ(out(0, 0), 1.0f);
  EXPECT_EQ(out(1, 0), 1.125f);
  EXPECT_NEAR(out(2, 0), (1.0 + 1.25 + 1.125) / 3, 1e-6);  // x (1/3) in fixed point
  EXPECT_EQ(out(3, 0), 1.0625f);
  for (int b = 0; b < 4; ++b) EXPECT_NEAR(out(b, 0), ref(b, 0), 1e-6) << "count " << b + 1;
}

TEST(HalfSampleHw, OddSizesDropTheLastRowAndColumnAsRef) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<float> in(7, 5);
  for (size_t i = 0; i < in.data.size(); ++i) in.data[i] = 1.0f + 0.0625f * static_cast<float>(i % 5);
  Image<float> ref, out;
  ref::half_sample(ref, in, HalfSampleParams{});
  hw::half_sample(ctx, out, in, HalfSampleParams{});
  ASSERT_EQ(out.width, ref.width);
  ASSERT_EQ(out.height, ref.height);
  for (size_t i = 0; i < out.data.size(); ++i) EXPECT_NEAR(out.data[i], ref.data[i], 1e-6) << i;
}

TEST(HalfSampleHw, RejectsImagesBeyondTheDesign) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<float> out;
  EXPECT_THROW(hw::half_sample(ctx, out, Image<float>(644, 4, 1.0f), HalfSampleParams{}), InputError);
}

}  // namespace
}  // namespace hf::test
