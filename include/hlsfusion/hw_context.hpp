#pragma once
// The hw schedule's state, owned by its caller: the counts of what the C-simulated designs did
// and the host drivers' AXI buffers (kept across calls so that repeated sizes allocate nothing).
// A Pipeline holds one (Pipeline::hw_context()), an SoC model or a test holds its own; two
// contexts never share counts or buffers, so two pipelines or threads can run the hw schedule at
// once, each reading the counts of its own run. One context serves one call at a time.
//
// Through the dispatch (kernels.hpp) a context is passed as the last argument; without one, a
// Schedule::hw call uses the calling thread's own context (hw::thread_context()).
#include <cstdint>
#include <memory>

#include "hlsfusion/kernels.hpp"

namespace hf {
namespace hw {

/// What the C-simulated designs did, summed over calls since reset: data-dependent figures the
/// cost model (src/eval/hw_cost_model.*) and the reports need. Each driver adds its call's totals
/// once, after the top returns.
struct HwCounters {
  uint64_t track_lookups = 0;            ///< model-map reads track attempted (projected inside the image)
  uint64_t track_scratchpad_misses = 0;  ///< of those, rows outside the +-dy scratchpad (-> invalid)
  uint64_t integrate_voxels = 0;         ///< voxels visited inside the frustum bounding boxes
  uint64_t raycast_steps = 0;            ///< ray-march iterations (one voxel sample each)
  uint64_t raycast_brick_fetches = 0;    ///< brick scratchpad refills from DRAM
  uint64_t calls[kKernelCount] = {};     ///< hw calls per Kernel
};

/// The drivers' buffers; defined with the drivers (src/kernels/hw_scratch.hpp), opaque here.
struct HwScratch;

class HwContext {
 public:
  HwContext();
  ~HwContext();
  HwContext(HwContext&&) noexcept;
  HwContext& operator=(HwContext&&) noexcept;
  HwContext(const HwContext&) = delete;
  HwContext& operator=(const HwContext&) = delete;

  HwCounters counters;
  void reset_counters() { counters = HwCounters{}; }

  /// The drivers' buffers (allocated on first use of the context).
  HwScratch& scratch();
  /// The buffers if allocated yet, else nullptr (tests check that two contexts never share them).
  const HwScratch* scratch_if_any() const { return scratch_.get(); }

 private:
  std::unique_ptr<HwScratch> scratch_;
};

/// The calling thread's own context: what a Schedule::hw dispatch call without a context uses.
HwContext& thread_context();

}  // namespace hw
}  // namespace hf
