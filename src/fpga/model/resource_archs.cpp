// Resource estimates of the nine kernels' tops and of the chapter-5 architectures: the designs
// of resource_designs.cpp composed with the system's infrastructure (AXI DMAs, AXI4-Stream
// broadcasters and switches, the HP ports' interconnects), each IP taken from its product guide
// where the figure was available and otherwise an assumption said so. ESTIMATES.
#include <cctype>
#include <stdexcept>

#include "fpga/arch/designs.hpp"
#include "fpga/model/resource_designs.hpp"
#include "fpga/model/thesis_figures.hpp"

namespace hf {
namespace fpga {

using namespace detail;

namespace {

// ---- infrastructure IP -----------------------------------------------------------------------

// AXI DMA (PG021), simple mode, per channel (MM2S or S2MM) and per core: ASSUMED figures (PG021's
// per-configuration utilisation table was not available here): a channel's DataMover with its
// store-and-forward buffer in one BRAM36 (2 BRAM18K), about 750 LUT and 1,100 FF plus the stream
// width; the core's AXI-Lite registers and reset logic 250 LUT, 400 FF.
ResourceCount dma_channel(int stream_bits) { return {2, 0, 1100 + stream_bits, 750 + stream_bits / 2}; }
const ResourceCount kDmaRegisters = {0, 0, 400, 250};

// The AXI interconnect in front of one HP port: `masters` AXI masters into one slave port, with
// `converters` width converters (a master whose data width differs from the port's). ASSUMED
// (PG059's crossbar and converter figures were not available in full here): a protocol converter
// (AXI4 -> the port's AXI3) 200 LUT / 300 FF, each further master 250 / 350, each converter 300 / 450.
ResourceCount hp_interconnect(int masters, int converters) {
  return {0, 0, 300 + 350 * (masters - 1) + 450 * converters, 200 + 250 * (masters - 1) + 300 * converters};
}

// AXI4-Stream Broadcaster 1:2: PG085 "Resource Utilization" table (Kintex-7, payload 100 bits): 5 LUT, 2 FF.
const ResourceCount kBroadcaster = {0, 0, 2, 5};

// AXI4-Stream Switch, 2 ports, control-register routing, payload wp = TDATA + TKEEP + TLAST bits:
// ASSUMED (PG085's switch rows were not available here): an output register slice of two beats
// (PG085: "multiplying the payload width by two") and the port select, wp + 60 LUT, 2 wp + 60 FF.
ResourceCount axis_switch(int tdata_bits) {
  const int wp = tdata_bits + tdata_bits / 8 + 1;
  return {0, 0, 2 * wp + 60, wp + 60};
}

void line(ResourceEstimate& e, const std::string& what, const ResourceCount& c) {
  e.total += c;
  e.lines.push_back({what, c});
}

ResourceCount spec_total(const DesignSpec& d, DspFamily f) { return estimate_design(d, f).total; }

int converters(std::initializer_list<int> widths, int port_bits) {
  int n = 0;
  for (int w : widths) n += w != port_bits ? 1 : 0;
  return n;
}

// ---- the block design's IP cores (arch_block_top.cpp), sized by kBlockMaxCols = the sensor -------

DesignSpec block_ip(const std::string& name, const ResourceOptions& o) {
  DesignSpec d{name, {}, {}, {}};
  const int cols = o.sensor_cols;  // arch_block_top.hpp kBlockMaxCols = 640, kBlockMaxRows = 480
  if (name == "mm2m_sample") {
    mm2m_core(d, cols / 8);
    axis(d, "mm2m_sample_ip in", 128);
    axis(d, "mm2m_sample_ip out", 128);
    axilite(d, "mm2m_sample_ip (in_rows, in_words, ratio_log2, units_per_metre, ctrl)", 5);
  } else if (name == "bilateral_filter") {
    bilateral_core(d, 2 * o.bilateral_radius + 1, cols);
    axis(d, "bilateral_filter_ip in", 32);
    axis(d, "bilateral_filter_ip out", 32);
    axilite(d, "bilateral_filter_ip (rows, cols, gaussian_delta, e_delta_m, ctrl)", 5);
  } else if (name == "half_sample") {
    half_sample_core(d, cols / 4);  // kBlockMaxWords4
    axis(d, "half_sample_ip in", 128);
    axis(d, "half_sample_ip out", 64);
    axilite(d, "half_sample_ip (in_rows, in_words, e_delta_m, ctrl)", 4);
  } else if (name == "depth2vertex") {
    depth2vertex_core(d);
    axis(d, "depth2vertex_ip in", 32);
    axis(d, "depth2vertex_ip out", 128);
    axilite(d, "depth2vertex_ip (rows, cols, fx, fy, cx, cy, ctrl)", 7);
  } else if (name == "vertex2normal") {
    vertex2normal_core(d, cols);
    axis(d, "vertex2normal_ip in", 128);
    axis(d, "vertex2normal_ip out", 128);
    axilite(d, "vertex2normal_ip (rows, cols, ctrl)", 3);
  } else {
    throw std::logic_error("block_ip: no IP for block " + name);
  }
  return d;
}

/// The row-aware width converters (arch_block_top.cpp dwc_unpack / dwc_pack4_ip).
DesignSpec block_dwc(const std::string& ip) {
  DesignSpec d{ip, {}, {}, {}};
  const bool pack = ip.rfind("dwc_pack4", 0) == 0;
  const int wide = ip.rfind("dwc_unpack2", 0) == 0 ? 64 : 128;
  op(d, ip + ": word register", Op::reg, wide);
  if (pack) {
    op(d, ip + ": set_float_lane(word, t % 4, .) (each lane keeps or takes)", Op::mux, 32, 0, 4);
    op(d, ip + ": t < cols ? in.read() : 0", Op::mux, 32);
    op(d, ip + ": words = (cols + 3) / 4", Op::add, 32);
  } else {
    op(d, ip + ": get_float_lane(word, t % LANES)", Op::mux, 32, 0, wide / 32 - 1);
  }
  loop_nest(d, ip, 2);
  op(d, ip + ": t % LANES, t < cols", Op::cmp, 32, 0, 2);
  axis(d, ip + (pack ? " in" : " out"), 32);
  axis(d, ip + (pack ? " out" : " in"), wide);
  axilite(d, ip + (pack ? " (rows, cols, ctrl)" : " (rows, words, cols, ctrl)"), pack ? 3 : 4);
  return d;
}

int link_bits(const std::string& block) {
  int bits = 0;
  for (const BdLink& l : block_design_links())
    if (block == l.from || block == l.to) bits = bits > l.bits ? bits : l.bits;
  return bits;
}

/// "dma3_s2mm" -> 3.
int dma_index(const std::string& block) {
  return block.size() > 3 && std::isdigit(static_cast<unsigned char>(block[3])) ? block[3] - '0' : -1;
}

ResourceEstimate block_architecture(const ResourceOptions& o) {
  ResourceEstimate e;
  e.name = "block";
  int dmas = 0;
  bool dma_both[10] = {};
  for (const BdBlock& b : block_design_blocks()) {
    const std::string n = b.name;
    switch (b.kind) {
      case BdKind::hls_kernel:
        line(e, n + " IP (" + b.what + ", sized for " + std::to_string(o.sensor_cols) + " columns)",
             spec_total(block_ip(n, o), o.dsp));
        break;
      case BdKind::width_converter: {
        const std::string ip = std::string(b.what).substr(0, std::string(b.what).find(' '));
        line(e, n + " (" + b.what + ")", spec_total(block_dwc(ip), o.dsp));
        break;
      }
      case BdKind::axis_broadcast: line(e, n + " (" + b.what + ", PG085)", kBroadcaster); break;
      case BdKind::axis_switch:
        line(e, n + " (" + b.what + ", " + std::to_string(link_bits(n)) + "-bit, assumed)", axis_switch(link_bits(n)));
        break;
      case BdKind::dma_mm2s:
      case BdKind::dma_s2mm: {
        const int k = dma_index(n);
        if (k < 0 || k > 9) throw std::logic_error("block design: DMA block without an index: " + n);
        if (b.kind == BdKind::dma_mm2s) dma_both[k] = true;
        dmas = dmas > k + 1 ? dmas : k + 1;
        line(e, n + " (" + b.what + ", " + std::to_string(link_bits(n)) + "-bit stream, assumed)",
             dma_channel(link_bits(n)));
        break;
      }
    }
  }
  for (int k = 0; k < dmas; ++k) {
    line(e, "AXI DMA " + std::to_string(k) + " registers (assumed)", kDmaRegisters);
    line(e, "AXI DMA " + std::to_string(k) + " HP port interconnect (assumed)",
         hp_interconnect(dma_both[k] ? 2 : 1, 0));
  }
  return e;
}

// ---- coexistence: the five per-kernel tops, each its own m_axi masters on its own HP port -------

ResourceEstimate coexistence_architecture(const ResourceOptions& o) {
  ResourceEstimate e;
  e.name = "coexistence";
  struct Acc {
    const char* kernel;
    int in_bits, out_bits;  ///< the top's gmem0 / gmem1 widths (<kernel>_top.cpp)
  };
  static const Acc kAcc[] = {{"mm2m_sample", 128, 128},
                             {"bilateral_filter", 32, 32},
                             {"half_sample", 128, 64},
                             {"depth2vertex", 32, 128},
                             {"vertex2normal", 128, 128}};
  for (const Acc& a : kAcc) {
    line(e, std::string(a.kernel) + "_top (its m_axi adapters are its DMA engines)",
         estimate_kernel(a.kernel, o).total);
    line(e, std::string(a.kernel) + "_top HP port interconnect: gmem0 + gmem1 (assumed)",
         hp_interconnect(2, converters({a.in_bits, a.out_bits}, o.port_bits)));
  }
  return e;
}

// ---- HLS-level and hybrid: one DATAFLOW top (arch_stages.hpp), sized by kArchMaxCols --------------

DesignSpec arch_dataflow_spec(const ResourceOptions& o, int out_ports) {
  const int dd = 2 * o.bilateral_radius + 1, cols = o.sensor_cols;  // kArchMaxCols = 640 = the sensor
  DesignSpec d{out_ports == 1 ? "hls" : "hybrid" + std::to_string(out_ports), {}, {}, {}};
  const std::string s1 = "arch_stage1_mm2m", s2 = "arch_stage2_window", s3 = "arch_stage3_depth2vertex",
                    s4 = "arch_stage4_vertex2normal";
  op(d, s1 + ": word, held", Op::reg, 64 + 32);
  mm2m_pes(d, s1, 2, 4);
  op(d, s1 + ": level >= 1 get_float_lane, sensor ? mm2m : float", Op::mux, 32, 0, 4);
  op(d, s1 + ": lanes, x0, x1, ox", Op::add, 32, 0, 4);
  op(d, s1 + ": keep, v0, v1, odd / last tests", Op::cmp, 32, 0, 6);
  op(d, s1 + ": pair.a, pair.b select", Op::mux, 32, 0, 2);
  loop_nest(d, s1 + " s1_rows / s1_words", 2);
  clamped_stencil(d, s2 + " (the shared window: float depth)", dd, cols, 32, 1);
  op(d, s2 + ": pair, a pair every other pixel", Op::reg, 64);
  op(d, s2 + ": pair.a / pair.b", Op::mux, 32);
  op(d, s2 + " arch_bilateral_pe: BilateralToDepth on each window pixel", Op::f2fix, 16, 0, dd * dd);
  bilateral_setup(d, s2, dd);
  bilateral_pe(d, s2, dd);
  op(d, s2 + " arch_half_sample_pe: hs_depth_t of the bottom-right 2 x 2", Op::f2fix, 24, 0, 4);
  op(d, s2 + " arch_half_sample_pe: limit = 3 e_delta (constant multiple)", Op::mul, 24, 0);
  half_sample_pes(d, s2 + " arch_half_sample_pe", 1);
  op(d, s2 + ": level, output position tests", Op::cmp, 32, 0, 6);
  op(d, s2 + ": {mm, bf} / {0, hs} select", Op::mux, 64);
  depth2vertex_core(d);
  clamped_stencil(d, s4 + " (ArchPointElem: mm, bf, dv.x, dv.y, dv.z)", 3, cols, 32, 5);
  vertex2normal_pe(d, s4);
  fifo(d, "arch_dataflow s1 (ArchPixelPair, STREAM depth=kArchS1Depth)", cols / 4, 64);
  fifo(d, "arch_dataflow s2 (ArchDepthPair)", 2, 64);
  fifo(d, "arch_dataflow s3 (ArchPointElem)", 2, 160);
  axis(d, "arch top in", 64);
  if (out_ports == 1) {
    axis(d, "arch_hls_top out (ArchElem)", 256);
  } else {
    fifo(d, "arch_hybrid top s4 (arch_elem_t)", 2, 256);
    op(d, "arch_split" + std::to_string(out_ports) + ": element register", Op::reg, 256);
    loop_nest(d, "arch_split" + std::to_string(out_ports) + " split_elems", 1);
    for (int k = 0; k < out_ports; ++k) axis(d, "arch_hybrid top out" + std::to_string(k), 256 / out_ports);
  }
  axilite(d,
          "arch top (level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta, e_delta_m, "
          "hs_e_delta_m, fx, fy, cx, cy, ctrl)",
          13);
  return d;
}

ResourceEstimate dataflow_architecture(const ResourceOptions& o, int out_ports) {
  const DesignSpec top = arch_dataflow_spec(o, out_ports);
  ResourceEstimate e;
  e.name = top.name;
  const std::string top_name = out_ports == 1 ? "arch_hls_top" : "arch_hybrid" + std::to_string(out_ports) + "_top";
  line(e, top_name + " (arch_stages.hpp DATAFLOW, sized for " + std::to_string(o.sensor_cols) + " columns)",
       spec_total(top, o.dsp));
  const int out_bits = 256 / out_ports;
  for (int k = 0; k < out_ports; ++k) {
    const std::string dma = "AXI DMA " + std::to_string(k);
    if (k == 0) line(e, dma + " MM2S (64-bit input stream, assumed)", dma_channel(64));
    line(e, dma + " S2MM (" + std::to_string(out_bits) + "-bit output stream, assumed)", dma_channel(out_bits));
    line(e, dma + " registers (assumed)", kDmaRegisters);
    line(e, dma + " HP port interconnect (assumed)", hp_interconnect(k == 0 ? 2 : 1, 0));
  }
  return e;
}

void attach_thesis_kernel(ResourceEstimate& e, const ResourceOptions& o) {
  // Table 4.2's bilateral_filter is chapter 4's 5x5 design.
  if (e.name == "bilateral_filter" && o.bilateral_radius != 2) return;
  if (const thesis::KernelResourceFigure* f = thesis::table42(e.name)) {
    e.thesis_bram_pct = f->bram_pct, e.thesis_dsp_pct = f->dsp_pct;
    e.thesis_ff_pct = f->ff_pct, e.thesis_lut_pct = f->lut_pct;
  }
}

void attach_thesis_arch(ResourceEstimate& e, const ResourceOptions& o, Arch a) {
  // Table 5.4's architectures ran the 3x3 bilateral filter.
  if (o.bilateral_radius != 1) return;
  if (const thesis::ArchFigure* f = thesis::table54(a)) {
    e.thesis_bram_pct = f->bram_pct, e.thesis_dsp_pct = f->dsp_pct;
    e.thesis_ff_pct = f->ff_pct, e.thesis_lut_pct = f->lut_pct;
  }
}

}  // namespace

std::vector<std::string> resource_kernel_names() {
  return {"mm2m_sample", "bilateral_filter", "half_sample", "depth2vertex", "vertex2normal",
          "track",       "reduce",           "integrate",   "raycast"};
}

std::vector<std::string> resource_architecture_names() { return {"coexistence", "block", "hls", "hybrid2", "hybrid4"}; }

ResourceEstimate estimate_kernel(const std::string& kernel, const ResourceOptions& o) {
  ResourceEstimate e = estimate_design(kernel_top_spec(kernel, o), o.dsp);
  attach_thesis_kernel(e, o);
  return e;
}

ResourceEstimate estimate_architecture(const std::string& arch, const ResourceOptions& o) {
  ResourceEstimate e;
  if (arch == "coexistence") {
    e = coexistence_architecture(o);
    attach_thesis_arch(e, o, Arch::coexistence);
  } else if (arch == "block") {
    e = block_architecture(o);
    attach_thesis_arch(e, o, Arch::block);
  } else if (arch == "hls") {
    e = dataflow_architecture(o, 1);
    attach_thesis_arch(e, o, Arch::hls);
  } else if (arch == "hybrid2") {
    e = dataflow_architecture(o, 2);
  } else if (arch == "hybrid4") {
    e = dataflow_architecture(o, 4);
  } else {
    throw std::invalid_argument("unknown architecture '" + arch +
                                "' for the resource estimate (known: coexistence, block, hls, hybrid2, hybrid4)");
  }
  return e;
}

}  // namespace fpga
}  // namespace hf
