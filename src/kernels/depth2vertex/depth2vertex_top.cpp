// Synthesis top of depth2vertex: read -> depth2vertex_hw -> write (DATAFLOW).
#include "kernels/depth2vertex/depth2vertex_top.hpp"

#include <hls_stream.h>

#include "hw/stream_image.hpp"
#include "kernels/depth2vertex/depth2vertex_hw.hpp"

namespace hf {
namespace hw {

void depth2vertex_top(const float* in, ap_uint<128>* out, int rows, int cols, float fx, float fy, float cx, float cy) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=kHwDepthImage
#pragma HLS INTERFACE m_axi port=out offset=slave bundle=gmem1 depth=kHwDepthImage
#pragma HLS INTERFACE s_axilite port=in
#pragma HLS INTERFACE s_axilite port=out
#pragma HLS INTERFACE s_axilite port=rows
#pragma HLS INTERFACE s_axilite port=cols
#pragma HLS INTERFACE s_axilite port=fx
#pragma HLS INTERFACE s_axilite port=fy
#pragma HLS INTERFACE s_axilite port=cx
#pragma HLS INTERFACE s_axilite port=cy
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<float> s_in("depth2vertex_in");
  hls::stream<ap_uint<128> > s_out("depth2vertex_out");
  read_image<kDepth2VertexMaxRows, kDepth2VertexMaxCols>(in, s_in, rows, cols);
  depth2vertex_hw<kDepth2VertexMaxRows, kDepth2VertexMaxCols>(s_in, s_out, rows, cols, fx, fy, cx, cy);
  write_image<kDepth2VertexMaxRows, kDepth2VertexMaxCols>(s_out, out, rows, cols);
}

}  // namespace hw
}  // namespace hf
