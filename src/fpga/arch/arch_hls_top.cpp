// The HLS-level dataflow architecture's tops: stage 1 -> 2 -> 3 -> 4 (DATAFLOW), the fat element
// straight to the output stream (one DMA).
#include "fpga/arch/arch_hls_top.hpp"

#include "fpga/arch/arch_stages.hpp"

namespace hf {
namespace fpga {

// The two tops share one interface: AXI-Stream for the data, AXI-Lite for the scalars.
// clang-format off
#define HF_ARCH_HLS_INTERFACE                          \
  _Pragma("HLS INTERFACE axis port=in")                \
  _Pragma("HLS INTERFACE axis port=out")               \
  _Pragma("HLS INTERFACE s_axilite port=level")        \
  _Pragma("HLS INTERFACE s_axilite port=in_rows")      \
  _Pragma("HLS INTERFACE s_axilite port=in_cols")      \
  _Pragma("HLS INTERFACE s_axilite port=ratio_log2")   \
  _Pragma("HLS INTERFACE s_axilite port=units_per_metre") \
  _Pragma("HLS INTERFACE s_axilite port=gaussian_delta") \
  _Pragma("HLS INTERFACE s_axilite port=e_delta_m")    \
  _Pragma("HLS INTERFACE s_axilite port=hs_e_delta_m") \
  _Pragma("HLS INTERFACE s_axilite port=fx")           \
  _Pragma("HLS INTERFACE s_axilite port=fy")           \
  _Pragma("HLS INTERFACE s_axilite port=cx")           \
  _Pragma("HLS INTERFACE s_axilite port=cy")           \
  _Pragma("HLS INTERFACE s_axilite port=return")       \
  _Pragma("HLS DATAFLOW")
// clang-format on

void arch_hls_top(hls::stream<ap_uint<64> >& in, hls::stream<ArchElem>& out, int level, int in_rows, int in_cols,
                  int ratio_log2, float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m,
                  float fx, float fy, float cx, float cy) {
  HF_ARCH_HLS_INTERFACE
  arch_dataflow<3>(in, out, level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta, e_delta_m,
                   hs_e_delta_m, fx, fy, cx, cy);
}

void arch_hls_5x5_top(hls::stream<ap_uint<64> >& in, hls::stream<ArchElem>& out, int level, int in_rows,
                      int in_cols, int ratio_log2, float units_per_metre, float gaussian_delta, float e_delta_m,
                      float hs_e_delta_m, float fx, float fy, float cx, float cy) {
  HF_ARCH_HLS_INTERFACE
  arch_dataflow<5>(in, out, level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta, e_delta_m,
                   hs_e_delta_m, fx, fy, cx, cy);
}

}  // namespace fpga
}  // namespace hf
