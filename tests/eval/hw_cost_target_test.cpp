// The cost model and the synthesis target agree: its clock is hls/settings.tcl's, and it knows
// the maxima of src/hw/hw_limits.hpp (a configuration beyond them is flagged in every formula).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "eval/hw_cost_model.hpp"

namespace hf::test {
namespace {

TEST(HwCostTarget, ClockIsTheOneOfHlsSettings) {
  std::ifstream in(std::string(HF_SOURCE_DIR) + "/hls/settings.tcl");
  ASSERT_TRUE(in) << "hls/settings.tcl";
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(\nset hf_clock_ns ([0-9.]+))")));
  EXPECT_DOUBLE_EQ(std::stod(m[1]), eval::kHwClockNs);
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(\nset hf_part xc7z020)"))) << "the default part is the thesis's";
}

TEST(HwCostTarget, FlagsConfigurationsBeyondTheSynthesisMaxima) {
  eval::HwCostInputs in;  // 640x480 at ratio 2, 256^3: the thesis's configuration
  EXPECT_TRUE(eval::fits_synthesis_target(in));
  for (const eval::HwCostEstimate& e : eval::hw_cost_model(in))
    EXPECT_EQ(e.formula.find("beyond the synthesis target"), std::string::npos) << e.kernel;
  in.ratio = 1;
  EXPECT_FALSE(eval::fits_synthesis_target(in));
  for (const eval::HwCostEstimate& e : eval::hw_cost_model(in))
    EXPECT_NE(e.formula.find("beyond the synthesis target"), std::string::npos) << e.kernel;
  in.ratio = 2;
  in.volume_resolution = 512;
  EXPECT_FALSE(eval::fits_synthesis_target(in));
}

}  // namespace
}  // namespace hf::test
