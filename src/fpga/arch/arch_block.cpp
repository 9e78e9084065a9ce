// Block-level dataflow (thesis section 5.4.3, figure 5.12): the block design of designs.cpp,
// executed in C-simulation. Per level the PS routes the two stream switches and programs the
// DMAs (buffer and length); then every block on that level's path runs, in the design's dataflow
// order, on the AXI-Stream connections named after the links. The Xilinx IP cores (DMA channels,
// switches, broadcasters) are modelled here; the kernels and width converters are the HLS IP
// cores of arch_block_top.hpp.
#include <stdexcept>
#include <string>
#include <vector>

#include <hls_stream.h>

#include "fpga/arch/arch_block_top.hpp"
#include "fpga/arch/arch_common.hpp"
#include "fpga/arch/designs.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/mm2m_sample/mm2m_sample_hw.hpp"

namespace hf::fpga::detail {

namespace {

typedef std::vector<ap_uint<128> > Buffer;

/// The DRAM buffers the DMAs read and write (128-bit words).
struct BdDram {
  Buffer frame;      ///< the sensor frame, 8 uint16 per word, rows padded (the PS's copy)
  Buffer mm2m;       ///< dma0_s2mm: 4 floats per word, mm2m_out_words per row
  Buffer depth[3];   ///< dma1_s2mm (level 0) / dma2_s2mm (levels 1, 2): 4 floats per word, rows padded
  Buffer vertex[3];  ///< dma3_s2mm: one point per word
  Buffer normal[3];  ///< dma4_s2mm
};

/// The AXI-Stream connections of one level (block_design_links(), same names).
struct BdStreams {
  hls::stream<ap_uint<128> > dma0_mm2s__switch_in{"dma0_mm2s->switch_in"};
  hls::stream<ap_uint<128> > switch_in__mm2m_sample{"switch_in->mm2m_sample"};
  hls::stream<ap_uint<128> > switch_in__half_sample{"switch_in->half_sample"};
  hls::stream<ap_uint<128> > mm2m_sample__bcast_mm{"mm2m_sample->bcast_mm"};
  hls::stream<ap_uint<128> > bcast_mm__dma0_s2mm{"bcast_mm->dma0_s2mm"};
  hls::stream<ap_uint<128> > bcast_mm__dwc_mm{"bcast_mm->dwc_mm"};
  hls::stream<float> dwc_mm__bilateral_filter{"dwc_mm->bilateral_filter"};
  hls::stream<float> bilateral_filter__bcast_bf{"bilateral_filter->bcast_bf"};
  hls::stream<float> bcast_bf__dwc_bf{"bcast_bf->dwc_bf"};
  hls::stream<ap_uint<128> > dwc_bf__dma1_s2mm{"dwc_bf->dma1_s2mm"};
  hls::stream<float> bcast_bf__switch_out{"bcast_bf->switch_out"};
  hls::stream<ap_uint<64> > half_sample__dwc_hs{"half_sample->dwc_hs"};
  hls::stream<float> dwc_hs__bcast_hs{"dwc_hs->bcast_hs"};
  hls::stream<float> bcast_hs__dwc_hs_pack{"bcast_hs->dwc_hs_pack"};
  hls::stream<ap_uint<128> > dwc_hs_pack__dma2_s2mm{"dwc_hs_pack->dma2_s2mm"};
  hls::stream<float> bcast_hs__switch_out{"bcast_hs->switch_out"};
  hls::stream<float> switch_out__depth2vertex{"switch_out->depth2vertex"};
  hls::stream<ap_uint<128> > depth2vertex__bcast_dv{"depth2vertex->bcast_dv"};
  hls::stream<ap_uint<128> > bcast_dv__dma3_s2mm{"bcast_dv->dma3_s2mm"};
  hls::stream<ap_uint<128> > bcast_dv__vertex2normal{"bcast_dv->vertex2normal"};
  hls::stream<ap_uint<128> > vertex2normal__dma4_s2mm{"vertex2normal->dma4_s2mm"};
};

// ---- C-simulation models of the Xilinx IP cores --------------------------------------------------
// A sequential C-simulation runs each block to completion, so a switch or broadcaster forwards
// everything its producer wrote; the DMAs move the length the PS programmed.

/// AXI DMA MM2S: `length` words of the buffer onto the stream.
template <class T>
void dma_mm2s(const std::vector<T>& buf, size_t length, hls::stream<T>& out) {
  if (length > buf.size()) throw std::logic_error("dma_mm2s: length beyond the buffer");
  for (size_t i = 0; i < length; ++i) out.write(buf[i]);
}

/// AXI DMA S2MM: `length` words from the stream into the buffer; a stream that ends early fails
/// (read while empty), one that has more is left over (StreamHygiene).
template <class T>
void dma_s2mm(hls::stream<T>& in, std::vector<T>& buf, size_t length) {
  buf.resize(length);
  for (size_t i = 0; i < length; ++i) buf[i] = in.read();
}

/// AXI4-Stream Switch: every beat of the selected slave port to the selected master port.
template <class T>
void axis_switch(hls::stream<T>& in, hls::stream<T>& out) {
  while (!in.empty()) out.write(in.read());
}

/// AXI4-Stream Broadcaster: every beat to both master ports.
template <class T>
void axis_broadcast(hls::stream<T>& in, hls::stream<T>& out0, hls::stream<T>& out1) {
  while (!in.empty()) {
    const T v = in.read();
    out0.write(v);
    out1.write(v);
  }
}

/// One level's programmed sizes (the PS's AXI-Lite writes).
struct BdLevel {
  int level = 0;
  LevelSize z;
  int ratio_log2 = 0;
  int in_words = 0;   ///< 128-bit words per input row: 8 uint16 (level 0) or 4 floats
  int mm_words = 0;   ///< mm2m's output words per row (level 0)
  int hs_words = 0;   ///< half_sample's output words per row (= in_words)
  Intrinsics K;
};

void run_block_of(const BdBlock& b, const BdLevel& v, const PreprocessParams& p, BdDram& dram, BdStreams& s) {
  const LevelSize& z = v.z;
  const int l = v.level;
  const size_t n = static_cast<size_t>(z.out_rows) * z.out_cols;
  const auto packed_rows = [](int rows, int cols) { return static_cast<size_t>(rows) * ((cols + 3) / 4); };
  switch (b.id) {
    case BdBlockId::dma0_mm2s: {
      const Buffer& src = l == 0 ? dram.frame : dram.depth[l - 1];
      dma_mm2s(src, static_cast<size_t>(z.in_rows) * v.in_words, s.dma0_mm2s__switch_in);
      return;
    }
    case BdBlockId::switch_in:
      return axis_switch(s.dma0_mm2s__switch_in, l == 0 ? s.switch_in__mm2m_sample : s.switch_in__half_sample);
    case BdBlockId::mm2m_sample:
      return mm2m_sample_ip(s.switch_in__mm2m_sample, s.mm2m_sample__bcast_mm, z.in_rows, v.in_words, v.ratio_log2,
                            p.mm2m.units_per_metre);
    case BdBlockId::bcast_mm: return axis_broadcast(s.mm2m_sample__bcast_mm, s.bcast_mm__dma0_s2mm, s.bcast_mm__dwc_mm);
    case BdBlockId::dma0_s2mm:
      return dma_s2mm(s.bcast_mm__dma0_s2mm, dram.mm2m, static_cast<size_t>(z.out_rows) * v.mm_words);
    case BdBlockId::dwc_mm:
      return dwc_unpack4_ip(s.bcast_mm__dwc_mm, s.dwc_mm__bilateral_filter, z.out_rows, v.mm_words, z.out_cols);
    case BdBlockId::bilateral_filter: {
      auto ip = p.bilateral.radius == 1 ? bilateral_filter_3x3_ip : bilateral_filter_5x5_ip;
      return ip(s.dwc_mm__bilateral_filter, s.bilateral_filter__bcast_bf, z.out_rows, z.out_cols,
                p.bilateral.gaussian_delta, p.bilateral.e_delta_m);
    }
    case BdBlockId::bcast_bf:
      return axis_broadcast(s.bilateral_filter__bcast_bf, s.bcast_bf__dwc_bf, s.bcast_bf__switch_out);
    case BdBlockId::dwc_bf: return dwc_pack4_ip(s.bcast_bf__dwc_bf, s.dwc_bf__dma1_s2mm, z.out_rows, z.out_cols);
    case BdBlockId::dma1_s2mm:
      return dma_s2mm(s.dwc_bf__dma1_s2mm, dram.depth[0], packed_rows(z.out_rows, z.out_cols));
    case BdBlockId::half_sample:
      return half_sample_ip(s.switch_in__half_sample, s.half_sample__dwc_hs, z.in_rows, v.in_words,
                            p.half_sample.e_delta_m);
    case BdBlockId::dwc_hs:
      return dwc_unpack2_ip(s.half_sample__dwc_hs, s.dwc_hs__bcast_hs, z.out_rows, v.hs_words, z.out_cols);
    case BdBlockId::bcast_hs:
      return axis_broadcast(s.dwc_hs__bcast_hs, s.bcast_hs__dwc_hs_pack, s.bcast_hs__switch_out);
    case BdBlockId::dwc_hs_pack:
      return dwc_pack4_ip(s.bcast_hs__dwc_hs_pack, s.dwc_hs_pack__dma2_s2mm, z.out_rows, z.out_cols);
    case BdBlockId::dma2_s2mm:
      return dma_s2mm(s.dwc_hs_pack__dma2_s2mm, dram.depth[l], packed_rows(z.out_rows, z.out_cols));
    case BdBlockId::switch_out:
      return axis_switch(l == 0 ? s.bcast_bf__switch_out : s.bcast_hs__switch_out, s.switch_out__depth2vertex);
    case BdBlockId::depth2vertex:
      return depth2vertex_ip(s.switch_out__depth2vertex, s.depth2vertex__bcast_dv, z.out_rows, z.out_cols, v.K.fx,
                             v.K.fy, v.K.cx, v.K.cy);
    case BdBlockId::bcast_dv:
      return axis_broadcast(s.depth2vertex__bcast_dv, s.bcast_dv__dma3_s2mm, s.bcast_dv__vertex2normal);
    case BdBlockId::dma3_s2mm: return dma_s2mm(s.bcast_dv__dma3_s2mm, dram.vertex[l], n);
    case BdBlockId::vertex2normal:
      return vertex2normal_ip(s.bcast_dv__vertex2normal, s.vertex2normal__dma4_s2mm, z.out_rows, z.out_cols);
    case BdBlockId::dma4_s2mm: return dma_s2mm(s.vertex2normal__dma4_s2mm, dram.normal[l], n);
  }
  throw std::logic_error(std::string("block design: no model of block ") + b.name);
}

}  // namespace

void run_block(SevenOutputs& out, const Image<uint16_t>& raw, const PreprocessParams& p) {
  const std::vector<LevelSize> sizes = level_sizes(raw, p);
  BdDram dram;
  dram.frame = pack_sensor<128>(raw);
  for (int l = 0; l < p.levels; ++l) {
    BdLevel v;
    v.level = l;
    v.z = sizes[static_cast<size_t>(l)];
    if (v.z.empty()) break;  // nothing to stream; this level's and the next levels' outputs stay empty
    v.ratio_log2 = ratio_log2(p.mm2m.ratio);
    v.in_words = l == 0 ? hw::mm2m_in_words(v.z.in_cols) : hw::half_sample_words(v.z.in_cols);
    v.mm_words = hw::mm2m_out_words(v.in_words, v.ratio_log2);
    v.hs_words = v.in_words;
    v.K = p.K.level(l);
    hw::StreamHygiene h("block-level architecture");
    {
      BdStreams s;
      for (const BdBlock& b : block_design_blocks())
        if (b.levels & (1u << l)) run_block_of(b, v, p, dram, s);
    }
    h.check();
    // The PS reads the level's results out of DRAM.
    const LevelSize& z = v.z;
    if (l == 0) unpack_depth<128>(out.mm2m, dram.mm2m, z.out_rows, z.out_cols, v.mm_words);
    unpack_depth<128>(depth_of(out, l), dram.depth[l], z.out_rows, z.out_cols, (z.out_cols + 3) / 4);
    unpack_points(out.vertex[l], dram.vertex[l], z.out_rows, z.out_cols);
    unpack_points(out.normal[l], dram.normal[l], z.out_rows, z.out_cols);
  }
}

}  // namespace hf::fpga::detail
