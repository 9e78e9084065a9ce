// Synthesis top of vertex2normal: read -> vertex2normal_hw -> write (DATAFLOW).
#include "kernels/vertex2normal/vertex2normal_top.hpp"

#include <hls_stream.h>

#include "hw/stream_image.hpp"
#include "kernels/vertex2normal/vertex2normal_hw.hpp"

namespace hf {
namespace hw {

void vertex2normal_top(const ap_uint<128>* in, ap_uint<128>* out, int rows, int cols) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=kHwDepthImage
#pragma HLS INTERFACE m_axi port=out offset=slave bundle=gmem1 depth=kHwDepthImage
#pragma HLS INTERFACE s_axilite port=in
#pragma HLS INTERFACE s_axilite port=out
#pragma HLS INTERFACE s_axilite port=rows
#pragma HLS INTERFACE s_axilite port=cols
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<ap_uint<128> > s_in("vertex2normal_in"), s_out("vertex2normal_out");
  read_image<kVertex2NormalMaxRows, kVertex2NormalMaxCols>(in, s_in, rows, cols);
  vertex2normal_hw<kVertex2NormalMaxRows, kVertex2NormalMaxCols>(s_in, s_out, rows, cols);
  write_image<kVertex2NormalMaxRows, kVertex2NormalMaxCols>(s_out, out, rows, cols);
}

}  // namespace hw
}  // namespace hf
