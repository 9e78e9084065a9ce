// hw_cost_model(): the nine per-kernel estimates (hw_cost_model.hpp) in pipeline order.
#include "eval/hw_cost_model.hpp"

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

std::vector<HwCostEstimate> hw_cost_model(const HwCostInputs& in) {
  return {hw_cost_mm2m_sample(in), hw_cost_bilateral_filter(in), hw_cost_half_sample(in),
          hw_cost_depth2vertex(in), hw_cost_vertex2normal(in),   hw_cost_track(in),
          hw_cost_reduce(in),       hw_cost_integrate(in),       hw_cost_raycast(in)};
}

}  // namespace hf::eval
