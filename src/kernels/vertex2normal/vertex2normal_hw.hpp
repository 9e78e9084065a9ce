#pragma once
// vertex2normal as a stream (thesis 4.1.5): 128-bit point words in and out (three floats, one pad
// lane), one pixel per cycle. A 3x3 window over a two-row line buffer (clamped_stencil.hpp, which
// clamps the neighbours at the border as ref does) feeds ref's vertex2normal_pixel the cross of
// centre, left, right, up and down. Float throughout: the thesis found a fixed-point square root
// costs more than float's, so the output equals ref bit for bit.
#include <ap_int.h>
#include <hls_stream.h>

#include "hw/clamped_stencil.hpp"
#include "hw/word_pack.hpp"
#include "kernels/vertex2normal/vertex2normal_math.hpp"

namespace hf {
namespace hw {

/// The invalid-normal marker (x component) of hlsfusion/kernels.hpp's kInvalidNormal, which this
/// header cannot include (it pulls in Eigen); the driver checks the two agree.
constexpr float kHwInvalidNormal = -2.0f;

struct Vertex2NormalUnpack {
  Vec3f operator()(const ap_uint<128>& w) const { return unpack_point(w); }
};

struct Vertex2NormalPE {
  ap_uint<128> operator()(const Window<Vec3f, 3, 3>& w) const {
    return pack_point(vertex2normal_pixel<float>(w.getval(1, 1), w.getval(1, 0), w.getval(1, 2), w.getval(0, 1),
                                                 w.getval(2, 1), kHwInvalidNormal));
  }
};

template <int MAX_ROWS, int MAX_COLS>
void vertex2normal_hw(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<128> >& out, int rows, int cols) {
  clamped_stencil<3, MAX_ROWS, MAX_COLS, ap_uint<128>, Vec3f, ap_uint<128> >(in, out, rows, cols,
                                                                              Vertex2NormalUnpack(), Vertex2NormalPE());
}

}  // namespace hw
}  // namespace hf
