// Synthesis tops of bilateral_filter: read -> bilateral_filter_hw -> write (DATAFLOW), one per
// window size and range weight.
#include "kernels/bilateral_filter/bilateral_filter_top.hpp"

#include <hls_stream.h>

#include "hw/stream_image.hpp"
#include "kernels/bilateral_filter/bilateral_filter_hw.hpp"

namespace hf {
namespace hw {

namespace {

/// The three stages; inlined into each top, whose DATAFLOW region they become.
template <int D, bool PWL>
void bilateral_stages(const float* in, float* out, int rows, int cols, float gaussian_delta, float e_delta_m) {
  // clang-format off
#pragma HLS INLINE
  // clang-format on
  hls::stream<float> s_in("bilateral_in"), s_out("bilateral_out");
  read_image<kBilateralMaxRows, kBilateralMaxCols>(in, s_in, rows, cols);
  bilateral_filter_hw<D, PWL, kBilateralMaxRows, kBilateralMaxCols>(s_in, s_out, rows, cols, gaussian_delta, e_delta_m);
  write_image<kBilateralMaxRows, kBilateralMaxCols>(s_out, out, rows, cols);
}

}  // namespace

// The four tops share one interface: AXI masters for the images, AXI-lite for the scalars.
// clang-format off
#define HF_BILATERAL_TOP_INTERFACE                                                 \
  _Pragma("HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=kHwDepthImage")  \
  _Pragma("HLS INTERFACE m_axi port=out offset=slave bundle=gmem1 depth=kHwDepthImage") \
  _Pragma("HLS INTERFACE s_axilite port=in")                                     \
  _Pragma("HLS INTERFACE s_axilite port=out")                                    \
  _Pragma("HLS INTERFACE s_axilite port=rows")                                   \
  _Pragma("HLS INTERFACE s_axilite port=cols")                                   \
  _Pragma("HLS INTERFACE s_axilite port=gaussian_delta")                         \
  _Pragma("HLS INTERFACE s_axilite port=e_delta_m")                              \
  _Pragma("HLS INTERFACE s_axilite port=return")                                 \
  _Pragma("HLS DATAFLOW")
// clang-format on

void bilateral_filter_top(const float* in, float* out, int rows, int cols, float gaussian_delta, float e_delta_m) {
  HF_BILATERAL_TOP_INTERFACE
  bilateral_stages<5, true>(in, out, rows, cols, gaussian_delta, e_delta_m);
}

void bilateral_filter_5x5_exact_top(const float* in, float* out, int rows, int cols, float gaussian_delta,
                                    float e_delta_m) {
  HF_BILATERAL_TOP_INTERFACE
  bilateral_stages<5, false>(in, out, rows, cols, gaussian_delta, e_delta_m);
}

void bilateral_filter_3x3_pwl_top(const float* in, float* out, int rows, int cols, float gaussian_delta,
                                  float e_delta_m) {
  HF_BILATERAL_TOP_INTERFACE
  bilateral_stages<3, true>(in, out, rows, cols, gaussian_delta, e_delta_m);
}

void bilateral_filter_3x3_exact_top(const float* in, float* out, int rows, int cols, float gaussian_delta,
                                    float e_delta_m) {
  HF_BILATERAL_TOP_INTERFACE
  bilateral_stages<3, false>(in, out, rows, cols, gaussian_delta, e_delta_m);
}

}  // namespace hw
}  // namespace hf
