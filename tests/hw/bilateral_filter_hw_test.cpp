// hw bilateral_filter (src/kernels/bilateral_filter/bilateral_filter_hw.hpp) against ref on the
// lr2-trajectory frames: the default design (the thesis's 5x5 with the piecewise-linear exp) must
// meet the thesis's 0.03 % mean relative error; the four variants of the accuracy table (window
// 5x5 / 3x3 x exact / piecewise-linear exp) are each measured against ref of their own radius.
#include <gtest/gtest.h>

#include <stdexcept>

#include "eval/kernel_error.hpp"
#include "hw/image_frames.hpp"
#include "kernels/bilateral_filter/bilateral_filter_hw_variants.hpp"
#include "kernels/hw.hpp"
#include "kernels/ref.hpp"

namespace hf::test {
namespace {

/// One variant over all frames (noisy and noise-free) against ref of the same radius.
eval::KernelError measure(int radius, hw::RangeExp e, bool noisy) {
  eval::KernelError total;
  hw::HwContext ctx;
  const BilateralParams p{radius, 4.0f, 0.1f};
  for (const ImageFrame& f : image_frames()) {
    if (f.noisy != noisy) continue;
    Image<float> ref, out;
    ref::bilateral_filter(ref, f.depth, p);
    hw::bilateral_filter_variant(ctx, out, f.depth, p, e);  // throws if a stream was left unread
    eval::merge(total, eval::compare_depth(ref, out));
  }
  return total;
}

struct Bound {
  double mean_pct, max_abs;
  uint64_t mismatches;
};

void expect_within(const eval::KernelError& e, const Bound& b, const std::string& what) {
  SCOPED_TRACE(what + ": " + describe(e));
  EXPECT_GT(e.elements, 100000u);
  EXPECT_LE(e.mean_rel_error_pct, b.mean_pct);
  EXPECT_LE(e.max_abs_error, b.max_abs);
  EXPECT_LE(e.validity_mismatches, b.mismatches);
}

TEST(BilateralFilterHw, DefaultDesignMeetsTheThesisTargetOnLr2Frames) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  for (bool noisy : {false, true}) {
    eval::KernelError total;
    for (const ImageFrame& f : image_frames()) {
      if (f.noisy != noisy) continue;
      Image<float> ref, out;
      ref::bilateral_filter(ref, f.depth, BilateralParams{});
      ASSERT_NO_THROW(hw::bilateral_filter(ctx, out, f.depth, BilateralParams{}));
      eval::merge(total, eval::compare_depth(ref, out));
    }
    RecordProperty(noisy ? "noisy" : "noise_free", describe(total));
    std::printf("bilateral 5x5 pwl (default), %s: %s\n", noisy ? "noisy" : "noise-free", describe(total).c_str());
    // Thesis target 0.03 %; measured 0.0082 % (noise-free) / 0.0067 % (noisy), max abs 5.2e-2 /
    // 6.2e-2 m (a few pixels beside depth edges, where the pwl weighs the far side differently),
    // no validity mismatches (only a depth below depth_t's half step could turn into a hole).
    expect_within(total, {0.03, 0.1, 10}, noisy ? "noisy" : "noise-free");
  }
}

TEST(BilateralFilterHw, VariantsOfTheAccuracyTable) {
  for (int radius : {2, 1})
    for (hw::RangeExp e : {hw::RangeExp::pwl, hw::RangeExp::exact})
      for (bool noisy : {false, true}) {
        const eval::KernelError err = measure(radius, e, noisy);
        const std::string name = std::string(radius == 2 ? "5x5 " : "3x3 ") + hw::range_exp_name(e) + ", " +
                                 (noisy ? "noisy" : "noise-free");
        std::printf("bilateral %s: %s\n", name.c_str(), describe(err).c_str());
        RecordProperty(name, describe(err));
        // Measured (noise-free / noisy): 5x5 pwl 0.0082 / 0.0067 %, 5x5 exact 0.0034 / 0.0043 %,
        // 3x3 pwl 0.0065 / 0.0060 %, 3x3 exact 0.0042 / 0.0048 %; max abs up to 6.2e-2 m (pwl)
        // and 8.5e-4 m (exact: depth_t's rounding, weighted); no validity mismatches.
        const double max_abs = e == hw::RangeExp::pwl ? 0.1 : 2e-3;
        expect_within(err, {0.03, max_abs, 10}, name);
      }
}

TEST(BilateralFilterHw, ConstantImageStaysConstant) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  // 1.5 m is a multiple of depth_t's 2^-10 m step, so only bf_calc_t's truncation of w * I
  // (2^-20 per term, the quotient below the true mean) moves the result: < 4 ulp of 2^-20.
  const Image<float> in(37, 23, 1.5f);
  for (int radius : {1, 2})
    for (hw::RangeExp e : {hw::RangeExp::pwl, hw::RangeExp::exact}) {
      Image<float> out;
      hw::bilateral_filter_variant(ctx, out, in, BilateralParams{radius, 4.0f, 0.1f}, e);
      ASSERT_EQ(out.width, in.width);
      ASSERT_EQ(out.height, in.height);
      for (float v : out.data) ASSERT_NEAR(v, 1.5f, 4.0 / (1 << 20)) << "radius " << radius << ", " << hw::range_exp_name(e);
    }
}

TEST(BilateralFilterHw, HolesStayHolesAndAZeroNeighbourIsSkipped) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<float> in(9, 9, 2.0f);
  in(4, 4) = 0.0f;
  in(1, 1) = 0.0f;
  Image<float> out;
  hw::bilateral_filter(ctx, out, in, BilateralParams{});
  EXPECT_EQ(out(4, 4), 0.0f);
  EXPECT_EQ(out(1, 1), 0.0f);
  EXPECT_EQ(out(2, 2), 2.0f);  // its neighbours (1, 1) and (4, 4) are skipped, the rest are 2
}

TEST(BilateralFilterHw, RejectsRadiiWithoutADesign) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<float> out;
  const Image<float> in(8, 8, 1.0f);
  EXPECT_THROW(hw::bilateral_filter(ctx, out, in, BilateralParams{3, 4.0f, 0.1f}), InputError);
  EXPECT_THROW(hw::bilateral_filter(ctx, out, in, BilateralParams{0, 4.0f, 0.1f}), InputError);
  EXPECT_THROW(hw::bilateral_filter(ctx, out, Image<float>(641, 8, 1.0f), BilateralParams{}), InputError);
  EXPECT_THROW(hw::bilateral_filter(ctx, out, in, BilateralParams{2, 4.0f, 0.005f}), InputError);
}

}  // namespace
}  // namespace hf::test
