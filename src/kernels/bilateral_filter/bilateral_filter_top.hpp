#pragma once
// Synthesis tops of bilateral_filter (design: src/kernels/bilateral_filter/bilateral_filter_hw.hpp):
// float depth in, float depth out, rows x cols each. bilateral_filter_top is the thesis's design
// (5x5, piecewise-linear exp); the other three are the variants of its accuracy trade-off
// (thesis figure 4.5): the 3x3 window (what fits beside the other four kernels) and the exact exp.

#include "hw/hw_limits.hpp"

namespace hf {
namespace hw {

constexpr int kBilateralMaxRows = kHwMaxRows, kBilateralMaxCols = kHwMaxCols;

void bilateral_filter_top(const float* in, float* out, int rows, int cols, float gaussian_delta, float e_delta_m);
void bilateral_filter_5x5_exact_top(const float* in, float* out, int rows, int cols, float gaussian_delta,
                                    float e_delta_m);
void bilateral_filter_3x3_pwl_top(const float* in, float* out, int rows, int cols, float gaussian_delta,
                                  float e_delta_m);
void bilateral_filter_3x3_exact_top(const float* in, float* out, int rows, int cols, float gaussian_delta,
                                    float e_delta_m);

}  // namespace hw
}  // namespace hf
