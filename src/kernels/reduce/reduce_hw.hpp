#pragma once
// reduce in HLS (thesis sec. 4.1.7): one TrackWord per cycle (II=1) into 32 fixed-point
// accumulators held in registers (the array fully partitioned: a float or BRAM accumulator
// would bound II by the adder's latency or the memory port). e and J are converted from float
// to reduce_in_t; their products are exact and added into reduce_acc_t, whose width is derived
// in hw_types.hpp so that no sum of a 640x480 frame can overflow. The same reduce_math.hpp
// functions as ref accumulate each pixel.
#include <hls_stream.h>

#include "hw/hw_types.hpp"
#include "kernels/reduce/reduce_math.hpp"

namespace hf {
namespace hw {

/// The kernel stage: n TrackWords in, then the 32 sums out in reduce_math's order.
template <int MAX_PIXELS>
void reduce_kernel(hls::stream<TrackWord>& in, hls::stream<reduce_acc_t>& out, int n) {
  reduce_acc_t s[32];
  // clang-format off
#pragma HLS ARRAY_PARTITION variable=s complete
  // clang-format on
reduce_clear:
  for (int k = 0; k < 32; ++k) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=32 max=32
#pragma HLS UNROLL
    // clang-format on
    s[k] = 0;
  }
reduce_pixels:
  for (int i = 0; i < n; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_PIXELS
#pragma HLS PIPELINE II=1
    // clang-format on
    const TrackWord w = in.read();
    if (w.result < 1) {
      reduce_count_failure(s, w.result);
    } else {
      reduce_in_t j[6];
    reduce_convert:
      for (int k = 0; k < 6; ++k) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=6 max=6
#pragma HLS UNROLL
        // clang-format on
        j[k] = reduce_in_t(w.J[k]);
      }
      reduce_products(s, reduce_in_t(w.error), j);
      s[28] += reduce_acc_t(1);
    }
  }
reduce_out:
  for (int k = 0; k < 32; ++k) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=32 max=32
#pragma HLS PIPELINE II=1
    // clang-format on
    out.write(s[k]);
  }
}

}  // namespace hw
}  // namespace hf
