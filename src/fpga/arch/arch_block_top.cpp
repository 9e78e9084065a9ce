// The block-level architecture's HLS IP cores: each kernel's stream design between AXI-Stream
// ports, and the row-aware width converters.
#include "fpga/arch/arch_block_top.hpp"

#include "hw/word_pack.hpp"
#include "kernels/bilateral_filter/bilateral_filter_hw.hpp"
#include "kernels/depth2vertex/depth2vertex_hw.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"
#include "kernels/mm2m_sample/mm2m_sample_hw.hpp"
#include "kernels/vertex2normal/vertex2normal_hw.hpp"

namespace hf {
namespace fpga {

namespace {

/// W-bit words of LANES floats in, the first `cols` of each row of `words` words out.
template <int LANES, int W, int MAX_ROWS, int MAX_WORDS>
void dwc_unpack(hls::stream<ap_uint<W> >& in, hls::stream<float>& out, int rows, int words, int cols) {
unpack_rows:
  for (int y = 0; y < rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS
    // clang-format on
    ap_uint<W> word = 0;
  unpack_lanes:
    for (int t = 0; t < words * LANES; ++t) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_WORDS*LANES
#pragma HLS PIPELINE II=1
      // clang-format on
      if (t % LANES == 0) word = in.read();
      if (t < cols) out.write(hw::get_float_lane(word, t % LANES));
    }
  }
}

}  // namespace

void mm2m_sample_ip(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<128> >& out, int in_rows, int in_words,
                    int ratio_log2, float units_per_metre) {
  // clang-format off
#pragma HLS INTERFACE axis port=in
#pragma HLS INTERFACE axis port=out
#pragma HLS INTERFACE s_axilite port=in_rows
#pragma HLS INTERFACE s_axilite port=in_words
#pragma HLS INTERFACE s_axilite port=ratio_log2
#pragma HLS INTERFACE s_axilite port=units_per_metre
#pragma HLS INTERFACE s_axilite port=return
  // clang-format on
  hw::mm2m_sample_hw<kBlockMaxRows, kBlockMaxWords8>(in, out, in_rows, in_words, ratio_log2, units_per_metre);
}

// clang-format off
#define HF_BLOCK_BILATERAL_INTERFACE                   \
  _Pragma("HLS INTERFACE axis port=in")                \
  _Pragma("HLS INTERFACE axis port=out")               \
  _Pragma("HLS INTERFACE s_axilite port=rows")         \
  _Pragma("HLS INTERFACE s_axilite port=cols")         \
  _Pragma("HLS INTERFACE s_axilite port=gaussian_delta") \
  _Pragma("HLS INTERFACE s_axilite port=e_delta_m")    \
  _Pragma("HLS INTERFACE s_axilite port=return")
// clang-format on

void bilateral_filter_3x3_ip(hls::stream<float>& in, hls::stream<float>& out, int rows, int cols, float gaussian_delta,
                             float e_delta_m) {
  HF_BLOCK_BILATERAL_INTERFACE
  hw::bilateral_filter_hw<3, true, kBlockMaxRows, kBlockMaxCols>(in, out, rows, cols, gaussian_delta, e_delta_m);
}

void bilateral_filter_5x5_ip(hls::stream<float>& in, hls::stream<float>& out, int rows, int cols, float gaussian_delta,
                             float e_delta_m) {
  HF_BLOCK_BILATERAL_INTERFACE
  hw::bilateral_filter_hw<5, true, kBlockMaxRows, kBlockMaxCols>(in, out, rows, cols, gaussian_delta, e_delta_m);
}

void half_sample_ip(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<64> >& out, int in_rows, int in_words,
                    float e_delta_m) {
  // clang-format off
#pragma HLS INTERFACE axis port=in
#pragma HLS INTERFACE axis port=out
#pragma HLS INTERFACE s_axilite port=in_rows
#pragma HLS INTERFACE s_axilite port=in_words
#pragma HLS INTERFACE s_axilite port=e_delta_m
#pragma HLS INTERFACE s_axilite port=return
  // clang-format on
  hw::half_sample_hw<kBlockMaxRows, kBlockMaxWords4>(in, out, in_rows, in_words, e_delta_m);
}

void depth2vertex_ip(hls::stream<float>& in, hls::stream<ap_uint<128> >& out, int rows, int cols, float fx, float fy,
                     float cx, float cy) {
  // clang-format off
#pragma HLS INTERFACE axis port=in
#pragma HLS INTERFACE axis port=out
#pragma HLS INTERFACE s_axilite port=rows
#pragma HLS INTERFACE s_axilite port=cols
#pragma HLS INTERFACE s_axilite port=fx
#pragma HLS INTERFACE s_axilite port=fy
#pragma HLS INTERFACE s_axilite port=cx
#pragma HLS INTERFACE s_axilite port=cy
#pragma HLS INTERFACE s_axilite port=return
  // clang-format on
  hw::depth2vertex_hw<kBlockMaxRows, kBlockMaxCols>(in, out, rows, cols, fx, fy, cx, cy);
}

void vertex2normal_ip(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<128> >& out, int rows, int cols) {
  // clang-format off
#pragma HLS INTERFACE axis port=in
#pragma HLS INTERFACE axis port=out
#pragma HLS INTERFACE s_axilite port=rows
#pragma HLS INTERFACE s_axilite port=cols
#pragma HLS INTERFACE s_axilite port=return
  // clang-format on
  hw::vertex2normal_hw<kBlockMaxRows, kBlockMaxCols>(in, out, rows, cols);
}

void dwc_unpack4_ip(hls::stream<ap_uint<128> >& in, hls::stream<float>& out, int rows, int words, int cols) {
  // clang-format off
#pragma HLS INTERFACE axis port=in
#pragma HLS INTERFACE axis port=out
#pragma HLS INTERFACE s_axilite port=rows
#pragma HLS INTERFACE s_axilite port=words
#pragma HLS INTERFACE s_axilite port=cols
#pragma HLS INTERFACE s_axilite port=return
  // clang-format on
  dwc_unpack<4, 128, kBlockMaxRows, kBlockMaxWords4>(in, out, rows, words, cols);
}

void dwc_unpack2_ip(hls::stream<ap_uint<64> >& in, hls::stream<float>& out, int rows, int words, int cols) {
  // clang-format off
#pragma HLS INTERFACE axis port=in
#pragma HLS INTERFACE axis port=out
#pragma HLS INTERFACE s_axilite port=rows
#pragma HLS INTERFACE s_axilite port=words
#pragma HLS INTERFACE s_axilite port=cols
#pragma HLS INTERFACE s_axilite port=return
  // clang-format on
  dwc_unpack<2, 64, kBlockMaxRows, kBlockMaxWords4>(in, out, rows, words, cols);
}

void dwc_pack4_ip(hls::stream<float>& in, hls::stream<ap_uint<128> >& out, int rows, int cols) {
  // clang-format off
#pragma HLS INTERFACE axis port=in
#pragma HLS INTERFACE axis port=out
#pragma HLS INTERFACE s_axilite port=rows
#pragma HLS INTERFACE s_axilite port=cols
#pragma HLS INTERFACE s_axilite port=return
  // clang-format on
  const int words = (cols + 3) / 4;
pack_rows:
  for (int y = 0; y < rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=kBlockMaxRows
    // clang-format on
    ap_uint<128> word = 0;
  pack_lanes:
    for (int t = 0; t < words * 4; ++t) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=kBlockMaxCols
#pragma HLS PIPELINE II=1
      // clang-format on
      hw::set_float_lane(word, t % 4, t < cols ? in.read() : 0.0f);
      if (t % 4 == 3) out.write(word);
    }
  }
}

}  // namespace fpga
}  // namespace hf
