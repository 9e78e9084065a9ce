#pragma once
// The HLS-level dataflow architecture's synthesis tops (thesis section 5.4.3, listing 5.1; stages in
// arch_stages.hpp): ONE IP core running one pyramid level per call, AXI-Stream in (one DMA, 64-bit
// words: level 0 the sensor frame as 4 uint16, levels >= 1 the previous level's depth as 2 floats,
// rows padded to whole words) and AXI-Stream out (one DMA, the 256-bit interleaved element per
// output pixel, raster order). Scalars over AXI-Lite. arch_hls_top is the thesis's (3x3 bilateral,
// what fits beside the other four kernels); arch_hls_5x5_top the 5x5 (radius 2). Both use the
// piecewise-linear range weight of the per-kernel hw schedule.
#include <ap_int.h>
#include <hls_stream.h>

#include "fpga/arch/arch_element.hpp"

namespace hf {
namespace fpga {

/// level: 0 (mm2m_sample + bilateral_filter) or 1, 2 (half_sample). in_rows x in_cols: the input's
/// pixels (level 0 the sensor frame, ratio 1 << ratio_log2; level >= 1 the previous level's depth,
/// ratio_log2 unused). fx .. cy: the level's intrinsics. Output: arch_out_rows x arch_out_cols
/// elements (arch_stages.hpp).
void arch_hls_top(hls::stream<ap_uint<64> >& in, hls::stream<ArchElem>& out, int level, int in_rows, int in_cols,
                  int ratio_log2, float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m,
                  float fx, float fy, float cx, float cy);
void arch_hls_5x5_top(hls::stream<ap_uint<64> >& in, hls::stream<ArchElem>& out, int level, int in_rows,
                      int in_cols, int ratio_log2, float units_per_metre, float gaussian_delta, float e_delta_m,
                      float hs_e_delta_m, float fx, float fy, float cx, float cy);

}  // namespace fpga
}  // namespace hf
