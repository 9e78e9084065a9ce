// hw_cost_model(): the nine per-kernel estimates (hw_cost_model.hpp) in pipeline order.
#include "eval/hw_cost_model.hpp"

namespace hf::eval {

std::vector<HwCostEstimate> hw_cost_model(const HwCostInputs& in) {
  return {hw_cost_mm2m_sample(in), hw_cost_bilateral_filter(in), hw_cost_half_sample(in),
          hw_cost_depth2vertex(in), hw_cost_vertex2normal(in),   hw_cost_track(in),
          hw_cost_reduce(in),       hw_cost_integrate(in),       hw_cost_raycast(in)};
}

}  // namespace hf::eval
