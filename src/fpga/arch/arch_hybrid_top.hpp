#pragma once
// The hybrid architecture's synthesis tops (the thesis's open question, SPEC "The dataflow
// architectures"): the HLS-level dataflow region of arch_stages.hpp unchanged, with its 256-bit
// element split over 2 output streams of 128 bits or 4 of 64 bits (each on its own DMA and HP
// port), so the fat stream no longer needs 4 cycles of one 64-bit port per element. Input as
// arch_hls_top (one DMA, 64-bit words). _5x5: the radius-2 bilateral; otherwise 3x3.
#include <ap_int.h>
#include <hls_stream.h>

namespace hf {
namespace fpga {

/// out0 = element lanes 0-3 {mm, bf, dv.x, dv.y}, out1 = lanes 4-7 {dv.z, vn.x, vn.y, vn.z}.
void arch_hybrid2_top(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<128> >& out0,
                      hls::stream<ap_uint<128> >& out1, int level, int in_rows, int in_cols, int ratio_log2,
                      float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m, float fx,
                      float fy, float cx, float cy);
void arch_hybrid2_5x5_top(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<128> >& out0,
                          hls::stream<ap_uint<128> >& out1, int level, int in_rows, int in_cols, int ratio_log2,
                          float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m, float fx,
                          float fy, float cx, float cy);
/// out0 .. out3 = element lanes {0, 1}, {2, 3}, {4, 5}, {6, 7}.
void arch_hybrid4_top(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<64> >& out0, hls::stream<ap_uint<64> >& out1,
                      hls::stream<ap_uint<64> >& out2, hls::stream<ap_uint<64> >& out3, int level, int in_rows,
                      int in_cols, int ratio_log2, float units_per_metre, float gaussian_delta, float e_delta_m,
                      float hs_e_delta_m, float fx, float fy, float cx, float cy);
void arch_hybrid4_5x5_top(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<64> >& out0,
                          hls::stream<ap_uint<64> >& out1, hls::stream<ap_uint<64> >& out2,
                          hls::stream<ap_uint<64> >& out3, int level, int in_rows, int in_cols, int ratio_log2,
                          float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m, float fx,
                          float fy, float cx, float cy);

}  // namespace fpga
}  // namespace hf
