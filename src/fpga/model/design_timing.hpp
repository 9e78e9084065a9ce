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

// The four loop kernels of the tracking and mapping half (issue 10). Their cycles are the hw cost
// model's (src/eval/hw_cost_model.hpp) for one call with the C-simulation's counts, so the SoC
// model and the cost model agree by construction on the compute; what the SoC adds is the DMAs,
// the ports, the DRAM and the PS.
constexpr int kTrackInBits = 192;   ///< TrackInWord: vertex + normal, 6 floats
constexpr int kTrackOutBits = 256;  ///< TrackWord: result, error, J[6]
constexpr int kSumBits = 128;       ///< reduce's 98-bit accumulators as 128-bit words
constexpr int kVoxelBits = 32;      ///< VoxelWord: int16 tsdf, int16 weight
constexpr int kMapPointBits = 96;   ///< raycast's vertex / normal maps: 3 floats per pixel

/// track_hw, one call at pyramid level `level` of a w x h compute size (model maps w x h): its
/// input is the level's pixels and the model's words (the scratchpad refills), one stream.
sim::KernelSpec track(int w, int h, int level);
/// reduce_hw, one call over the level's pixels: the 32 sums leave at the end.
sim::KernelSpec reduce(int w, int h, int level);
/// integrate_hw: the depth copy, then `voxels` frustum-box voxels read, updated and written.
sim::KernelSpec integrate(int w, int h, int volume_res, double voxels);
/// raycast_hw: the empty-brick bitmap, `steps` march iterations, `fetches` brick refills (729
/// voxels each) as input; vertex and normal per pixel out.
sim::KernelSpec raycast(int w, int h, int volume_res, double steps, double fetches);
/// raycast's empty-brick bitmap words (32 bricks of 8^3 each) for a volume side.
int64_t raycast_bitmap_words(int volume_res);
constexpr int kBrickVoxels = 729;     ///< 9^3: a brick of 8^3 cells and its apron
constexpr int kBrickRowBytes = 36;    ///< one burst: a brick row of 9 voxels

/// A pipelined pass-through with fan-out (AXI4-Stream broadcaster): one element per cycle.
sim::KernelSpec broadcast(const char* name, int64_t elems);
/// An AXI4-Stream width converter: `narrow` elements per cycle on its narrow side.
sim::KernelSpec width_converter(const char* name, int64_t in_elems, int64_t out_elems);

}  // namespace timing
}  // namespace fpga
}  // namespace hf
