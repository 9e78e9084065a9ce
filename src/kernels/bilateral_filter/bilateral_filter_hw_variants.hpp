#pragma once
// The hw bilateral_filter's design variants (thesis figure 4.5), for the accuracy table: window
// size from BilateralParams::radius (1: 3x3, 2: 5x5), range weight chosen here. hw::bilateral_filter
// runs kBilateralDefaultRangeExp.
#include "hlsfusion/hw_context.hpp"
#include "hlsfusion/kernels.hpp"

namespace hf {
namespace hw {

enum class RangeExp {
  exact,  ///< exp(-u) by the HLS exp core
  pwl,    ///< the piecewise-linear fit of src/hw/bilateral_exp_pwl.hpp (the thesis's design)
};

/// What hw::bilateral_filter uses: the thesis's 5x5 with the piecewise-linear exp.
constexpr RangeExp kBilateralDefaultRangeExp = RangeExp::pwl;

const char* range_exp_name(RangeExp e);

/// hw::bilateral_filter with the given range weight. radius other than 1 or 2 (no design built):
/// InputError, as in every schedule.
void bilateral_filter_variant(HwContext& ctx, Image<float>& out, const Image<float>& in, const BilateralParams& p,
                              RangeExp e);

}  // namespace hw
}  // namespace hf
