// The four chapter-5 architectures as wiring of timed blocks (arch_plans.hpp): coexistence
// (figure 5.4, schedule 5.6), block-level dataflow (figure 5.12, schedule 5.13), HLS-level
// dataflow (listing 5.1) and the hybrid. Byte counts are the buffers each DMA moves; element
// widths are the designs' stream widths.
#include "fpga/model/arch_plans.hpp"

#include <map>
#include <stdexcept>
#include <string>

#include "fpga/arch/designs.hpp"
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
  void block(const std::string& unit, const sim::KernelSpec& k, int in, std::vector<int> outs, bool kernel = true) {
    c.blocks.push_back({unit, k, in, std::move(outs), kernel});
  }
};

std::string dma_name(int port, bool write) { return "DMA" + std::to_string(port) + (write ? " write" : " read"); }

/// Coexistence (thesis 5.3, figure 5.4): the five per-kernel tops, each with its own DMA pair on
/// its own port, called by the PS per level in the order of figure 5.6a (the schedule the
/// C-simulation runs, src/fpga/arch/designs.cpp).
ArchPlan coexistence(const Pyramid& p, int radius, const Part& part) {
  ArchPlan a;
  a.frame_pipelined = true;
  std::map<std::pair<CoexKernel, int>, int> call_of;  // (kernel, level) -> call index
  auto dep = [&](CoexKernel k, int level) { return std::vector<int>{call_of.at({k, level})}; };
  for (const CoexTask& t : coexistence_schedule()) {
    if (t.level >= p.levels) continue;
    const int l = t.level;
    const int64_t px = int64_t(p.w[l]) * p.h[l];
    std::vector<int> deps;
    int64_t in_bytes = 0, out_bytes = 0;
    int in_bits = 0, out_bits = 0;
    sim::KernelSpec k;
    switch (t.kernel) {
      case CoexKernel::mm2m_sample:
        k = timing::mm2m_sample(p.sensor_w, p.sensor_h, p.ratio);
        in_bytes = int64_t(p.sensor_h) * ceil_div(p.sensor_w, 8) * 16, in_bits = kRawWordBits;
        out_bytes = k.out_elems * 16, out_bits = kDepthWordBits;
        break;
      case CoexKernel::bilateral_filter:
        k = timing::bilateral_filter(p.w[0], p.h[0], radius);
        deps = dep(CoexKernel::mm2m_sample, 0);
        in_bytes = out_bytes = px * 4, in_bits = out_bits = kDepthBits;
        break;
      case CoexKernel::half_sample:
        k = timing::half_sample(p.w[l - 1], p.h[l - 1]);
        deps = l == 1 ? dep(CoexKernel::bilateral_filter, 0) : dep(CoexKernel::half_sample, l - 1);
        in_bytes = int64_t(p.h[l - 1]) * ceil_div(p.w[l - 1], 4) * 16, in_bits = kDepthWordBits;
        out_bytes = k.out_elems * 8, out_bits = kHalfOutWordBits;
        break;
      case CoexKernel::depth2vertex:
        k = timing::depth2vertex(p.w[l], p.h[l]);
        deps = l == 0 ? dep(CoexKernel::bilateral_filter, 0) : dep(CoexKernel::half_sample, l);
        in_bytes = px * 4, in_bits = kDepthBits, out_bytes = px * 16, out_bits = kPointBits;
        break;
      case CoexKernel::vertex2normal:
        k = timing::vertex2normal(p.w[l], p.h[l]);
        deps = dep(CoexKernel::depth2vertex, l);
        in_bytes = out_bytes = px * 16, in_bits = out_bits = kPointBits;
        break;
    }
    const std::string name = coex_kernel_name(t.kernel);
    const int port = static_cast<int>(t.kernel) % part.ports;
    CallBuilder b;
    b.c.unit = name;
    b.c.task = level_task(name.c_str(), l);
    b.c.level = l;
    b.c.deps = deps;
    const int fin = b.fifo(), fout = b.fifo();
    b.dma(name + " DMA read", false, port, in_bytes, in_bits, fin);
    b.block(name, k, fin, {fout});
    b.dma(name + " DMA write", true, port, out_bytes, out_bits, fout);
    call_of[{t.kernel, l}] = static_cast<int>(a.calls.size());
    a.calls.push_back(b.c);
  }
  return a;
}

/// The timed block of a block-design IP core at level l (its input: `in` elements).
sim::KernelSpec block_design_timing(const BdBlock& blk, const Pyramid& p, int l, int radius, int64_t in, int in_bits,
                                    int out_bits) {
  const int64_t px = int64_t(p.w[l]) * p.h[l];
  switch (blk.kind) {
    case BdKind::hls_kernel:
      switch (blk.id) {
        case BdBlockId::mm2m_sample: return timing::mm2m_sample(p.sensor_w, p.sensor_h, p.ratio);
        case BdBlockId::bilateral_filter: return timing::bilateral_filter(p.w[0], p.h[0], radius);
        case BdBlockId::half_sample: return timing::half_sample(p.w[l - 1], p.h[l - 1]);
        case BdBlockId::depth2vertex: return timing::depth2vertex(p.w[l], p.h[l]);
        case BdBlockId::vertex2normal: return timing::vertex2normal(p.w[l], p.h[l]);
        default: break;
      }
      break;
    case BdKind::width_converter:
      // Rows stay padded to whole wide beats: unpacking yields the level's pixels, packing
      // h x ceil(w / floats-per-beat) beats.
      return timing::width_converter(blk.name, in, out_bits < in_bits ? px : int64_t(p.h[l]) * ceil_div(p.w[l], out_bits / 32));
    case BdKind::axis_switch:
    case BdKind::axis_broadcast: return timing::broadcast(blk.name, in);
    default: break;
  }
  throw std::logic_error(std::string("fpga model: no timing for block ") + blk.name);
}

/// Block-level dataflow (thesis figure 5.12): the block design of src/fpga/arch/designs.cpp, the
/// same table the C-simulation executes, one call per level over the blocks on that level's
/// path. DMA n sits on port n (modulo the part's ports).
ArchPlan block_level(const Pyramid& p, int radius, const Part& part) {
  ArchPlan a;
  for (int l = 0; l < p.levels; ++l) {
    CallBuilder b;
    b.c.unit = "block design";
    b.c.task = "levels L" + std::to_string(l);
    b.c.level = l;
    if (l > 0) b.c.deps = {l - 1};
    const unsigned bit = 1u << l;
    std::vector<const BdLink*> links;
    std::vector<int64_t> count;  // elements each link carries at this level
    for (const BdLink& k : block_design_links())
      if (k.levels & bit) {
        links.push_back(&k);
        count.push_back(-1);
        b.fifo();
      }
    auto link_index = [&](const char* block, bool as_source) {
      std::vector<int> ids;
      for (size_t i = 0; i < links.size(); ++i)
        if (std::string(as_source ? links[i]->from : links[i]->to) == block) ids.push_back(static_cast<int>(i));
      return ids;
    };
    for (const BdBlock& blk : block_design_blocks()) {
      if (!(blk.levels & bit)) continue;
      const std::vector<int> ins = link_index(blk.name, false), outs = link_index(blk.name, true);
      const std::string dma = std::string(blk.name).substr(0, 4);  // "dma0" .. "dma4"
      if (blk.kind == BdKind::dma_mm2s) {
        const int64_t words = l == 0 ? int64_t(p.sensor_h) * ceil_div(p.sensor_w, 8)
                                     : int64_t(p.h[l - 1]) * ceil_div(p.w[l - 1], 4);
        count[outs.at(0)] = words;
        b.dma(blk.name, false, (dma[3] - '0') % part.ports, words * links[outs[0]]->bits / 8, links[outs[0]]->bits,
              outs[0]);
        continue;
      }
      const int in = ins.at(0);
      if (count[in] < 0) throw std::logic_error(std::string("fpga model: block design out of order at ") + blk.name);
      if (blk.kind == BdKind::dma_s2mm) {
        b.dma(blk.name, true, (dma[3] - '0') % part.ports, count[in] * links[in]->bits / 8, links[in]->bits, in);
        continue;
      }
      const sim::KernelSpec k =
          block_design_timing(blk, p, l, radius, count[in], links[in]->bits, outs.empty() ? 0 : links[outs[0]]->bits);
      for (int o : outs) count[o] = k.out_elems;
      b.block(blk.name, k, in, outs, blk.kind == BdKind::hls_kernel);
    }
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
