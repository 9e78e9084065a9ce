#pragma once
// The offload choice (thesis eq. 5.1, issue 10): which kernels to put on the part. Two answers:
// the thesis's, exact over every subset (at most 2^9), with kernels timed in isolation, PS-PL
// communication free and resources additive; and the subset that the timed SoC model finds
// fastest among those that fit, each subset's frame simulated as it would run (concurrency,
// ports, DRAM, every PS-PL round trip of the ICP loop).
#include <array>
#include <string>
#include <vector>

#include "fpga/model/full_system.hpp"
#include "fpga/model/resources.hpp"

namespace hf {
namespace fpga {

/// One candidate kernel of eq. 5.1.
struct OffloadKernel {
  Kernel kernel;
  double cpu_ms = 0;   ///< t_i,CPU: per frame on the PS
  double fpga_ms = 0;  ///< t_i,FPGA: per frame in isolation (the hw cost model at the part's clock)
  ResourceCount resources;
};

struct OffloadChoice {
  std::array<bool, kKernelCount> on_fpga{};
  double objective_ms = 0;  ///< eq. 5.1's sum for this subset (the kernels' times alone)
  double model_ms = 0;      ///< the SoC model's frame time of this subset (0: not simulated)
  ResourceCount used;
  int subsets_tried = 0, subsets_fitting = 0;
};

/// Eq. 5.1 exactly: the subset with the least sum_i s_i t_FPGA + (1 - s_i) t_CPU whose summed
/// resources stay within the budget, over every subset of `kernels`.
OffloadChoice select_by_equation(const std::vector<OffloadKernel>& kernels, const ResourceBudget& budget);

/// Every subset within the budget timed by the SoC model on `work` (the first five as
/// per-kernel accelerators, so that resources stay the same sum as in eq. 5.1: only the timing
/// differs); the fastest, with model_ms its mean frame time over `work.frames`.
OffloadChoice select_by_model(const std::vector<OffloadKernel>& kernels, const ResourceBudget& budget,
                              const FullOptions& work);

/// "FPGA: bilateral_filter, track, ...; CPU: ..." for a report.
std::string describe_placement(const std::array<bool, kKernelCount>& on_fpga);

}  // namespace fpga
}  // namespace hf
