#pragma once
// The architectures as data a reader can hold against the thesis's figures, and that the
// C-simulation executes: the PS's task schedule of the coexistence architecture (figure 5.6a) and
// the Vivado block design of the block-level architecture (figure 5.12): its blocks in dataflow
// order and the AXI-Stream connections between them, with their widths. (Host code.)
#include <cstdint>
#include <vector>

namespace hf::fpga {

// ---- coexistence: five accelerators, one DMA and HP port each; the PS starts them (fig. 5.6a) -----

enum class CoexKernel { mm2m_sample, bilateral_filter, half_sample, depth2vertex, vertex2normal };

/// One accelerator run: tasks of the same slot may run at once (their inputs are in DRAM).
struct CoexTask {
  int slot;
  CoexKernel kernel;
  int level;
};
/// mm2m0 | bf0 | hs1 dv0 | hs2 dv1 vn0 | dv2 vn1 | vn2, in the order the C-simulation runs them.
const std::vector<CoexTask>& coexistence_schedule();
const char* coex_kernel_name(CoexKernel k);

// ---- block-level: the block design of fig. 5.12 ---------------------------------------------

enum class BdKind {
  dma_mm2s,         ///< AXI DMA, memory-map to stream channel: DRAM buffer -> AXI-Stream
  dma_s2mm,         ///< AXI DMA, stream to memory-map channel (one-way): AXI-Stream -> DRAM buffer
  axis_switch,      ///< AXI4-Stream Switch, routed per level by the PS (AXI-Lite)
  axis_broadcast,   ///< AXI4-Stream Broadcaster: every beat to both master ports
  width_converter,  ///< row-aware width converter (HLS block, arch_block_top.hpp)
  hls_kernel,       ///< a kernel's AXI-Stream HLS IP core (arch_block_top.hpp)
};

enum class BdBlockId {
  dma0_mm2s, switch_in, mm2m_sample, bcast_mm, dma0_s2mm, dwc_mm, bilateral_filter, bcast_bf, dwc_bf, dma1_s2mm,
  half_sample, dwc_hs, bcast_hs, dwc_hs_pack, dma2_s2mm, switch_out, depth2vertex, bcast_dv, dma3_s2mm,
  vertex2normal, dma4_s2mm,
};

/// Levels as a mask: bit l set = the block is on level l's path.
constexpr unsigned kBdLevel0 = 1u, kBdLevels12 = 6u, kBdAllLevels = 7u;

struct BdBlock {
  BdBlockId id;
  const char* name;
  BdKind kind;
  unsigned levels;   ///< the levels whose path goes through it (the switches route the others past)
  const char* what;  ///< the IP core / function it is
};

/// One AXI-Stream connection: master port of `from` to slave port of `to`.
struct BdLink {
  const char* from;
  const char* to;
  int bits;             ///< TDATA width
  unsigned levels;
  const char* carries;  ///< what one beat holds
};

/// The blocks in dataflow order (a topological order of the links): what the C-simulation runs.
const std::vector<BdBlock>& block_design_blocks();
const std::vector<BdLink>& block_design_links();
const char* bd_kind_name(BdKind k);

}  // namespace hf::fpga
