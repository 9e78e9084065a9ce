// The image kernels' cost model (src/eval/hw_cost_images.cpp) against the thesis's HLS estimates
// (SPEC table 4.1): the designs match the thesis's (II=1 streams, same PEs), so the cycle counts
// must agree within 10 % at the thesis configuration and scale with the frame size.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/hw_cost_model.hpp"

namespace hf::eval {
namespace {

TEST(HwCostImages, AgreesWithTheThesisAtItsConfiguration) {
  const HwCostInputs in;  // 640x480, ratio 2, three levels
  for (const HwCostEstimate& e : {hw_cost_mm2m_sample(in), hw_cost_bilateral_filter(in), hw_cost_half_sample(in),
                                  hw_cost_depth2vertex(in), hw_cost_vertex2normal(in)}) {
    SCOPED_TRACE(e.kernel + ": " + e.formula);
    ASSERT_GT(e.thesis_ms, 0.0);
    EXPECT_NEAR(e.ms, e.cycles * kHwClockNs * 1e-6, 1e-12);
    EXPECT_LE(std::fabs(e.ms / e.thesis_ms - 1.0), 0.10);
    EXPECT_GT(e.in_word_bytes, 0);
    EXPECT_GT(e.out_word_bytes, 0);
    EXPECT_FALSE(e.formula.empty());
  }
  EXPECT_EQ(hw_cost_mm2m_sample(in).cycles, 480.0 * 80);        // 8 pixels per cycle
  EXPECT_EQ(hw_cost_depth2vertex(in).cycles, 76800.0 + 19200 + 4800);
  EXPECT_EQ(hw_cost_half_sample(in).cycles, (76800.0 + 19200) / 4);  // 4 PEs, both levels
}

TEST(HwCostImages, ScalesWithTheComputeSize) {
  HwCostInputs in;
  in.ratio = 4;  // 160x120
  const HwCostEstimate d = hw_cost_depth2vertex(in);
  EXPECT_EQ(d.cycles, 19200.0 + 4800 + 1200);
  EXPECT_NEAR(d.thesis_ms, 1.0 * d.cycles / 100800, 1e-12);
  in.levels = 1;
  EXPECT_EQ(hw_cost_half_sample(in).cycles, 0.0);  // one level: no half_sample call
}

}  // namespace
}  // namespace hf::eval
