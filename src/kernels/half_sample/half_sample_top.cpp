// Synthesis top of half_sample: read -> half_sample_hw -> write (DATAFLOW).
#include "kernels/half_sample/half_sample_top.hpp"

#include <hls_stream.h>

#include "hw/stream_image.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"

namespace hf {
namespace hw {

namespace {

/// The write stage with its output size worked out inside, so the DATAFLOW region holds calls only.
void half_sample_write(hls::stream<ap_uint<64> >& s, ap_uint<64>* out, int in_rows, int in_words) {
  write_image<kHalfSampleMaxRows / 2, kHalfSampleMaxWords>(s, out, in_rows / 2, in_words);
}

}  // namespace

void half_sample_top(const ap_uint<128>* in, ap_uint<64>* out, int in_rows, int in_words, float e_delta_m) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=kHwDepthHalfSampleIn
#pragma HLS INTERFACE m_axi port=out offset=slave bundle=gmem1 depth=kHwDepthHalfSampleOut
#pragma HLS INTERFACE s_axilite port=in
#pragma HLS INTERFACE s_axilite port=out
#pragma HLS INTERFACE s_axilite port=in_rows
#pragma HLS INTERFACE s_axilite port=in_words
#pragma HLS INTERFACE s_axilite port=e_delta_m
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<ap_uint<128> > s_in("half_sample_in");
  hls::stream<ap_uint<64> > s_out("half_sample_out");
  read_image<kHalfSampleMaxRows, kHalfSampleMaxWords>(in, s_in, in_rows, in_words);
  half_sample_hw<kHalfSampleMaxRows, kHalfSampleMaxWords>(s_in, s_out, in_rows, in_words, e_delta_m);
  half_sample_write(s_out, out, in_rows, in_words);
}

}  // namespace hw
}  // namespace hf
