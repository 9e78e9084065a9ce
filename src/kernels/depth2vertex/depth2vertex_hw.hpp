#pragma once
// depth2vertex as a stream (thesis 4.1.4): one float depth in and one point out per cycle, the
// point's three coordinates as floats in a 128-bit word (96 bits padded: AXI moves powers of two).
// The arithmetic is ref's depth2vertex_pixel in fixed point: depth, pixel coordinates, principal
// point and vertex in coord_t (the thesis's ap_fixed<32,16>), K^-1's 1/fx, 1/fy in kinv_t and
// the ray (x - cx) / fx in ray_t. d = 0 gives the point (0, 0, 0) exactly.
#include <ap_int.h>
#include <hls_stream.h>

#include "hw/hw_types.hpp"
#include "hw/word_pack.hpp"
#include "kernels/depth2vertex/depth2vertex_math.hpp"

namespace hf {
namespace hw {

template <int MAX_ROWS, int MAX_COLS>
void depth2vertex_hw(hls::stream<float>& in, hls::stream<ap_uint<128> >& out, int rows, int cols, float fx, float fy,
                     float cx, float cy) {
  // K^-1 once per call, from the same float reciprocals ref computes.
  const kinv_t inv_fx = 1.0f / fx;
  const kinv_t inv_fy = 1.0f / fy;
  const coord_t ccx = cx;
  const coord_t ccy = cy;
d2v_rows:
  for (int y = 0; y < rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS
    // clang-format on
  d2v_cols:
    for (int x = 0; x < cols; ++x) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_COLS
#pragma HLS PIPELINE II=1
      // clang-format on
      const coord_t d = in.read();
      const Vec3<coord_t> v = depth2vertex_pixel<coord_t, ray_t, kinv_t>(d, coord_t(x), coord_t(y), inv_fx, inv_fy,
                                                                         ccx, ccy);
      out.write(pack_point(Vec3f{v.x.to_float(), v.y.to_float(), v.z.to_float()}));
    }
  }
}

}  // namespace hw
}  // namespace hf
