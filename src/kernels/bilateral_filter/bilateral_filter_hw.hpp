#pragma once
// bilateral_filter as a stream (thesis 4.1.2): an (N-1)-row line buffer (one memory bank per row)
// and a fully partitioned N x N window (clamped_stencil.hpp), one pixel per cycle. Depth enters
// as depth_t (ap_ufixed<16,6>, ~1 mm) and the window is evaluated by ref's bilateral_pixel in
// bf_calc_t fixed point; the quotient leaves as float, the stream format the next kernels read.
// Two range weights: the exact exp(-u) (hls::exp, the costly core the thesis replaced) and the
// thesis's piecewise-linear exp fitted to real frames (bilateral_exp_pwl.hpp).
#include <hls_math.h>
#include <hls_stream.h>

#include "hw/bilateral_exp_pwl.hpp"
#include "hw/clamped_stencil.hpp"
#include "hw/hw_types.hpp"
#include "kernels/bilateral_filter/bilateral_filter_pixel.hpp"

namespace hf {
namespace hw {

/// Range weight exp(-u), u = d^2 / (2 e_delta^2), with the HLS exp core.
struct BilateralExactRange {
  bf_inv_t inv_2sr2;
  bf_calc_t operator()(const bf_calc_t& diff) const {
    const bf_u_t u = diff * diff * inv_2sr2;  // saturates at 32, where exp(-u) is 0 in bf_calc_t
    return bf_calc_t(hls::exp(-u.to_float()));
  }
};

/// Range weight by the fitted piecewise-linear exp (one multiplier, two comparators).
struct BilateralPwlRange {
  bf_inv_t inv_2sr2;
  PwlExpParams<bf_calc_t> pwl;
  bf_calc_t operator()(const bf_calc_t& diff) const {
    const bf_u_t u = diff * diff * inv_2sr2;
    return pwl_exp_neg(bf_calc_t(u), pwl);
  }
};

inline PwlExpParams<bf_calc_t> bilateral_pwl_params() {
  PwlExpParams<bf_calc_t> p;
  p.u1 = kBilateralPwlU1;
  p.y1 = kBilateralPwlY1;
  p.u2 = kBilateralPwlU2;
  p.slope1 = kBilateralPwlSlope1;
  p.slope2 = kBilateralPwlSlope2;
  return p;
}

/// The window's processing element: the depth_t window widened to bf_calc_t, then bilateral_pixel.
template <int D, class Range>
struct BilateralWindowPE {
  bf_calc_t gs[D];
  Range range;
  float operator()(const Window<depth_t, D, D>& w) const {
    bf_calc_t win[D][D];
  bf_pe_rows:
    for (int j = 0; j < D; ++j) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=D max=D
#pragma HLS UNROLL
      // clang-format on
    bf_pe_cols:
      for (int i = 0; i < D; ++i) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=D max=D
#pragma HLS UNROLL
        // clang-format on
        win[j][i] = w.getval(j, i);
      }
    }
    return bilateral_pixel<D>(win, gs, range).to_float();
  }
};

/// Float depth in, depth_t into the line buffer (rounded, saturating).
struct BilateralToDepth {
  depth_t operator()(float d) const { return depth_t(d); }
};

/// A processing element's weights, set up once per call outside the pixel loop: the spatial
/// weights gs(i) by the HLS exp core and 1 / (2 e_delta^2) in bf_inv_t. Shared with the chapter-5
/// architectures' window (src/fpga/arch).
template <int D, class Range>
void bilateral_pe_weights(BilateralWindowPE<D, Range>& pe, float gaussian_delta, float e_delta_m) {
  constexpr int r = D / 2;
  const float inv_2gd2 = 1.0f / (2.0f * gaussian_delta * gaussian_delta);
bf_spatial:
  for (int i = 0; i < D; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=D max=D
#pragma HLS UNROLL
    // clang-format on
    pe.gs[i] = hls::exp(-static_cast<float>((i - r) * (i - r)) * inv_2gd2);
  }
  pe.range.inv_2sr2 = 1.0f / (2.0f * e_delta_m * e_delta_m);
}
/// The thesis's processing element: the weights and the fitted piecewise-linear exp.
template <int D>
void bilateral_pwl_pe_setup(BilateralWindowPE<D, BilateralPwlRange>& pe, float gaussian_delta, float e_delta_m) {
  bilateral_pe_weights(pe, gaussian_delta, e_delta_m);
  pe.range.pwl = bilateral_pwl_params();
}

/// The D x D filter (D = 2 radius + 1) over a rows x cols image.
template <int D, bool PWL, int MAX_ROWS, int MAX_COLS>
void bilateral_filter_hw(hls::stream<float>& in, hls::stream<float>& out, int rows, int cols, float gaussian_delta,
                         float e_delta_m) {
  if (PWL) {
    BilateralWindowPE<D, BilateralPwlRange> pe;
    bilateral_pwl_pe_setup(pe, gaussian_delta, e_delta_m);
    clamped_stencil<D, MAX_ROWS, MAX_COLS, float, depth_t, float>(in, out, rows, cols, BilateralToDepth(), pe);
  } else {
    BilateralWindowPE<D, BilateralExactRange> pe;
    bilateral_pe_weights(pe, gaussian_delta, e_delta_m);
    clamped_stencil<D, MAX_ROWS, MAX_COLS, float, depth_t, float>(in, out, rows, cols, BilateralToDepth(), pe);
  }
}

}  // namespace hw
}  // namespace hf
