// mm2m_sample: top-left pixel of each ratio x ratio block, divided by units_per_metre.
#include <gtest/gtest.h>

#include "hlsfusion/kernels.hpp"
#include "kernel_test_util.hpp"

namespace hf::test {
namespace {

Image<uint16_t> ramp_u16(int w, int h) {
  Image<uint16_t> in(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) in(x, y) = static_cast<uint16_t>(1 + x + 100 * y);
  return in;
}

class Mm2mSample : public ScheduleTest {};

TEST_P(Mm2mSample, TopLeftOfEachBlockInMetres) {
  const Image<uint16_t> in = ramp_u16(64, 32);
  for (int ratio : {1, 2, 4, 8}) {
    for (float units : {1000.0f, 5000.0f}) {
      SCOPED_TRACE("ratio " + std::to_string(ratio) + ", units " + std::to_string(units));
      Image<float> out;
      mm2m_sample(out, in, Mm2mParams{ratio, units}, GetParam());
      ASSERT_EQ(out.width, 64 / ratio);
      ASSERT_EQ(out.height, 32 / ratio);
      ASSERT_EQ(out.size(), static_cast<size_t>(out.width) * out.height);
      for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
          ASSERT_FLOAT_EQ(out(x, y), in(x * ratio, y * ratio) / units) << "at (" << x << ", " << y << ")";
    }
  }
}

TEST_P(Mm2mSample, ZeroStaysZeroAndFullRangeConverts) {
  Image<uint16_t> in(4, 2, 0);
  in(2, 0) = 65535;
  in(0, 1) = 1;
  Image<float> out;
  mm2m_sample(out, in, Mm2mParams{1, 1000.0f}, GetParam());
  EXPECT_EQ(out(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(out(2, 0), 65.535f);
  EXPECT_FLOAT_EQ(out(0, 1), 0.001f);
}

TEST_P(Mm2mSample, ResizesAPreviouslyUsedBuffer) {
  Image<float> out(3, 3, 7.0f);
  mm2m_sample(out, ramp_u16(16, 8), Mm2mParams{2, 1000.0f}, GetParam());
  EXPECT_EQ(out.width, 8);
  EXPECT_EQ(out.height, 4);
  EXPECT_FLOAT_EQ(out(7, 3), (1 + 14 + 100 * 6) / 1000.0f);
}

HF_INSTANTIATE_SCHEDULES(Mm2mSample);

}  // namespace
}  // namespace hf::test
