// hw_cost_model(): the nine per-kernel estimates (hw_cost_model.hpp) in pipeline order.
#include "eval/hw_cost_model.hpp"

#include <sstream>

// hf_eval is built without the C-simulation's larger maxima (CMake's HF_HW_CSIM_MAXIMA), so these
// are the synthesis target's, as Vitis sees them.
#include "hw/hw_limits.hpp"

namespace hf::eval {

HwCostEstimate make_hw_cost_estimate(const char* kernel, double cycles, int in_word_bytes, int out_word_bytes,
                                     double thesis_ms, const std::string& formula) {
  HwCostEstimate e;
  e.kernel = kernel;
  e.cycles = cycles;
  e.ms = cycles * kHwClockNs * 1e-6;
  e.in_word_bytes = in_word_bytes;
  e.out_word_bytes = out_word_bytes;
  e.thesis_ms = thesis_ms;
  e.formula = formula;
  return e;
}

bool fits_synthesis_target(const HwCostInputs& in) {
  const int w = in.ratio > 0 ? in.input_width / in.ratio : in.input_width;
  const int h = in.ratio > 0 ? in.input_height / in.ratio : in.input_height;
  return in.input_width <= hw::kHwMaxSensorCols && in.input_height <= hw::kHwMaxSensorRows && w <= hw::kHwMaxCols &&
         h <= hw::kHwMaxRows && in.volume_resolution <= hw::kHwMaxVolumeRes;
}

std::vector<HwCostEstimate> hw_cost_model(const HwCostInputs& in) {
  std::vector<HwCostEstimate> all = {hw_cost_mm2m_sample(in), hw_cost_bilateral_filter(in), hw_cost_half_sample(in),
                                     hw_cost_depth2vertex(in), hw_cost_vertex2normal(in),   hw_cost_track(in),
                                     hw_cost_reduce(in),       hw_cost_integrate(in),       hw_cost_raycast(in)};
  if (!fits_synthesis_target(in)) {
    std::ostringstream note;
    note << "; beyond the synthesis target's maxima (src/hw/hw_limits.hpp: " << hw::kHwMaxCols << "x"
         << hw::kHwMaxRows << " frames, " << hw::kHwMaxVolumeRes << "^3 volumes): a larger part";
    for (HwCostEstimate& e : all) e.formula += note.str();
  }
  return all;
}

}  // namespace hf::eval
