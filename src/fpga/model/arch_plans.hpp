#pragma once
// The architectures as the PS sees them (private to src/fpga/model): per frame, a list of
// accelerator calls in the order the PS issues them (figures 5.6 and 5.13), each call a small
// graph of timed blocks (DMAs, kernels, broadcasts, width converters) joined by FIFOs. The
// kernels' timing comes from their hw designs (design_timing.hpp); the part only says how many
// ports there are and how wide.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fpga/model/part.hpp"
#include "fpga/model/soc_model.hpp"
#include "fpga/model/soc_sim.hpp"

namespace hf {
namespace fpga {

/// Depth of the AXI-Stream FIFOs and HLS streams between a design's blocks and stages.
constexpr int64_t kFifoElements = 256;

/// A call's task name, e.g. "depth2vertex L1".
inline std::string level_task(const char* kernel, int level) { return std::string(kernel) + " L" + std::to_string(level); }

struct DmaPlan {
  std::string unit;  ///< Gantt row, e.g. "DMA2 write"
  bool write = false;
  int port = 0;
  int64_t bytes = 0;
  int elem_bits = 32;  ///< the DMA's stream width: one element per cycle on the stream side
  int fifo = 0;        ///< index into CallPlan::fifo_capacity
  int burst_bytes = 0;  ///< burst size (0: the part's burst_bytes); a multiple of it simulates several as one
  bool scattered = false;  ///< a read of non-consecutive pieces (each burst opens a DRAM row)
};

struct BlockPlan {
  std::string unit;  ///< Gantt row, e.g. "depth2vertex" or "stage 2 (window)"
  sim::KernelSpec spec;
  int in_fifo = -1;  ///< -1: none
  std::vector<int> out_fifos;
  bool kernel = true;  ///< a kernel (or stage) of the design, not stream infrastructure (switch, broadcast, converter)
};

struct CallPlan {
  std::string unit;  ///< the accelerator it occupies (calls on one unit run one at a time, in order)
  std::string task;  ///< "depth2vertex L1"
  int level = 0;
  std::vector<int> deps;  ///< calls of the same frame that must have finished
  std::vector<int64_t> fifo_capacity;
  std::vector<DmaPlan> dmas;
  std::vector<BlockPlan> blocks;
  /// >= 0: not an accelerator call but the PS's own work for this long (update_pose, or a kernel
  /// left on the CPU); it holds the PS and has no blocks. -1: an accelerator call, which costs the
  /// PS the part's call_overhead_us to start.
  double ps_ns = -1;
};

struct ArchPlan {
  std::vector<CallPlan> calls;  ///< one frame, in issue order
  /// Coexistence: frames overlap, each accelerator working on a different frame (figure 5.6b).
  /// The chained architectures run the frame as one indivisible sequence of level calls.
  bool frame_pipelined = false;
};

/// The frame's calls of architecture o.arch on `part` (sizes from o). Unsupported sizes or
/// options: std::invalid_argument naming the option.
ArchPlan plan_architecture(const ModelOptions& o, const Part& part);

/// One frame of `plan` on an idle SoC (soc_model.cpp): what the full-system model runs per frame,
/// each frame with its own plan (its work depends on the data).
struct PlanRun {
  std::vector<double> start_ns, end_ns;  ///< per call
  std::vector<double> ddr_busy_ns;       ///< DRAM busy time inside each call's interval
  std::vector<sim::Activity> activities;
  double frame_ns = 0;                   ///< first call's start to last call's end
  double ddr_busy_total_ns = 0, ddr_bytes = 0, ps_busy_ns = 0;
};
PlanRun run_plan_once(const ArchPlan& plan, const Part& part, double clock_mhz);

/// What bounds one call when nothing else runs: the largest of each block's own cycles and each
/// port direction's beats, as ("compute: depth2vertex" or "port 2 write", ns).
std::pair<std::string, double> call_bound(const CallPlan& c, const Part& part, double cycle_ns);

}  // namespace fpga
}  // namespace hf
