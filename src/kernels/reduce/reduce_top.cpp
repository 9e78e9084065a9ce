// Synthesis top of reduce: read the track results, accumulate, write the 32 sums (DATAFLOW).
#include "kernels/reduce/reduce_top.hpp"

#include "hw/stream_image.hpp"

namespace hf {
namespace hw {

void reduce_top(const TrackWord* in, reduce_acc_t* sums, int n) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=kHwDepthImage
#pragma HLS INTERFACE m_axi port=sums offset=slave bundle=gmem1 depth=kHwDepthSums
#pragma HLS INTERFACE s_axilite port=n
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<TrackWord> pixels;
  hls::stream<reduce_acc_t> result;
  read_image<1, kReduceMaxPixels>(in, pixels, 1, n);
  reduce_kernel<kReduceMaxPixels>(pixels, result, n);
  write_image<1, 32>(result, sums, 1, 32);
}

}  // namespace hw
}  // namespace hf
