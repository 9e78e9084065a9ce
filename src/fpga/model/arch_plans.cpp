// The four chapter-5 architectures as wiring of timed blocks (arch_plans.hpp): coexistence
// (figure 5.4, schedule 5.6), block-level dataflow (figure 5.12, schedule 5.13), HLS-level
// dataflow (listing 5.1) and the hybrid. Byte counts are the buffers each DMA moves; element
// widths are the designs' stream widths.
#include "fpga/model/arch_plans.hpp"

#include <stdexcept>
#include <string>

#include "fpga/model/design_timing.hpp"

namespace hf {
namespace fpga {

namespace {

using timing::kAggBits;
using timing::kDepthBits;
using timing::kDepthWordBits;
using timing::kHalfOutWordBits;
using timing::kHlsInWordBits;
using timing::kPointBits;
using timing::kRawWordBits;

constexpr int64_t kFifoElements = 256;  ///< AXI-Stream FIFOs / HLS stream depths between blocks

int64_t ceil_div(int64_t a, int64_t b) { return (a + b - 1) / b; }

/// Level sizes: level 0 is the compute size (sensor / ratio), each next level half of it.
struct Pyramid {
  int sensor_w, sensor_h, ratio, levels;
  int w[3], h[3];
};

Pyramid pyramid_of(const ModelOptions& o) {
  if (o.ratio != 1 && o.ratio != 2 && o.ratio != 4 && o.ratio != 8)
    throw std::invalid_argument("fpga model: ratio " + std::to_string(o.ratio) + " is not 1, 2, 4 or 8");
  if (o.levels < 1 || o.levels > 3)
    throw std::invalid_argument("fpga model: levels " + std::to_string(o.levels) + " is not 1, 2 or 3");
  if (o.sensor_width < 8 || o.sensor_height < 8)
    throw std::invalid_argument("fpga model: sensor size " + std::to_string(o.sensor_width) + "x" +
                                std::to_string(o.sensor_height) + " is too small");
  Pyramid p{o.sensor_width, o.sensor_height, o.ratio, o.levels, {}, {}};
  p.w[0] = o.sensor_width / o.ratio;
  p.h[0] = o.sensor_height / o.ratio;
  for (int l = 1; l < 3; ++l) {
    p.w[l] = p.w[l - 1] / 2;
    p.h[l] = p.h[l - 1] / 2;
  }
  if (p.w[o.levels - 1] < 2 || p.h[o.levels - 1] < 2)
    throw std::invalid_argument("fpga model: the coarsest level is smaller than 2x2 pixels");
  return p;
}

/// Builder of one call's graph: FIFOs, DMAs and blocks by name.
struct CallBuilder {
  CallPlan c;
  int fifo() {
    c.fifo_capacity.push_back(kFifoElements);
    return static_cast<int>(c.fifo_capacity.size()) - 1;
  }
  void dma(const std::string& unit, bool write, int port, int64_t bytes, int elem_bits, int f) {
    c.dmas.push_back({unit, write, port, bytes, elem_bits, f});
  }
  void block(const std::string& unit, const sim::KernelSpec& k, int in, std::vector<int> outs) {
    c.blocks.push_back({unit, k, in, std::move(outs)});
  }
};

std::string level_task(const char* kernel, int level) { return std::string(kernel) + " L" + std::to_string(level); }
std::string dma_name(int port, bool write) { return "DMA" + std::to_string(port) + (write ? " write" : " read"); }

/// Coexistence (thesis 5.3, figure 5.4): the five per-kernel tops, each with its own DMA pair on
/// its own port, called by the PS per level in the order of figure 5.6a.
ArchPlan coexistence(const Pyramid& p, int radius, const Part& part) {
  enum Unit { kMm2m, kBilateral, kHalf, kD2v, kV2n };
  const char* names[] = {"mm2m_sample", "bilateral_filter", "half_sample", "depth2vertex", "vertex2normal"};
  ArchPlan a;
  a.frame_pipelined = true;
  auto call = [&](Unit u, int level, std::vector<int> deps, int64_t in_bytes, int in_bits, const sim::KernelSpec& k,
                  int64_t out_bytes, int out_bits) {
    const int port = u % part.ports;
    CallBuilder b;
    b.c.unit = names[u];
    b.c.task = level_task(names[u], level);
    b.c.level = level;
    b.c.deps = std::move(deps);
    const int fin = b.fifo(), fout = b.fifo();
    b.dma(std::string(names[u]) + " DMA read", false, port, in_bytes, in_bits, fin);
    b.block(names[u], k, fin, {fout});
    b.dma(std::string(names[u]) + " DMA write", true, port, out_bytes, out_bits, fout);
    a.calls.push_back(b.c);
    return static_cast<int>(a.calls.size()) - 1;
  };
  const int64_t raw_bytes = int64_t(p.sensor_h) * ceil_div(p.sensor_w, 8) * 16;
  const sim::KernelSpec mm = timing::mm2m_sample(p.sensor_w, p.sensor_h, p.ratio);
  const int c_mm = call(kMm2m, 0, {}, raw_bytes, kRawWordBits, mm, mm.out_elems * 16, kDepthWordBits);
  const int64_t depth0 = int64_t(p.w[0]) * p.h[0] * 4;
  const int c_bf = call(kBilateral, 0, {c_mm}, depth0, kDepthBits, timing::bilateral_filter(p.w[0], p.h[0], radius),
                        depth0, kDepthBits);
  int depth_src[3] = {c_bf, -1, -1};  // the call that produced each level's depth
  int vertex_src[3] = {-1, -1, -1};
  // Figure 5.6a's order: half_sample L1 and depth2vertex L0 both wait for the bilateral filter.
  for (int l = 1; l < p.levels; ++l) {
    const sim::KernelSpec hs = timing::half_sample(p.w[l - 1], p.h[l - 1]);
    const int64_t in_bytes = int64_t(p.h[l - 1]) * ceil_div(p.w[l - 1], 4) * 16;
    depth_src[l] = call(kHalf, l, {depth_src[l - 1]}, in_bytes, kDepthWordBits, hs, hs.out_elems * 8, kHalfOutWordBits);
  }
  for (int l = 0; l < p.levels; ++l) {
    const int64_t px = int64_t(p.w[l]) * p.h[l];
    vertex_src[l] = call(kD2v, l, {depth_src[l]}, px * 4, kDepthBits, timing::depth2vertex(p.w[l], p.h[l]), px * 16,
                         kPointBits);
  }
  for (int l = 0; l < p.levels; ++l) {
    const int64_t px = int64_t(p.w[l]) * p.h[l];
    call(kV2n, l, {vertex_src[l]}, px * 16, kPointBits, timing::vertex2normal(p.w[l], p.h[l]), px * 16, kPointBits);
  }
  return a;
}

/// Block-level dataflow (thesis figure 5.12, as src/fpga/arch/designs.cpp lays it out): one chain
/// of AXI-Stream IPs per level call; stream switches pick mm2m_sample -> bilateral_filter (level
/// 0) or half_sample (levels >= 1); broadcasts send every result DRAM must keep to a one-way DMA,
/// through width converters to 128-bit beats. DMA i sits on port i (modulo the part's ports):
/// DMA0 reads the input and writes mm2m's output, DMA1 the filtered depth, DMA2 the half-sampled
/// depth, DMA3 the vertices, DMA4 the normals.
ArchPlan block_level(const Pyramid& p, int radius, const Part& part) {
  ArchPlan a;
  auto port_of = [&](int dma) { return dma % part.ports; };
  for (int l = 0; l < p.levels; ++l) {
    CallBuilder b;
    b.c.unit = "block design";
    b.c.task = "levels L" + std::to_string(l);
    b.c.level = l;
    if (l > 0) b.c.deps = {l - 1};
    const int64_t px = int64_t(p.w[l]) * p.h[l];
    const int64_t depth_words = int64_t(p.h[l]) * ceil_div(p.w[l], 4);  // 4 floats per 128-bit beat
    const int f_in = b.fifo(), f_depth = b.fifo(), f_depth_dram = b.fifo(), f_depth_pack = b.fifo();
    const int depth_dma = l == 0 ? 1 : 2;
    if (l == 0) {
      const sim::KernelSpec mm = timing::mm2m_sample(p.sensor_w, p.sensor_h, p.ratio);
      b.dma(dma_name(0, false), false, port_of(0), int64_t(p.sensor_h) * ceil_div(p.sensor_w, 8) * 16, kRawWordBits,
            f_in);
      const int f_mm = b.fifo(), f_mm_dram = b.fifo(), f_mm_next = b.fifo(), f_bf_in = b.fifo();
      b.block("mm2m_sample", mm, f_in, {f_mm});
      b.block("broadcast mm2m", timing::broadcast("broadcast", mm.out_elems), f_mm, {f_mm_dram, f_mm_next});
      b.dma(dma_name(0, true), true, port_of(0), mm.out_elems * 16, kDepthWordBits, f_mm_dram);
      b.block("width 128->32", timing::width_converter("width converter", mm.out_elems, px), f_mm_next, {f_bf_in});
      b.block("bilateral_filter", timing::bilateral_filter(p.w[0], p.h[0], radius), f_bf_in, {f_depth});
    } else {
      const sim::KernelSpec hs = timing::half_sample(p.w[l - 1], p.h[l - 1]);
      b.dma(dma_name(0, false), false, port_of(0), int64_t(p.h[l - 1]) * ceil_div(p.w[l - 1], 4) * 16,
            kDepthWordBits, f_in);
      const int f_hs = b.fifo();
      b.block("half_sample", hs, f_in, {f_hs});
      b.block("width 64->32", timing::width_converter("width converter", hs.out_elems, px), f_hs, {f_depth});
    }
    const int f_d2v_in = b.fifo(), f_vertex = b.fifo(), f_vertex_dram = b.fifo(), f_v2n_in = b.fifo(),
              f_normal = b.fifo();
    b.block("broadcast depth", timing::broadcast("broadcast", px), f_depth, {f_depth_dram, f_d2v_in});
    b.block("width 32->128", timing::width_converter("width converter", px, depth_words), f_depth_dram,
            {f_depth_pack});
    b.dma(dma_name(depth_dma, true), true, port_of(depth_dma), depth_words * 16, kDepthWordBits, f_depth_pack);
    b.block("depth2vertex", timing::depth2vertex(p.w[l], p.h[l]), f_d2v_in, {f_vertex});
    b.block("broadcast vertex", timing::broadcast("broadcast", px), f_vertex, {f_vertex_dram, f_v2n_in});
    b.dma(dma_name(3, true), true, port_of(3), px * 16, kPointBits, f_vertex_dram);
    b.block("vertex2normal", timing::vertex2normal(p.w[l], p.h[l]), f_v2n_in, {f_normal});
    b.dma(dma_name(4, true), true, port_of(4), px * 16, kPointBits, f_normal);
    a.calls.push_back(b.c);
  }
  return a;
}

/// HLS-level dataflow (listing 5.1) and the hybrid: one top, four stages appending to the 256-bit
/// element; `out_ports` DMAs carry 256 / out_ports bits of it each (1: the thesis's design).
ArchPlan hls_level(const Pyramid& p, int radius, int out_ports, const Part& part) {
  ArchPlan a;
  for (int l = 0; l < p.levels; ++l) {
    CallBuilder b;
    b.c.unit = "hls top";
    b.c.task = "levels L" + std::to_string(l);
    b.c.level = l;
    if (l > 0) b.c.deps = {l - 1};
    const int in_w = l == 0 ? p.sensor_w : p.w[l - 1], in_h = l == 0 ? p.sensor_h : p.h[l - 1];
    const int64_t px = int64_t(p.w[l]) * p.h[l];
    const int f_in = b.fifo(), f1 = b.fifo(), f2 = b.fifo(), f3 = b.fifo();
    const int64_t in_bytes = l == 0 ? int64_t(in_w) * in_h * 2 : int64_t(in_w) * in_h * 4;
    b.dma(dma_name(0, false), false, 0, in_bytes, kHlsInWordBits, f_in);
    b.block("stage 1 (mm2m / pass)", timing::hls_stage_input(in_w, in_h, p.ratio, l == 0), f_in, {f1});
    // The window sees the depth map of this level's input: mm2m's output at level 0.
    const int win_w = l == 0 ? p.w[0] : in_w, win_h = l == 0 ? p.h[0] : in_h;
    b.block("stage 2 (shared window)", timing::hls_stage_window(win_w, win_h, radius, l == 0), f1, {f2});
    b.block("stage 3 (depth2vertex)", timing::depth2vertex(p.w[l], p.h[l]), f2, {f3});
    std::vector<int> outs;
    for (int k = 0; k < out_ports; ++k) outs.push_back(b.fifo());
    b.block("stage 4 (vertex2normal)", timing::vertex2normal(p.w[l], p.h[l]), f3, outs);
    for (int k = 0; k < out_ports; ++k) {
      const int port = k % part.ports;
      b.dma(dma_name(port, true), true, port, px * kAggBits / 8 / out_ports, kAggBits / out_ports, outs[k]);
    }
    a.calls.push_back(b.c);
  }
  return a;
}

}  // namespace

ArchPlan plan_architecture(const ModelOptions& o, const Part& part) {
  const Pyramid p = pyramid_of(o);
  if (o.bilateral_radius != 1 && o.bilateral_radius != 2)
    throw std::invalid_argument("fpga model: bilateral radius " + std::to_string(o.bilateral_radius) +
                                " has no design (1: 3x3, 2: 5x5)");
  switch (o.arch) {
    case Arch::coexistence: return coexistence(p, o.bilateral_radius, part);
    case Arch::block: return block_level(p, o.bilateral_radius, part);
    case Arch::hls: return hls_level(p, o.bilateral_radius, 1, part);
    case Arch::hybrid:
      if (o.hybrid_ports != 2 && o.hybrid_ports != 4)
        throw std::invalid_argument("fpga model: --hybrid-ports " + std::to_string(o.hybrid_ports) +
                                    " is not 2 or 4 (the 256-bit element splits into 128- or 64-bit parts)");
      return hls_level(p, o.bilateral_radius, o.hybrid_ports, part);
  }
  throw std::invalid_argument("fpga model: unknown architecture");
}

}  // namespace fpga
}  // namespace hf
