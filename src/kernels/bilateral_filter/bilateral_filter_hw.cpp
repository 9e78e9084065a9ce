// Host driver of the hw bilateral_filter: the float depth map is already the flat buffer the top
// reads, and the output is written straight into out's storage; the driver picks the top of the
// requested window size and range weight.
#include <stdexcept>
#include <string>

#include "kernels/bilateral_filter/bilateral_filter_top.hpp"
#include "kernels/bilateral_filter/bilateral_filter_hw_variants.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/input_checks.hpp"

namespace hf::hw {

const char* range_exp_name(RangeExp e) { return e == RangeExp::exact ? "exact exp" : "piecewise-linear exp"; }

void bilateral_filter_variant(HwContext& ctx, Image<float>& out, const Image<float>& in, const BilateralParams& p,
                              RangeExp e) {
  if (p.radius != 1 && p.radius != 2)
    throw InputError("hw bilateral_filter: radius " + std::to_string(p.radius) +
                                " has no design (built: 1 for 3x3, 2 for 5x5)");
  // bf_inv_t holds 1 / (2 e_delta^2) below 16384 (hw_types.hpp).
  if (!(p.e_delta_m >= 0.006f) || !(p.gaussian_delta > 0.0f))
    throw InputError("hw bilateral_filter: the design needs e_delta_m >= 0.006 m and gaussian_delta > 0 (got " +
                                std::to_string(p.e_delta_m) + ", " + std::to_string(p.gaussian_delta) + ")");
  check_max("bilateral_filter", "width", in.width, kBilateralMaxCols);
  check_max("bilateral_filter", "height", in.height, kBilateralMaxRows);
  check_image_shape("hw bilateral_filter", "depth image", in);
  out.resize(in.width, in.height);
  if (out.empty()) return;

  auto top = bilateral_filter_top;
  if (p.radius == 2 && e == RangeExp::exact) top = bilateral_filter_5x5_exact_top;
  if (p.radius == 1) top = e == RangeExp::pwl ? bilateral_filter_3x3_pwl_top : bilateral_filter_3x3_exact_top;
  StreamHygiene h("bilateral_filter");
  top(in.data.data(), out.data.data(), in.height, in.width, p.gaussian_delta, p.e_delta_m);
  h.check();
  ctx.counters.calls[static_cast<int>(Kernel::bilateral_filter)]++;
}

void bilateral_filter(HwContext& ctx, Image<float>& out, const Image<float>& in, const BilateralParams& p) {
  bilateral_filter_variant(ctx, out, in, p, kBilateralDefaultRangeExp);
}

}  // namespace hf::hw
