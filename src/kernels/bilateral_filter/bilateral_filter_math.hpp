#pragma once
// Edge-preserving bilateral filter of a depth map (Tomasi & Manduchi 1998; SLAMBench
// bilateralFilterKernel, SPEC bilateral_filter).
#include <cmath>

namespace hf {

/// Spatial weight of offset i from the centre: gs(i) = exp(-i^2 / (2 delta^2)).
inline float bilateral_spatial_weight(int offset, float gaussian_delta) {
  return std::exp(-static_cast<float>(offset * offset) / (2.0f * gaussian_delta * gaussian_delta));
}

/// Range weight of a depth difference d: exp(-d^2 / (2 e_delta^2)). inv_2sr2 = 1 / (2 e_delta^2).
template <class T>
struct ExactRangeWeight {
  T inv_2sr2;
  T operator()(T diff) const { return static_cast<T>(std::exp(-static_cast<float>(diff * diff * inv_2sr2))); }
};

/// out = sum_ij w_ij I_ij / sum_ij w_ij, w_ij = gs(i) gs(j) range(I_ij - I_c), over window pixels
/// I_ij > 0; a zero centre gives 0 (no data stays no data). D = 2 * radius + 1.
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

}  // namespace hf
