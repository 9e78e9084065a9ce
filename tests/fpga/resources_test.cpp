// The resource estimator (src/fpga/model/resources.hpp): its primitives against hand-computed
// BRAM / DSP counts, and properties of the kernel and architecture estimates that a wrong design
// description would break.
#include "fpga/model/resources.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hf {
namespace fpga {
namespace {

constexpr DspFamily kE1 = DspFamily::dsp48e1, kE2 = DspFamily::dsp48e2;

ResourceCount sum_lines(const ResourceEstimate& e) {
  ResourceCount c;
  for (const ResourceLine& l : e.lines) c += l.count;
  return c;
}

/// fn() throws std::invalid_argument whose message names `name`.
template <class F>
void expect_invalid_naming(F fn, const std::string& name) {
  try {
    fn();
    ADD_FAILURE() << "no exception for " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

void expect_same(const ResourceCount& a, const ResourceCount& b, const std::string& what) {
  EXPECT_EQ(a.bram18k, b.bram18k) << what;
  EXPECT_EQ(a.dsp, b.dsp) << what;
  EXPECT_EQ(a.ff, b.ff) << what;
  EXPECT_EQ(a.lut, b.lut) << what;
}

// ---- BRAM ------------------------------------------------------------------------------------

TEST(ResourceBram, LineBufferTwoRowsOf320x16Bit) {
  // One bank per row: 320 words -> 512 deep, 16 bits: one 512 x 36 block per row.
  EXPECT_EQ(bram18k_for_array(2 * 320, 16, 2), 2);
  // Unpartitioned the 640 words share one 1K x 18 block, but then one port serves both rows.
  EXPECT_EQ(bram18k_for_array(2 * 320, 16, 1), 1);
}

TEST(ResourceBram, PartitionedArray) {
  // 1024 x 32: two 512 x 36 (or two 1K x 18) blocks; in 4 banks each 256 x 32 bank takes a block.
  EXPECT_EQ(bram18k_for_array(1024, 32, 1), 2);
  EXPECT_EQ(bram18k_for_array(1024, 32, 4), 4);
  // Cyclic factor 8 on 8 x 4000 int16 (raycast's brick banks): 4000 -> 4096 deep, 1K x 18: 4 each.
  EXPECT_EQ(bram18k_for_array(8 * 4000, 16, 8), 32);
}

TEST(ResourceBram, LutramThreshold) {
  EXPECT_EQ(bram18k_for_array(64, 36), 0);      // 64 words: RAM64M
  EXPECT_EQ(bram18k_for_array(32, 32), 0);      // 1,024 bits
  EXPECT_EQ(bram18k_for_array(65, 15), 0);      // 975 bits
  EXPECT_EQ(bram18k_for_array(65, 16), 1);      // 1,040 bits and deeper than 64
  EXPECT_EQ(bram18k_for_array(100, 64, 2), 0);  // banks of 50 words
  EXPECT_TRUE(lutram_bank(64, 1000));
  EXPECT_FALSE(lutram_bank(65, 1000));
}

TEST(ResourceBram, PowerOfTwoRoundingAsThesisFigure320) {
  // Thesis figure 3.20: a 512 KiB int16 array takes 256 BRAM18K, any more at least 512.
  EXPECT_EQ(bram18k_for_array(262144, 16), 256);
  EXPECT_EQ(bram18k_for_array(262145, 16), 512);
  // 3000 x 16 is rounded to 4096 deep: four 1K x 18 blocks, not three.
  EXPECT_EQ(bram18k_for_array(3000, 16), 4);
}

TEST(ResourceBram, WideWordsTakeTheCheapestAspectRatio) {
  // track's scratchpad member: 41 x 320 = 13120 -> 16384 deep x 40 bits: 512x36 64, 1Kx18 48,
  // 2Kx9 40, 4Kx4 40, 8Kx2 40, 16Kx1 40.
  EXPECT_EQ(bram18k_for_array(41 * 320, 40), 40);
  // 76800 x 24 (integrate's depth block): 131072 deep, 2K x 9 -> 64 x 3 = 192.
  EXPECT_EQ(bram18k_for_array(240 * 320, 24), 192);
  EXPECT_THROW(bram18k_for_array(0, 16), std::invalid_argument);
}

// ---- DSP -------------------------------------------------------------------------------------

TEST(ResourceDsp, OneMultiplierOfEachWidthClass) {
  EXPECT_EQ(dsp_for_multiplier(18, 18, kE1), 1);
  EXPECT_EQ(dsp_for_multiplier(18, 18, kE2), 1);
  EXPECT_EQ(dsp_for_multiplier(25, 18, kE1), 1);
  EXPECT_EQ(dsp_for_multiplier(18, 25, kE1), 1);  // operands in either order
  EXPECT_EQ(dsp_for_multiplier(27, 18, kE1), 2);  // 27 bits exceed the DSP48E1's 25-bit port
  EXPECT_EQ(dsp_for_multiplier(27, 18, kE2), 1);  // and fit the DSP48E2's 27
  EXPECT_EQ(dsp_for_multiplier(32, 32, kE1), 4);
  EXPECT_EQ(dsp_for_multiplier(32, 32, kE2), 4);
  EXPECT_EQ(dsp_for_multiplier(35, 35, kE1), 4);
  EXPECT_EQ(dsp_for_multiplier(48, 48, kE1), 6);  // 2 chunks of A (25 + 24) x 3 of B (18 + 17 + 17)
  EXPECT_EQ(dsp_for_multiplier(48, 48, kE2), 6);
  EXPECT_EQ(dsp_for_multiplier(64, 25, kE1), 4);  // bilateral's diff^2 * inv_2sr2: 25 on A, 64 in 4 B chunks
}

TEST(ResourceDsp, ConstantsAndSmallMultipliesUseNoDsp) {
  EXPECT_EQ(dsp_for_multiplier(32, 0, kE1), 0);  // a constant operand
  EXPECT_EQ(dsp_for_multiplier(8, 8, kE1), 0);
  EXPECT_EQ(dsp_for_multiplier(10, 10, kE1), 0);
  EXPECT_EQ(dsp_for_multiplier(4, 32, kE1), 0);
  EXPECT_EQ(dsp_for_multiplier(11, 11, kE1), 1);
}

TEST(ResourceDsp, LowHalfProductDropsTheTopTile) {
  EXPECT_EQ(dsp_for_product(32, 32, 32, kE1), 3);  // int * int
  EXPECT_EQ(dsp_for_product(32, 32, 64, kE1), 4);
  EXPECT_EQ(dsp_for_product(32, 32, 17, kE1), 1);
}

TEST(ResourceDsp, OperatorGroupCountsEveryInstance) {
  OpSpec m;
  m.what = "test";
  m.op = Op::mul;
  m.a_bits = 27;
  m.b_bits = 18;
  m.count = 3;
  EXPECT_EQ(op_cost(m, kE1).dsp, 6);
  EXPECT_EQ(op_cost(m, kE2).dsp, 3);
}

// ---- kernels ---------------------------------------------------------------------------------

TEST(ResourceKernels, EveryKernelHasAPlausibleTotalAndTraceableLines) {
  const ResourceOptions o;
  ASSERT_EQ(resource_kernel_names().size(), 9u);
  for (const std::string& k : resource_kernel_names()) {
    const ResourceEstimate e = estimate_kernel(k, o);
    EXPECT_EQ(e.name, k);
    EXPECT_GT(e.total.lut, 500) << k;
    EXPECT_GT(e.total.ff, 500) << k;
    EXPECT_LT(e.total.lut, 20 * 53200) << k;
    EXPECT_FALSE(e.lines.empty()) << k;
    expect_same(sum_lines(e), e.total, k);
    for (const ResourceLine& l : e.lines) EXPECT_FALSE(l.what.empty()) << k;
  }
}

TEST(ResourceKernels, ArraysAndMultipliersWhereTheDesignsHaveThem) {
  const ResourceOptions o;
  // Line buffers, scratchpads, the depth block, the brick cache.
  for (const char* k : {"bilateral_filter", "half_sample", "vertex2normal", "track", "integrate", "raycast"})
    EXPECT_GT(estimate_kernel(k, o).total.bram18k, 0) << k;
  // mm2m_sample stays float and only divides (thesis 4.1.1): no multiplier, no DSP.
  EXPECT_EQ(estimate_kernel("mm2m_sample", o).total.dsp, 0);
  for (const char* k : {"bilateral_filter", "depth2vertex", "vertex2normal", "track", "reduce", "integrate", "raycast"})
    EXPECT_GT(estimate_kernel(k, o).total.dsp, 0) << k;
}

TEST(ResourceKernels, HandCountedArraysOfTrackAndIntegrate) {
  const ResourceOptions o;
  // track: 6 members x 41 x 320 x 40 bit = 6 x 40; its m_axi buffers add more.
  EXPECT_GE(estimate_kernel("track", o).total.bram18k, 240);
  ResourceOptions narrow = o;
  narrow.track_dy = 0;  // one model row: 320 -> 512 deep x 40 bit, 2 blocks per member
  EXPECT_LT(estimate_kernel("track", narrow).total.bram18k, estimate_kernel("track", o).total.bram18k - 200);
  // integrate: the 320 x 240 depth block alone takes 192.
  EXPECT_GE(estimate_kernel("integrate", o).total.bram18k, 192);
  // reduce: 28 products of two 40-bit reduce_in_t, 6 DSP48E1 each.
  EXPECT_GE(estimate_kernel("reduce", o).total.dsp, 28 * 6);
}

TEST(ResourceKernels, LargerFramesNeedMoreBram) {
  const ResourceOptions small;
  ResourceOptions large;
  large.max_cols = 640;
  large.max_rows = 480;
  // A row of 32-bit vertices (x, y, z arrays) grows from one 512 x 36 block to two; track's
  // scratchpad and integrate's depth block double or more.
  for (const char* k : {"vertex2normal", "track", "integrate"})
    EXPECT_GT(estimate_kernel(k, large).total.bram18k, estimate_kernel(k, small).total.bram18k) << k;
  // A 16-bit depth_t row (bilateral) and a 24-bit half_sample lane stay one block at either width
  // (512 x 36 holds 320 words, 1K x 18 holds 640): never fewer blocks.
  for (const char* k : {"bilateral_filter", "half_sample"})
    EXPECT_GE(estimate_kernel(k, large).total.bram18k, estimate_kernel(k, small).total.bram18k) << k;
  // mm2m_sample is sized by the sensor frame, not the compute size.
  expect_same(estimate_kernel("mm2m_sample", large).total, estimate_kernel("mm2m_sample", small).total, "mm2m");
  // 640 x 480 x 24-bit depth: 307200 -> 524288 deep, 768 blocks: beyond the xc7z020's 280.
  const Part& z = part_by_name("zynq7020");
  EXPECT_GT(estimate_kernel("integrate", large).total.bram18k, z.budget.bram18k);
}

TEST(ResourceKernels, FiveByFiveBilateralCostsMoreThanThreeByThree) {
  ResourceOptions r1, r2;
  r1.bilateral_radius = 1;
  r2.bilateral_radius = 2;
  const ResourceCount a = estimate_kernel("bilateral_filter", r1).total,
                      b = estimate_kernel("bilateral_filter", r2).total;
  EXPECT_GT(b.dsp, 2 * a.dsp);
  EXPECT_GT(b.bram18k, a.bram18k);  // 4 line-buffer rows instead of 2
  ResourceOptions bad;
  bad.bilateral_radius = 3;
  EXPECT_THROW(estimate_kernel("bilateral_filter", bad), std::invalid_argument);
}

TEST(ResourceKernels, Dsp48e2NeverNeedsMoreDspsThanDsp48e1) {
  ResourceOptions e1, e2;
  e2.dsp = kE2;
  for (const std::string& k : resource_kernel_names())
    EXPECT_LE(estimate_kernel(k, e2).total.dsp, estimate_kernel(k, e1).total.dsp) << k;
}

TEST(ResourceKernels, WhatFitsTheXc7z020) {
  const Part& z = part_by_name("zynq7020");
  const ResourceOptions o = resource_options_for(z);
  // The preprocessing kernels that stay float or narrow fit alone ...
  for (const char* k : {"mm2m_sample", "half_sample", "depth2vertex", "vertex2normal"})
    EXPECT_TRUE(fits(estimate_kernel(k, o).total, z.budget)) << k;
  // ... track's 40-bit geometry does not: 42 products of 38-40 bits at 6 DSP48E1 each exceed 220.
  EXPECT_FALSE(fits(estimate_kernel("track", o).total, z.budget));
  EXPECT_GT(estimate_kernel("track", o).total.dsp, z.budget.dsp);
}

TEST(ResourceKernels, ThesisFiguresBesideTheEstimates) {
  ResourceOptions o;
  EXPECT_EQ(estimate_kernel("track", o).thesis_bram_pct, 89);
  EXPECT_EQ(estimate_kernel("integrate", o).thesis_lut_pct, 93);
  EXPECT_LT(estimate_kernel("raycast", o).thesis_bram_pct, 0);          // not attempted in the thesis
  EXPECT_LT(estimate_kernel("bilateral_filter", o).thesis_dsp_pct, 0);  // table 4.2 is the 5x5
  o.bilateral_radius = 2;
  EXPECT_EQ(estimate_kernel("bilateral_filter", o).thesis_dsp_pct, 21);
}

TEST(ResourceKernels, UnknownKernelThrowsNamingIt) {
  expect_invalid_naming([] { estimate_kernel("update_pose", ResourceOptions()); }, "update_pose");
}

// ---- architectures ---------------------------------------------------------------------------

TEST(ResourceArchitectures, EveryArchitectureHasAPlausibleTotal) {
  const ResourceOptions o;
  for (const std::string& a : resource_architecture_names()) {
    const ResourceEstimate e = estimate_architecture(a, o);
    EXPECT_EQ(e.name, a);
    EXPECT_GT(e.total.bram18k, 0) << a;
    EXPECT_GT(e.total.dsp, 0) << a;
    EXPECT_GT(e.total.lut, 5000) << a;
    expect_same(sum_lines(e), e.total, a);
  }
}

TEST(ResourceArchitectures, CoexistenceIsTheFiveTopsPlusTheirPorts) {
  const ResourceOptions o;
  ResourceCount five;
  for (const char* k : {"mm2m_sample", "bilateral_filter", "half_sample", "depth2vertex", "vertex2normal"})
    five += estimate_kernel(k, o).total;
  const ResourceCount c = estimate_architecture("coexistence", o).total;
  EXPECT_EQ(c.dsp, five.dsp);
  EXPECT_EQ(c.bram18k, five.bram18k);
  EXPECT_GT(c.lut, five.lut);  // the five HP ports' interconnects
}

TEST(ResourceArchitectures, MoreOutputDmasMoreBramAndLogic) {
  const ResourceOptions o;
  const ResourceCount h = estimate_architecture("hls", o).total, h2 = estimate_architecture("hybrid2", o).total,
                      h4 = estimate_architecture("hybrid4", o).total;
  EXPECT_LT(h.bram18k, h2.bram18k);
  EXPECT_LT(h2.bram18k, h4.bram18k);
  EXPECT_LT(h.lut, h2.lut);
  EXPECT_LT(h2.lut, h4.lut);
  EXPECT_EQ(h.dsp, h2.dsp);  // the same dataflow region; DMAs have no DSP
}

TEST(ResourceArchitectures, HlsLevelNeedsLessLogicThanBlockLevel) {
  // The thesis's finding (table 5.4), from the structure: one shared window instead of two
  // stencils, half the mm2m PEs, one DMA instead of five. (Not BRAM: there the HLS-level
  // vertex2normal line buffer carries mm and bf beside the vertex, 5 members instead of 3, which
  // costs what the saved DMAs and line buffer give back.)
  const ResourceOptions o;
  const ResourceCount hls = estimate_architecture("hls", o).total, block = estimate_architecture("block", o).total;
  EXPECT_LT(hls.ff, block.ff);
  EXPECT_LT(hls.lut, block.lut);
  EXPECT_LE(hls.dsp, block.dsp);
}

TEST(ResourceArchitectures, ThesisTable54Attached) {
  const ResourceOptions o;
  EXPECT_EQ(estimate_architecture("coexistence", o).thesis_lut_pct, 88);
  EXPECT_EQ(estimate_architecture("block", o).thesis_bram_pct, 25);
  EXPECT_EQ(estimate_architecture("hls", o).thesis_dsp_pct, 51);
  EXPECT_LT(estimate_architecture("hybrid2", o).thesis_dsp_pct, 0);
}

TEST(ResourceArchitectures, UnknownArchitectureThrowsNamingIt) {
  expect_invalid_naming([] { estimate_architecture("full", ResourceOptions()); }, "full");
}

TEST(ResourceParts, DefaultSizesAreTheSynthesisMaximaOfHwLimits) {
  // hw_limits.hpp's defaults (what synthesis uses; the C-simulation build overrides some with -D,
  // so the estimator cannot take them from the compiled constants): read them from the source.
  std::ifstream f(std::string(HF_SOURCE_DIR) + "/src/hw/hw_limits.hpp");
  ASSERT_TRUE(f.good());
  std::stringstream text;
  text << f.rdbuf();
  const std::string src = text.str();
  auto define = [&](const std::string& name) {
    std::smatch m;
    const std::regex re("#define " + name + " ([0-9]+)");
    EXPECT_TRUE(std::regex_search(src, m, re)) << name;
    return m.empty() ? -1 : std::stoi(m[1].str());
  };
  const ResourceOptions o;
  EXPECT_EQ(o.max_rows, define("HF_HW_MAX_ROWS"));
  EXPECT_EQ(o.max_cols, define("HF_HW_MAX_COLS"));
  EXPECT_EQ(o.sensor_rows, define("HF_HW_MAX_SENSOR_ROWS"));
  EXPECT_EQ(o.sensor_cols, define("HF_HW_MAX_SENSOR_COLS"));
  EXPECT_EQ(o.volume_res, define("HF_HW_MAX_VOLUME_RES"));
  EXPECT_EQ(o.track_dy, define("HF_HW_TRACK_DY"));
}

// ---- parts and the table -----------------------------------------------------------------------

TEST(ResourceParts, OptionsFollowThePart) {
  const ResourceOptions z = resource_options_for(part_by_name("zynq7020"));
  EXPECT_EQ(z.dsp, kE1);
  EXPECT_EQ(z.port_bits, 64);
  const ResourceOptions u = resource_options_for(part_by_name("zu9eg"));
  EXPECT_EQ(u.dsp, kE2);
  EXPECT_EQ(u.port_bits, 128);
  Part other = part_by_name("zynq7020");
  other.name = "xc7a35t";
  EXPECT_THROW(resource_options_for(other), std::invalid_argument);
}

TEST(ResourceParts, FitsChecksEveryResource) {
  const ResourceBudget b{10, 10, 10, 10};
  EXPECT_TRUE(fits(ResourceCount{10, 10, 10, 10}, b));
  EXPECT_FALSE(fits(ResourceCount{11, 0, 0, 0}, b));
  EXPECT_FALSE(fits(ResourceCount{0, 11, 0, 0}, b));
  EXPECT_FALSE(fits(ResourceCount{0, 0, 11, 0}, b));
  EXPECT_FALSE(fits(ResourceCount{0, 0, 0, 11}, b));
}

TEST(ResourceParts, MarkdownTableNamesEveryRowAndSaysEstimate) {
  for (const Part& p : parts()) {
    const std::string t = resource_table_markdown(p);
    EXPECT_NE(t.find("ESTIMATES"), std::string::npos) << p.name;
    for (const std::string& k : resource_kernel_names()) EXPECT_NE(t.find("| " + k), std::string::npos) << k;
    for (const std::string& a : resource_architecture_names()) EXPECT_NE(t.find("| " + a), std::string::npos) << a;
  }
  // The thesis's percentages are of the xc7z020: shown there, not on the ZU9EG.
  EXPECT_NE(resource_table_markdown(part_by_name("zynq7020")).find("| 89 / 57 / 43 / 42 |"), std::string::npos);
  EXPECT_EQ(resource_table_markdown(part_by_name("zu9eg")).find("89 / 57 / 43 / 42"), std::string::npos);
}

}  // namespace
}  // namespace fpga
}  // namespace hf
