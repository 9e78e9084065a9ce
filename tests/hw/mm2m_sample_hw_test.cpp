// hw mm2m_sample (src/kernels/mm2m_sample/mm2m_sample_hw.hpp) against ref: float arithmetic with
// ref's division, so every ratio and width must match bit for bit (thesis table 4.1: 0 %).
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "eval/kernel_error.hpp"
#include "hw/image_frames.hpp"
#include "kernels/hw.hpp"
#include "kernels/ref.hpp"

namespace hf::test {
namespace {

bool bitwise_equal(const Image<float>& a, const Image<float>& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)) == 0;
}

TEST(Mm2mSampleHw, EqualsRefOnLr2FramesAtEveryRatio) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  for (const ImageFrame& f : image_frames()) {
    for (int ratio : {1, 2, 4, 8}) {
      SCOPED_TRACE(f.name() + ", ratio " + std::to_string(ratio));
      const Mm2mParams p{ratio, f.raw.units_per_metre};
      Image<float> ref, hw;
      ref::mm2m_sample(ref, f.raw.depth, p);
      ASSERT_NO_THROW(hw::mm2m_sample(ctx, hw, f.raw.depth, p));  // streams drained (StreamHygiene)
      const eval::KernelError e = eval::compare_depth(ref, hw);
      EXPECT_EQ(e.mean_rel_error_pct, 0.0) << describe(e);
      EXPECT_EQ(e.max_abs_error, 0.0) << describe(e);
      EXPECT_EQ(e.validity_mismatches, 0u) << describe(e);
      EXPECT_GT(e.elements, 0u);
      EXPECT_TRUE(bitwise_equal(ref, hw));
    }
  }
}

TEST(Mm2mSampleHw, WidthsNotAMultipleOfTheWordArePadded) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  // 8 pixels per input word, 4 per output word: odd sizes exercise both pads.
  for (int w : {1, 7, 9, 13, 30, 637}) {
    Image<uint16_t> in(w, 11);
    for (size_t i = 0; i < in.data.size(); ++i) in.data[i] = static_cast<uint16_t>((i * 7919) % 6000);
    for (int ratio : {1, 2, 4, 8}) {
      SCOPED_TRACE("width " + std::to_string(w) + ", ratio " + std::to_string(ratio));
      Image<float> ref, hw;
      ref::mm2m_sample(ref, in, Mm2mParams{ratio, 1000.0f});
      hw::mm2m_sample(ctx, hw, in, Mm2mParams{ratio, 1000.0f});
      EXPECT_TRUE(bitwise_equal(ref, hw));
    }
  }
}

TEST(Mm2mSampleHw, ZeroStaysZeroAndUnitsAreHonoured) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<uint16_t> in(16, 4, 0);
  in(2, 2) = 5000;
  Image<float> hw;
  hw::mm2m_sample(ctx, hw, in, Mm2mParams{2, 5000.0f});
  for (int y = 0; y < hw.height; ++y)
    for (int x = 0; x < hw.width; ++x) EXPECT_EQ(hw(x, y), x == 1 && y == 1 ? 1.0f : 0.0f) << x << ", " << y;
}

TEST(Mm2mSampleHw, RejectsWhatTheDesignCannotDo) {
  hw::HwContext ctx;  // this test's own hw buffers and counts
  Image<float> out;
  EXPECT_THROW(hw::mm2m_sample(ctx, out, Image<uint16_t>(16, 8), Mm2mParams{3, 1000.0f}), InputError);
  EXPECT_THROW(hw::mm2m_sample(ctx, out, Image<uint16_t>(641, 8), Mm2mParams{2, 1000.0f}), InputError);
  EXPECT_THROW(hw::mm2m_sample(ctx, out, Image<uint16_t>(64, 481), Mm2mParams{2, 1000.0f}), InputError);
}

}  // namespace
}  // namespace hf::test
