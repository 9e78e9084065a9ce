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

/// K^-1 as the design holds it: 1/fx, 1/fy in kinv_t from the same float reciprocals ref
/// computes, the principal point in coord_t. Set up once per call.
struct Depth2VertexK {
  kinv_t inv_fx, inv_fy;
  coord_t cx, cy;
};
inline Depth2VertexK depth2vertex_k(float fx, float fy, float cx, float cy) {
  Depth2VertexK k;
  k.inv_fx = 1.0f / fx;
  k.inv_fy = 1.0f / fy;
  k.cx = cx;
  k.cy = cy;
  return k;
}

/// One pixel: depth2vertex_pixel in fixed point, the point back in float (what the streams carry).
inline Vec3f depth2vertex_point(const coord_t& d, int x, int y, const Depth2VertexK& k) {
  const Vec3<coord_t> v =
      depth2vertex_pixel<coord_t, ray_t, kinv_t>(d, coord_t(x), coord_t(y), k.inv_fx, k.inv_fy, k.cx, k.cy);
  return Vec3f{v.x.to_float(), v.y.to_float(), v.z.to_float()};
}

template <int MAX_ROWS, int MAX_COLS>
void depth2vertex_hw(hls::stream<float>& in, hls::stream<ap_uint<128> >& out, int rows, int cols, float fx, float fy,
                     float cx, float cy) {
  const Depth2VertexK k = depth2vertex_k(fx, fy, cx, cy);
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
      out.write(pack_point(depth2vertex_point(coord_t(in.read()), x, y, k)));
    }
  }
}

}  // namespace hw
}  // namespace hf
