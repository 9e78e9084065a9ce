// The hybrid architecture's tops: the HLS-level stages 1 -> 4 (DATAFLOW), then a split stage that
// puts each element's lanes on 2 or 4 output streams (one DMA each).
#include "fpga/arch/arch_hybrid_top.hpp"

#include "fpga/arch/arch_stages.hpp"

namespace hf {
namespace fpga {

namespace {

template <int D>
void hybrid2_stages(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<128> >& out0, hls::stream<ap_uint<128> >& out1,
                    int level, int in_rows, int in_cols, int ratio_log2, float units_per_metre, float gaussian_delta,
                    float e_delta_m, float hs_e_delta_m, float fx, float fy, float cx, float cy) {
  // clang-format off
#pragma HLS INLINE
  // clang-format on
  hls::stream<arch_elem_t> s4("arch_elem");
  arch_dataflow<D>(in, s4, level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta, e_delta_m,
                   hs_e_delta_m, fx, fy, cx, cy);
  arch_split2<kArchMaxRows, kArchMaxCols>(s4, out0, out1, level, in_rows, in_cols, ratio_log2);
}

template <int D>
void hybrid4_stages(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<64> >& out0, hls::stream<ap_uint<64> >& out1,
                    hls::stream<ap_uint<64> >& out2, hls::stream<ap_uint<64> >& out3, int level, int in_rows,
                    int in_cols, int ratio_log2, float units_per_metre, float gaussian_delta, float e_delta_m,
                    float hs_e_delta_m, float fx, float fy, float cx, float cy) {
  // clang-format off
#pragma HLS INLINE
  // clang-format on
  hls::stream<arch_elem_t> s4("arch_elem");
  arch_dataflow<D>(in, s4, level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta, e_delta_m,
                   hs_e_delta_m, fx, fy, cx, cy);
  arch_split4<kArchMaxRows, kArchMaxCols>(s4, out0, out1, out2, out3, level, in_rows, in_cols, ratio_log2);
}

}  // namespace

// The tops share one interface: AXI-Stream for the data, AXI-Lite for the scalars.
// clang-format off
#define HF_ARCH_HYBRID_SCALARS                         \
  _Pragma("HLS INTERFACE axis port=in")                \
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
#define HF_ARCH_HYBRID2_INTERFACE                      \
  _Pragma("HLS INTERFACE axis port=out0")              \
  _Pragma("HLS INTERFACE axis port=out1")              \
  HF_ARCH_HYBRID_SCALARS
#define HF_ARCH_HYBRID4_INTERFACE                      \
  _Pragma("HLS INTERFACE axis port=out0")              \
  _Pragma("HLS INTERFACE axis port=out1")              \
  _Pragma("HLS INTERFACE axis port=out2")              \
  _Pragma("HLS INTERFACE axis port=out3")              \
  HF_ARCH_HYBRID_SCALARS
// clang-format on

void arch_hybrid2_top(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<128> >& out0,
                      hls::stream<ap_uint<128> >& out1, int level, int in_rows, int in_cols, int ratio_log2,
                      float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m, float fx,
                      float fy, float cx, float cy) {
  HF_ARCH_HYBRID2_INTERFACE
  hybrid2_stages<3>(in, out0, out1, level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta, e_delta_m,
                    hs_e_delta_m, fx, fy, cx, cy);
}

void arch_hybrid2_5x5_top(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<128> >& out0,
                          hls::stream<ap_uint<128> >& out1, int level, int in_rows, int in_cols, int ratio_log2,
                          float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m, float fx,
                          float fy, float cx, float cy) {
  HF_ARCH_HYBRID2_INTERFACE
  hybrid2_stages<5>(in, out0, out1, level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta, e_delta_m,
                    hs_e_delta_m, fx, fy, cx, cy);
}

void arch_hybrid4_top(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<64> >& out0, hls::stream<ap_uint<64> >& out1,
                      hls::stream<ap_uint<64> >& out2, hls::stream<ap_uint<64> >& out3, int level, int in_rows,
                      int in_cols, int ratio_log2, float units_per_metre, float gaussian_delta, float e_delta_m,
                      float hs_e_delta_m, float fx, float fy, float cx, float cy) {
  HF_ARCH_HYBRID4_INTERFACE
  hybrid4_stages<3>(in, out0, out1, out2, out3, level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta,
                    e_delta_m, hs_e_delta_m, fx, fy, cx, cy);
}

void arch_hybrid4_5x5_top(hls::stream<ap_uint<64> >& in, hls::stream<ap_uint<64> >& out0,
                          hls::stream<ap_uint<64> >& out1, hls::stream<ap_uint<64> >& out2,
                          hls::stream<ap_uint<64> >& out3, int level, int in_rows, int in_cols, int ratio_log2,
                          float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m, float fx,
                          float fy, float cx, float cy) {
  HF_ARCH_HYBRID4_INTERFACE
  hybrid4_stages<5>(in, out0, out1, out2, out3, level, in_rows, in_cols, ratio_log2, units_per_metre, gaussian_delta,
                    e_delta_m, hs_e_delta_m, fx, fy, cx, cy);
}

}  // namespace fpga
}  // namespace hf
