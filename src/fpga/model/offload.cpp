// The offload choice (offload.hpp): both optimisations enumerate the subsets of the candidates.
#include "fpga/model/offload.hpp"

#include <map>
#include <stdexcept>

namespace hf {
namespace fpga {

namespace {

/// The subsets of `kernels` as placements (bit i: kernels[i] on the FPGA).
std::array<bool, kKernelCount> placement_of(const std::vector<OffloadKernel>& kernels, unsigned mask) {
  std::array<bool, kKernelCount> on{};
  for (size_t i = 0; i < kernels.size(); ++i) on[static_cast<int>(kernels[i].kernel)] = (mask >> i) & 1u;
  return on;
}

ResourceCount used_by(const std::vector<OffloadKernel>& kernels, unsigned mask) {
  ResourceCount r;
  for (size_t i = 0; i < kernels.size(); ++i)
    if ((mask >> i) & 1u) r += kernels[i].resources;
  return r;
}

double objective(const std::vector<OffloadKernel>& kernels, unsigned mask) {
  double t = 0;
  for (size_t i = 0; i < kernels.size(); ++i) t += ((mask >> i) & 1u) ? kernels[i].fpga_ms : kernels[i].cpu_ms;
  return t;
}

unsigned subset_count(const std::vector<OffloadKernel>& kernels) {
  if (kernels.size() > 16) throw std::invalid_argument("offload choice: at most 16 candidate kernels");
  return 1u << kernels.size();
}

}  // namespace

OffloadChoice select_by_equation(const std::vector<OffloadKernel>& kernels, const ResourceBudget& budget) {
  OffloadChoice best;
  bool found = false;
  for (unsigned m = 0; m < subset_count(kernels); ++m) {
    ++best.subsets_tried;
    const ResourceCount used = used_by(kernels, m);
    if (!fits(used, budget)) continue;
    ++best.subsets_fitting;
    const double t = objective(kernels, m);
    if (!found || t < best.objective_ms - 1e-12) {
      found = true;
      best.on_fpga = placement_of(kernels, m);
      best.objective_ms = t;
      best.used = used;
    }
  }
  return best;
}

/// The part of the frame a candidate kernel belongs to (FullOptions::with_*).
int part_of(Kernel k) {
  switch (k) {
    case Kernel::track:
    case Kernel::reduce: return 1;
    case Kernel::integrate: return 2;
    case Kernel::raycast: return 3;
    default: return 0;  // the first five
  }
}

OffloadChoice select_by_model(const std::vector<OffloadKernel>& kernels, const ResourceBudget& budget,
                              const FullOptions& work) {
  // A frame's parts run one after another (full_system.hpp), so a subset's mean frame time is the
  // sum of its parts' times under the subset's placement of each part's kernels: each part is
  // simulated once per placement of its own kernels (at most 32 + 4 + 2 + 2), not per subset.
  const unsigned n = subset_count(kernels);
  std::vector<unsigned> part_bits(4, 0);  // candidates' bits per part
  for (size_t i = 0; i < kernels.size(); ++i) part_bits[part_of(kernels[i].kernel)] |= 1u << i;
  std::vector<std::map<unsigned, double>> part_ms(4);
  auto part_time = [&](int p, unsigned mask) {
    const unsigned key = mask & part_bits[p];
    auto it = part_ms[p].find(key);
    if (it != part_ms[p].end()) return it->second;
    FullOptions o = work;
    o.base.arch = Arch::coexistence;
    o.with_front = p == 0, o.with_tracking = p == 1, o.with_integrate = p == 2, o.with_raycast = p == 3;
    o.on_fpga = FullOptions::default_placement();
    const std::array<bool, kKernelCount> on = placement_of(kernels, key);
    for (const OffloadKernel& k : kernels) o.on_fpga[static_cast<int>(k.kernel)] = on[static_cast<int>(k.kernel)];
    const double t = simulate_full(o).mean_ms;
    part_ms[p][key] = t;
    return t;
  };
  OffloadChoice best;
  bool found = false;
  for (unsigned m = 0; m < n; ++m) {
    ++best.subsets_tried;
    const ResourceCount used = used_by(kernels, m);
    if (!fits(used, budget)) continue;
    ++best.subsets_fitting;
    double t = 0;
    for (int p = 0; p < 4; ++p) t += part_time(p, m);
    if (!found || t < best.model_ms - 1e-12) {
      found = true;
      best.on_fpga = FullOptions::default_placement();
      const std::array<bool, kKernelCount> on = placement_of(kernels, m);
      for (const OffloadKernel& k : kernels) best.on_fpga[static_cast<int>(k.kernel)] = on[static_cast<int>(k.kernel)];
      best.model_ms = t;
      best.objective_ms = objective(kernels, m);
      best.used = used;
    }
  }
  return best;
}

std::string describe_placement(const std::array<bool, kKernelCount>& on_fpga) {
  std::string f, c;
  for (int k = 0; k < kKernelCount; ++k) {
    std::string& s = on_fpga[k] ? f : c;
    s += (s.empty() ? "" : ", ") + std::string(kernel_name(static_cast<Kernel>(k)));
  }
  return "FPGA: " + (f.empty() ? std::string("none") : f) + "; CPU: " + (c.empty() ? std::string("none") : c);
}

}  // namespace fpga
}  // namespace hf
