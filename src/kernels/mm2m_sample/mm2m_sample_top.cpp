// mm2m_sample's synthesis top: read -> mm2m_sample_hw -> write (DATAFLOW).
#include "kernels/mm2m_sample/mm2m_sample_top.hpp"

#include <hls_stream.h>

#include "hw/stream_image.hpp"
#include "kernels/mm2m_sample/mm2m_sample_hw.hpp"

namespace hf {
namespace hw {

namespace {

/// The write stage with its output size worked out inside, so the DATAFLOW region holds calls only.
void mm2m_write(hls::stream<ap_uint<128> >& s, ap_uint<128>* out, int in_rows, int in_words, int ratio_log2) {
  write_image<kMm2mMaxRows, kMm2mMaxOutWords>(s, out, in_rows >> ratio_log2, mm2m_out_words(in_words, ratio_log2));
}

}  // namespace

void mm2m_sample_top(const ap_uint<128>* in, ap_uint<128>* out, int in_rows, int in_words, int ratio_log2,
                     float units_per_metre) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=kHwDepthSensorWords
#pragma HLS INTERFACE m_axi port=out offset=slave bundle=gmem1 depth=kHwDepthMm2mOutWords
#pragma HLS INTERFACE s_axilite port=in
#pragma HLS INTERFACE s_axilite port=out
#pragma HLS INTERFACE s_axilite port=in_rows
#pragma HLS INTERFACE s_axilite port=in_words
#pragma HLS INTERFACE s_axilite port=ratio_log2
#pragma HLS INTERFACE s_axilite port=units_per_metre
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<ap_uint<128> > s_in("mm2m_in"), s_out("mm2m_out");
  read_image<kMm2mMaxRows, kMm2mMaxInWords>(in, s_in, in_rows, in_words);
  mm2m_sample_hw<kMm2mMaxRows, kMm2mMaxInWords>(s_in, s_out, in_rows, in_words, ratio_log2, units_per_metre);
  mm2m_write(s_out, out, in_rows, in_words, ratio_log2);
}

}  // namespace hw
}  // namespace hf
