#pragma once
// Each hw design's loop as the timed model sees it (private to src/fpga/model): trip count,
// elements in and out, when the outputs start (line-buffer fill) and the pipeline depth. Trip
// counts and stream widths are those of src/kernels/<kernel>/<kernel>_hw.hpp; pipeline depths are
// estimates (tens of cycles: they move a frame by well under 0.1 %).
#include "fpga/model/soc_sim.hpp"

namespace hf {
namespace fpga {
namespace timing {

// Stream element widths of the per-kernel designs, in bits.
constexpr int kRawWordBits = 128;    ///< mm2m_sample in: 8 x uint16
constexpr int kDepthWordBits = 128;  ///< mm2m_sample out, half_sample in: 4 x float
constexpr int kHalfOutWordBits = 64; ///< half_sample out: 2 x float
constexpr int kDepthBits = 32;       ///< bilateral_filter in/out, depth2vertex in: one float
constexpr int kPointBits = 128;      ///< depth2vertex out, vertex2normal in/out: 3 floats + pad
// The chapter-5 HLS-level top (listing 5.1): 64-bit words in, the 256-bit aggregated element out.
constexpr int kHlsInWordBits = 64;   ///< 4 x uint16 (level 0) or 2 x float (levels >= 1)
constexpr int kAggBits = 256;        ///< mm_out, bf_out / hs_out, dv_out, vn_out

/// mm2m_sample_hw: one 128-bit input word (8 px, 8 PEs) per cycle, two cycles per word at ratio 1.
sim::KernelSpec mm2m_sample(int in_w, int in_h, int ratio);
/// bilateral_filter_hw (clamped_stencil): (h + r) x (w + r) iterations, outputs from (r, r) on.
sim::KernelSpec bilateral_filter(int w, int h, int radius);
/// half_sample_hw: one 4-float word (4 PEs) per cycle over all input rows; odd rows emit.
sim::KernelSpec half_sample(int in_w, int in_h);
/// depth2vertex_hw: one pixel per cycle.
sim::KernelSpec depth2vertex(int w, int h);
/// vertex2normal_hw (3x3 clamped_stencil): (h + 1) x (w + 1) iterations.
sim::KernelSpec vertex2normal(int w, int h);

/// HLS-level stage 1: level 0 mm2m_sample on 4-pixel words; else pass-through of 2-float words.
sim::KernelSpec hls_stage_input(int in_w, int in_h, int ratio, bool level0);
/// HLS-level stage 2, the shared window: bilateral_filter (level 0) or half_sample at one input
/// pixel per cycle (levels >= 1).
sim::KernelSpec hls_stage_window(int in_w, int in_h, int radius, bool level0);

/// A pipelined pass-through with fan-out (AXI4-Stream broadcaster): one element per cycle.
sim::KernelSpec broadcast(const char* name, int64_t elems);
/// An AXI4-Stream width converter: `narrow` elements per cycle on its narrow side.
sim::KernelSpec width_converter(const char* name, int64_t in_elems, int64_t out_elems);

}  // namespace timing
}  // namespace fpga
}  // namespace hf
