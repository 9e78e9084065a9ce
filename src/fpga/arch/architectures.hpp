#pragma once
// The chapter-5 multi-kernel architectures (thesis section 5.3-5.4, SPEC "The dataflow
// architectures") as C-simulated HLS code: the first five kernels (mm2m_sample, bilateral_filter,
// half_sample, depth2vertex, vertex2normal) over the three pyramid levels, producing the seven
// outputs of table 5.1 per frame. Each architecture composes the kernels' own hw designs
// (src/kernels/<kernel>/<kernel>_hw.hpp), so its outputs are bit for bit those of the per-kernel
// hw schedule (run_per_kernel_hw); tests/fpga checks that on real frames.
#include <cstdint>
#include <string>

#include "hlsfusion/kernels.hpp"
#include "hlsfusion/types.hpp"

namespace hf::fpga {

enum class Arch {
  coexistence,  ///< five per-kernel tops, one DMA and HP port each; the PS calls them per level
  block,        ///< AXI-Stream IPs chained by a block design: broadcasts, stream switches, one-way DMAs
  hls,          ///< one HLS top with DATAFLOW, multi-modal stages, one fat 256-bit element out
  hybrid,       ///< hls, with the fat element split over hybrid_ports DMAs / ports
};
constexpr int kArchCount = 4;

const char* arch_name(Arch a);
/// "coexistence", "block", "hls", "hybrid" -> Arch; anything else: std::invalid_argument naming it.
Arch parse_arch(const std::string& name);

/// The first five kernels' parameters for one frame (the pipeline's, at compute size).
struct PreprocessParams {
  Mm2mParams mm2m;             ///< ratio (1, 2, 4, 8) and the sensor's depth units per metre
  BilateralParams bilateral;   ///< radius 1 (3x3, what the thesis used when the five share the chip) or 2 (5x5)
  HalfSampleParams half_sample;
  Intrinsics K;                ///< level-0 (compute size) intrinsics; level l uses K.level(l)
  int levels = 3;              ///< pyramid levels (table 5.1: 3)
  int hybrid_ports = 2;        ///< hybrid only: DMAs / ports the 256-bit element is split over (2 or 4)
};

/// Table 5.1's outputs for one frame. depth[0] = mm2m's output (unfiltered), filtered = level-0
/// bilateral output; depth[l] for l >= 1 = the half-sampled depths; vertex/normal per level.
struct SevenOutputs {
  Image<float> mm2m;                 ///< level 0, unfiltered metres
  Image<float> filtered;             ///< level 0, bilateral_filter output
  Image<float> half[2];              ///< levels 1 and 2 (half_sample of the level above)
  Image<Vec3f> vertex[3];            ///< depth2vertex per level (level 0 from `filtered`)
  Image<Vec3f> normal[3];            ///< vertex2normal per level
};

/// The frame through architecture `a` (C-simulated). Throws std::invalid_argument for parameters
/// the designs do not support (naming the parameter), InputError for a malformed image.
void run_architecture(SevenOutputs& out, Arch a, const Image<uint16_t>& raw, const PreprocessParams& p);

/// The reference: the same frame through the per-kernel hw schedule, as the pipeline runs it
/// (hf::hw::mm2m_sample, bilateral_filter, half_sample, depth2vertex, vertex2normal per level).
void run_per_kernel_hw(SevenOutputs& out, const Image<uint16_t>& raw, const PreprocessParams& p);

/// Bitwise comparison of every element of the seven outputs (NaN equal to the same NaN bits).
struct VerifyCounts {
  int frames = 0;
  uint64_t elements = 0;    ///< scalars compared (a Vec3f counts 3)
  uint64_t mismatches = 0;  ///< scalars whose bits differ, plus every element of a size mismatch
};
void compare_outputs(VerifyCounts& acc, const SevenOutputs& a, const SevenOutputs& b);

}  // namespace hf::fpga
