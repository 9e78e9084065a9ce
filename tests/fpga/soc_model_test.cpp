// The timed SoC model against the thesis's measurements (tables 5.2 and 5.4, figure 5.6a) with
// the one zynq7020 part description, and its answers to questions the thesis left open.
#include <gtest/gtest.h>

#include <stdexcept>

#include "fpga/model/part.hpp"
#include "fpga/model/soc_model.hpp"
#include "fpga/model/thesis_figures.hpp"
#include "support/compare.hpp"

namespace hf::fpga {
namespace {

using test::relative_error;

ModelResult run(Arch a, const std::string& part = "zynq7020", int hybrid_ports = 2) {
  ModelOptions o;
  o.arch = a;
  o.part = part;
  o.hybrid_ports = hybrid_ports;
  return simulate(o);
}

TEST(SocModel, Table52IsolatedKernelTimesWithinTenPercent) {
  const ModelResult r = run(Arch::coexistence);
  ASSERT_EQ(r.kernels.size(), 5u);
  for (const KernelTiming& k : r.kernels) {
    const thesis::KernelFigure* t = thesis::table52(k.name);
    ASSERT_NE(t, nullptr) << k.name;
    EXPECT_LT(std::abs(relative_error(k.isolated_ms, t->actual_ms)), 0.10) << k.name << ": " << k.isolated_ms << " ms";
    // Without the port bound, the design's own loop: the thesis's HLS report.
    EXPECT_LT(std::abs(relative_error(k.hls_estimate_ms, t->hls_report_ms)), 0.10) << k.name << ": " << k.hls_estimate_ms;
  }
}

TEST(SocModel, Figure56aSingleFrameLatencyWithinTenPercent) {
  const ModelResult r = run(Arch::coexistence);
  EXPECT_LT(std::abs(relative_error(r.single_frame_latency_ms, thesis::kSingleFrameMeasuredMs)), 0.10) << r.single_frame_latency_ms;
  // The thesis's own arithmetic from isolated times (5.09 ms) is what the contention-free plan gives.
  EXPECT_LT(std::abs(relative_error(r.theory_latency_ms, thesis::kSingleFrameTheoryMs)), 0.03) << r.theory_latency_ms;
}

TEST(SocModel, Table54ChainedArchitecturesWithinTenPercent) {
  for (Arch a : {Arch::block, Arch::hls}) {
    const ModelResult r = run(a);
    const thesis::ArchFigure* t = thesis::table54(a);
    ASSERT_NE(t, nullptr);
    EXPECT_LT(std::abs(relative_error(r.initiation_interval_ms, t->ii_ms)), 0.10) << arch_name(a) << " II " << r.initiation_interval_ms;
    EXPECT_LT(std::abs(relative_error(r.iteration_latency_ms, t->latency_ms)), 0.10) << arch_name(a) << " IL " << r.iteration_latency_ms;
    // No frame-level pipelining: one frame's level calls run before the next frame's.
    EXPECT_NEAR(r.initiation_interval_ms, r.iteration_latency_ms, 1e-9);
  }
}

TEST(SocModel, CoexistenceLatencyWithinTenPercentAndDramLimitsItsInterval) {
  const ModelResult r = run(Arch::coexistence);
  const thesis::ArchFigure* t = thesis::table54(Arch::coexistence);
  EXPECT_LT(std::abs(relative_error(r.iteration_latency_ms, t->latency_ms)), 0.10) << r.iteration_latency_ms;
  // Frames overlap: the interval is well under the latency, and shared DRAM stretches it past the
  // contention-free plan (the busiest accelerator's isolated work per frame) toward the measured
  // 2.53 ms. docs/fpga.md: the model reaches 2.15 ms; the rest is not explained by DRAM bandwidth.
  EXPECT_LT(r.initiation_interval_ms, 0.5 * r.iteration_latency_ms);
  EXPECT_GT(r.initiation_interval_ms, r.theory_ii_ms * 1.03);
  EXPECT_LT(r.initiation_interval_ms, t->ii_ms);
  EXPECT_EQ(r.bottleneck.rfind("DDR", 0), 0u) << r.bottleneck;
}

TEST(SocModel, APsInOneBlockingProgramOrderDoesNotExplainTheCoexistenceInterval) {
  // docs/fpga.md's candidate "PS scheduling in the thesis's bare-metal software": the PS issues
  // every call in the contention-free pipelined order and waits on each. Frames then start as soon
  // as the order allows, which lengthens the latency toward the measured 6.02 ms, but the interval
  // is still what the DRAM and the busiest accelerator allow, short of the measured 2.53 ms.
  const ModelResult free_issue = run(Arch::coexistence);
  ModelOptions o;
  o.ps_program_order = true;
  const ModelResult in_order = simulate(o);
  const thesis::ArchFigure* t = thesis::table54(Arch::coexistence);
  EXPECT_GT(in_order.iteration_latency_ms, free_issue.iteration_latency_ms * 1.02);
  EXPECT_LT(std::abs(relative_error(in_order.iteration_latency_ms, t->latency_ms)), 0.10) << in_order.iteration_latency_ms;
  EXPECT_NEAR(in_order.initiation_interval_ms, free_issue.initiation_interval_ms, 0.02 * free_issue.initiation_interval_ms);
  EXPECT_LT(in_order.initiation_interval_ms, 0.9 * t->ii_ms);
  // Unpipelined architectures have one order already: the option changes nothing there.
  o.arch = Arch::block;
  EXPECT_NEAR(simulate(o).initiation_interval_ms, run(Arch::block).initiation_interval_ms, 1e-9);
}

TEST(SocModel, ChainedBottlenecksAreThePortsTheThesisNamed) {
  // HLS-level: one DMA moves the 256-bit element in four 64-bit beats (thesis 5.4.3).
  EXPECT_NE(run(Arch::hls).bottleneck.find("port 0 write (L0)"), std::string::npos);
  // Block-level: the 128-bit point streams in two beats (figure 5.12's red labels).
  const std::string b = run(Arch::block).bottleneck;
  EXPECT_TRUE(b.find("port 3 write (L0)") != std::string::npos || b.find("port 4 write (L0)") != std::string::npos) << b;
}

TEST(SocModel, HybridSplitsTheFatElementButTheSharedWindowLimitsLevelsOneAndTwo) {
  const ModelResult hls = run(Arch::hls), h2 = run(Arch::hybrid, "zynq7020", 2), h4 = run(Arch::hybrid, "zynq7020", 4),
                    block = run(Arch::block);
  EXPECT_LT(h2.initiation_interval_ms, 0.7 * hls.initiation_interval_ms);
  EXPECT_LT(h4.initiation_interval_ms, h2.initiation_interval_ms);
  // Two ports: level 0 at block-level speed, but the shared window takes one pixel per cycle at
  // levels 1-2 where block-level's half_sample takes four: slower than block-level overall.
  EXPECT_GT(h2.initiation_interval_ms, block.initiation_interval_ms);
  EXPECT_NE(h2.bottleneck.find("stage 2 (shared window) (L1,L2)"), std::string::npos) << h2.bottleneck;
}

TEST(SocModel, TheBiggerPartIsFasterForEveryArchitecture) {
  for (Arch a : {Arch::coexistence, Arch::block, Arch::hls, Arch::hybrid})
    EXPECT_LT(run(a, "zu9eg").initiation_interval_ms, 0.5 * run(a).initiation_interval_ms) << arch_name(a);
}

TEST(SocModel, ActivitiesCoverEveryCallOfEveryFrame) {
  ModelOptions o;
  o.arch = Arch::coexistence;
  o.frames = 4;
  const ModelResult r = simulate(o);
  int calls = 0;
  for (const TimedActivity& a : r.activities) {
    EXPECT_LE(a.start_ms, a.end_ms) << a.unit << " " << a.task;
    if (a.unit == "depth2vertex" && a.task.rfind("depth2vertex", 0) == 0) ++calls;
  }
  EXPECT_EQ(calls, 3 * 4);  // three levels, four frames
  EXPECT_EQ(r.calls.size(), 10u);
}

TEST(SocModel, RejectsWhatNoDesignSupports) {
  ModelOptions o;
  o.part = "virtex2";
  EXPECT_THROW(simulate(o), std::invalid_argument);
  o = ModelOptions{};
  o.ratio = 3;
  EXPECT_THROW(simulate(o), std::invalid_argument);
  o = ModelOptions{};
  o.bilateral_radius = 3;
  EXPECT_THROW(simulate(o), std::invalid_argument);
  o = ModelOptions{};
  o.arch = Arch::hybrid;
  o.hybrid_ports = 3;
  EXPECT_THROW(simulate(o), std::invalid_argument);
  o = ModelOptions{};
  o.frames = 2;
  EXPECT_THROW(simulate(o), std::invalid_argument);
  o = ModelOptions{};
  o.clock_mhz = -5;
  EXPECT_THROW(simulate(o), std::invalid_argument);
}

TEST(SocModel, PartsNameWhereEveryParameterComesFrom) {
  for (const Part& p : parts()) {
    EXPECT_GT(p.ports, 0) << p.name;
    EXPECT_GT(p.budget.lut, 0) << p.name;
    for (const char* key : {"clock_mhz", "ports", "port_bits", "ddr_peak_mb_s", "budget"}) {
      bool found = false;
      for (const auto& [name, source] : p.sources) found |= name == key && !source.empty();
      EXPECT_TRUE(found) << p.name << " has no source for " << key;
    }
  }
  EXPECT_THROW(part_by_name("zynq7010"), std::invalid_argument);
}

}  // namespace
}  // namespace hf::fpga
