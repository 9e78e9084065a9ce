// The coexistence schedule (thesis figure 5.6a) and the block design (figure 5.12) as data.
#include "fpga/arch/designs.hpp"

namespace hf::fpga {

const std::vector<CoexTask>& coexistence_schedule() {
  using K = CoexKernel;
  static const std::vector<CoexTask> s = {
      {0, K::mm2m_sample, 0},  {1, K::bilateral_filter, 0},                            //
      {2, K::half_sample, 1},  {2, K::depth2vertex, 0},                                //
      {3, K::half_sample, 2},  {3, K::depth2vertex, 1},     {3, K::vertex2normal, 0},  //
      {4, K::depth2vertex, 2}, {4, K::vertex2normal, 1},                               //
      {5, K::vertex2normal, 2},
  };
  return s;
}

const char* coex_kernel_name(CoexKernel k) {
  switch (k) {
    case CoexKernel::mm2m_sample: return "mm2m_sample";
    case CoexKernel::bilateral_filter: return "bilateral_filter";
    case CoexKernel::half_sample: return "half_sample";
    case CoexKernel::depth2vertex: return "depth2vertex";
    case CoexKernel::vertex2normal: return "vertex2normal";
  }
  return "?";
}

const std::vector<BdBlock>& block_design_blocks() {
  using B = BdBlockId;
  using K = BdKind;
  static const std::vector<BdBlock> b = {
      {B::dma0_mm2s, "dma0_mm2s", K::dma_mm2s, kBdAllLevels,
       "AXI DMA 0, MM2S: sensor frame (L0) / depth of the level above (L1, L2)"},
      {B::switch_in, "switch_in", K::axis_switch, kBdAllLevels, "AXI4-Stream Switch 1:2, M00 at L0, M01 at L1, L2"},
      {B::mm2m_sample, "mm2m_sample", K::hls_kernel, kBdLevel0, "mm2m_sample_ip"},
      {B::bcast_mm, "bcast_mm", K::axis_broadcast, kBdLevel0, "AXI4-Stream Broadcaster 1:2"},
      {B::dma0_s2mm, "dma0_s2mm", K::dma_s2mm, kBdLevel0, "AXI DMA 0, S2MM: mm2m output"},
      {B::dwc_mm, "dwc_mm", K::width_converter, kBdLevel0, "dwc_unpack4_ip 128 -> 32"},
      {B::bilateral_filter, "bilateral_filter", K::hls_kernel, kBdLevel0, "bilateral_filter_3x3_ip / _5x5_ip"},
      {B::bcast_bf, "bcast_bf", K::axis_broadcast, kBdLevel0, "AXI4-Stream Broadcaster 1:2"},
      {B::dwc_bf, "dwc_bf", K::width_converter, kBdLevel0, "dwc_pack4_ip 32 -> 128"},
      {B::dma1_s2mm, "dma1_s2mm", K::dma_s2mm, kBdLevel0, "AXI DMA 1, S2MM: filtered depth (level 1's input)"},
      {B::half_sample, "half_sample", K::hls_kernel, kBdLevels12, "half_sample_ip"},
      {B::dwc_hs, "dwc_hs", K::width_converter, kBdLevels12, "dwc_unpack2_ip 64 -> 32"},
      {B::bcast_hs, "bcast_hs", K::axis_broadcast, kBdLevels12, "AXI4-Stream Broadcaster 1:2"},
      {B::dwc_hs_pack, "dwc_hs_pack", K::width_converter, kBdLevels12, "dwc_pack4_ip 32 -> 128"},
      {B::dma2_s2mm, "dma2_s2mm", K::dma_s2mm, kBdLevels12, "AXI DMA 2, S2MM: half-sampled depth (level 2's input)"},
      {B::switch_out, "switch_out", K::axis_switch, kBdAllLevels, "AXI4-Stream Switch 2:1, S00 at L0, S01 at L1, L2"},
      {B::depth2vertex, "depth2vertex", K::hls_kernel, kBdAllLevels, "depth2vertex_ip"},
      {B::bcast_dv, "bcast_dv", K::axis_broadcast, kBdAllLevels, "AXI4-Stream Broadcaster 1:2"},
      {B::dma3_s2mm, "dma3_s2mm", K::dma_s2mm, kBdAllLevels, "AXI DMA 3, S2MM: vertex map"},
      {B::vertex2normal, "vertex2normal", K::hls_kernel, kBdAllLevels, "vertex2normal_ip"},
      {B::dma4_s2mm, "dma4_s2mm", K::dma_s2mm, kBdAllLevels, "AXI DMA 4, S2MM: normal map"},
  };
  return b;
}

const std::vector<BdLink>& block_design_links() {
  static const std::vector<BdLink> l = {
      {"dma0_mm2s", "switch_in", 128, kBdAllLevels, "8 uint16 (L0) / 4 floats (L1, L2), rows padded"},
      {"switch_in", "mm2m_sample", 128, kBdLevel0, "8 uint16"},
      {"switch_in", "half_sample", 128, kBdLevels12, "4 floats"},
      {"mm2m_sample", "bcast_mm", 128, kBdLevel0, "4 floats, rows padded"},
      {"bcast_mm", "dma0_s2mm", 128, kBdLevel0, "4 floats, rows padded"},
      {"bcast_mm", "dwc_mm", 128, kBdLevel0, "4 floats, rows padded"},
      {"dwc_mm", "bilateral_filter", 32, kBdLevel0, "1 float"},
      {"bilateral_filter", "bcast_bf", 32, kBdLevel0, "1 float"},
      {"bcast_bf", "dwc_bf", 32, kBdLevel0, "1 float"},
      {"dwc_bf", "dma1_s2mm", 128, kBdLevel0, "4 floats, rows padded"},
      {"bcast_bf", "switch_out", 32, kBdLevel0, "1 float"},
      {"half_sample", "dwc_hs", 64, kBdLevels12, "2 floats, rows padded"},
      {"dwc_hs", "bcast_hs", 32, kBdLevels12, "1 float"},
      {"bcast_hs", "dwc_hs_pack", 32, kBdLevels12, "1 float"},
      {"dwc_hs_pack", "dma2_s2mm", 128, kBdLevels12, "4 floats, rows padded"},
      {"bcast_hs", "switch_out", 32, kBdLevels12, "1 float"},
      {"switch_out", "depth2vertex", 32, kBdAllLevels, "1 float"},
      {"depth2vertex", "bcast_dv", 128, kBdAllLevels, "1 point (3 floats + pad)"},
      {"bcast_dv", "dma3_s2mm", 128, kBdAllLevels, "1 point"},
      {"bcast_dv", "vertex2normal", 128, kBdAllLevels, "1 point"},
      {"vertex2normal", "dma4_s2mm", 128, kBdAllLevels, "1 normal (3 floats + pad)"},
  };
  return l;
}

const char* bd_kind_name(BdKind k) {
  switch (k) {
    case BdKind::dma_mm2s: return "dma_mm2s";
    case BdKind::dma_s2mm: return "dma_s2mm";
    case BdKind::axis_switch: return "axis_switch";
    case BdKind::axis_broadcast: return "axis_broadcast";
    case BdKind::width_converter: return "width_converter";
    case BdKind::hls_kernel: return "hls_kernel";
  }
  return "?";
}

}  // namespace hf::fpga
