#pragma once
// The bilateral filter's per-window equations without the standard library, so the hw
// schedule's include closure stays synthesizable (bilateral_filter_math.hpp includes this and
// adds the float-only helpers ref and fast use: the spatial and range weights by std::exp).

namespace hf {

/// out = sum_ij w_ij I_ij / sum_ij w_ij, w_ij = gs(i) gs(j) range(I_ij - I_c), over window pixels
/// I_ij > 0; a zero centre gives 0 (no data stays no data). D = 2 * radius + 1.
/// (Tomasi & Manduchi 1998; SLAMBench bilateralFilterKernel, SPEC bilateral_filter.)
template <int D, class T, class RangeWeight>
inline T bilateral_pixel(const T (&win)[D][D], const T (&gs)[D], const RangeWeight& range_weight) {
  const T centre = win[D / 2][D / 2];
  if (centre == T(0)) return T(0);
  T sum_w = 0, sum_wd = 0;
  for (int j = 0; j < D; ++j) {
    for (int i = 0; i < D; ++i) {
      const T pix = win[j][i];
      if (pix > T(0)) {
        const T w = gs[i] * gs[j] * range_weight(pix - centre);
        sum_w += w;
        sum_wd += w * pix;
      }
    }
  }
  return sum_wd / sum_w;  // sum_w >= gs(0)^2 > 0: the centre itself always counts
}

/// Breakpoints of a piecewise-linear stand-in for exp(-u) (thesis section 4.1.2, figure 4.4):
/// the line from (0, 1) to (u1, y1), then the line from (u1, y1) to (u2, 0), and 0 beyond u2.
/// Three parameters (u1, y1, u2), fitted to real frames by tools/fit_bilateral_exp.cpp.
template <class T>
struct PwlExpParams {
  T u1, y1, u2;
  T slope1;  ///< (1 - y1) / u1: the first segment falls by this per unit of u
  T slope2;  ///< y1 / (u2 - u1): the second segment falls by this per unit of u
};

/// The piecewise-linear exp(-u) for u >= 0: 1 - slope1 u below u1, slope2 (u2 - u) up to u2,
/// else 0. Slopes rather than divisions so hardware needs one multiplier and two comparators.
template <class T>
inline T pwl_exp_neg(T u, const PwlExpParams<T>& p) {
  if (u < p.u1) return T(1) - p.slope1 * u;
  if (u < p.u2) return p.slope2 * (p.u2 - u);
  return T(0);
}

}  // namespace hf
