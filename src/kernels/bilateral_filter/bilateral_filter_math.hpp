#pragma once
// Edge-preserving bilateral filter of a depth map (Tomasi & Manduchi 1998; SLAMBench
// bilateralFilterKernel, SPEC bilateral_filter).
#include <cmath>

#include "kernels/bilateral_filter/bilateral_filter_pixel.hpp"

namespace hf {

/// Spatial weight of offset i from the centre: gs(i) = exp(-i^2 / (2 delta^2)).
inline float bilateral_spatial_weight(int offset, float gaussian_delta) {
  return std::exp(-static_cast<float>(offset * offset) / (2.0f * gaussian_delta * gaussian_delta));
}

/// Range weight of a depth difference d: exp(-d^2 / (2 e_delta^2)). inv_2sr2 = 1 / (2 e_delta^2).
template <class T>
struct ExactRangeWeight {
  T inv_2sr2;
  /// u = d^2 / (2 e_delta^2), the exponent's argument (fast takes exp(-u) of many at once).
  T argument(T diff) const { return diff * diff * inv_2sr2; }
  T operator()(T diff) const { return static_cast<T>(std::exp(-static_cast<float>(argument(diff)))); }
};

/// Stand-in depth for a no-data neighbour (I_n <= 0, or NaN) where a schedule vectorises across
/// pixels instead of skipping it (fast's interior runs): so far from any centre that
/// its range weight is exactly 0 (exp underflows for any e_delta below 1e16 m), so it adds exactly
/// 0 to both sums, as skipping it does.
constexpr float kBilateralNoData = 1e18f;

/// bilateral_pixel's result from its sums: sum_wd / sum_w, and 0 for a zero centre.
template <class T>
inline T bilateral_normalise(T centre, T sum_w, T sum_wd) {
  return centre == T(0) ? T(0) : sum_wd / sum_w;
}

}  // namespace hf
