#pragma once
// Edge-preserving bilateral filter of a depth map (Tomasi & Manduchi 1998; SLAMBench
// bilateralFilterKernel, SPEC bilateral_filter).
#include <array>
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
  T operator()(T diff) const { return static_cast<T>(std::exp(-static_cast<float>(diff * diff * inv_2sr2))); }
};

/// Nodes of LutRangeWeight's table: exp(-k / kNodesPerUnit) for k = 0 .. kNodes - 2, and 0 at the
/// last node (u = 16), the cut-off. Built once (thread-safe static), shared by every caller.
inline const float* bilateral_range_table();

/// Range weight exp(-u), u = d^2 / (2 e_delta^2), from a table instead of an exp per neighbour
/// (SPEC bilateral_filter's range term, tabulated). The table holds exp(-k h), h = 1/64, for
/// u in [0, 16); it is read at the nearest node k = round(u / h) and corrected for the rest,
/// delta = u - k h in [-h/2, h/2], by the Taylor term exp(-delta) ~ 1 - delta + delta^2 / 2.
/// Error against exp(-u) (both in float): Taylor <= (h/2)^3 / 6 = 8e-8 relative, node rounding
/// and arithmetic a few 6e-8 relative; beyond the cut-off (u >= 16 - h/2, |d| >= 5.65 e_delta) the
/// weight is 0 where exp(-u) < 1.2e-7. So |weight - exp(-u)| <= 3e-7 (1.8e-7 measured over a
/// dense sweep, tests/kernels/preprocess_fast_test.cpp). u is computed as in ExactRangeWeight
/// (d * d * inv_2sr2, then an exact power-of-two scale), so both see the same u.
/// Float only. Branch-free, so loops over pixels vectorise; NaN and huge d land on the zero node.
struct LutRangeWeight {
  static constexpr int kNodesPerUnit = 64;              ///< 1 / h
  static constexpr int kNodes = 16 * kNodesPerUnit + 1;  ///< u in [0, 16], last node 0
  const float* table = bilateral_range_table();
  float scale;             ///< inv_2sr2 * kNodesPerUnit: d^2 to table units
  /// The clamp bound, a member rather than a literal: with a constant bound GCC splits the
  /// clamp into a branch and the pixel loop no longer vectorises.
  float last = static_cast<float>(kNodes - 1);

  explicit LutRangeWeight(float inv_2sr2) : scale(inv_2sr2 * static_cast<float>(kNodesPerUnit)) {}
  float operator()(float diff) const {
    float s = diff * diff * scale;
    s = s < last ? s : last;  // also takes NaN to the zero node
    const int k = static_cast<int>(s + 0.5f);  // s >= 0: nearest node
    const float delta = (s - static_cast<float>(k)) * (1.0f / kNodesPerUnit);
    return table[k] * (1.0f + delta * (-1.0f + 0.5f * delta));
  }
};

inline const float* bilateral_range_table() {
  static const std::array<float, LutRangeWeight::kNodes> table = [] {
    std::array<float, LutRangeWeight::kNodes> t{};
    for (int k = 0; k + 1 < LutRangeWeight::kNodes; ++k)
      t[k] = static_cast<float>(std::exp(-static_cast<double>(k) / LutRangeWeight::kNodesPerUnit));
    t[LutRangeWeight::kNodes - 1] = 0.0f;
    return t;
  }();
  return table.data();
}

/// Stand-in depth for a no-data neighbour in bilateral_accumulate: so far from any centre that
/// its range weight is exactly 0 (exp underflows for any e_delta below 1e16 m; LutRangeWeight
/// clamps it to its zero node), so it adds exactly 0 to both sums, as skipping it does.
constexpr float kBilateralNoData = 1e18f;

/// One window term of bilateral_pixel in branch-free form, for schedules that vectorise across
/// pixels: w = g_ij range(I_n - I_c), sum_w += w, sum_wd += w I_n, with a neighbour I_n <= 0 (or
/// NaN) replaced by kBilateralNoData. Adds the same floats in the same order as bilateral_pixel
/// when terms are accumulated in its (j, i) order with g_ij = gs[i] * gs[j].
template <class RangeWeight>
inline void bilateral_accumulate(float pix, float centre, float g_ij, const RangeWeight& range_weight, float& sum_w,
                                 float& sum_wd) {
  const float p = pix > 0.0f ? pix : kBilateralNoData;
  const float w = g_ij * range_weight(p - centre);
  sum_w += w;
  sum_wd += w * p;
}

/// bilateral_pixel's result from its sums: sum_wd / sum_w, and 0 for a zero centre.
template <class T>
inline T bilateral_normalise(T centre, T sum_w, T sum_wd) {
  return centre == T(0) ? T(0) : sum_wd / sum_w;
}

}  // namespace hf
