#pragma once
// The timed SoC model's public face: simulate an architecture of the first five kernels (thesis
// chapter 5) on a part, frames back to back, and report initiation interval, iteration latency,
// frame rate, utilisations and the bottleneck. No SystemC type appears here.
#include <string>
#include <utility>
#include <vector>

#include "fpga/arch/architectures.hpp"
#include "fpga/model/part.hpp"

namespace hf {
namespace fpga {

struct ModelOptions {
  Arch arch = Arch::coexistence;
  std::string part = "zynq7020";
  double clock_mhz = 0;       ///< 0: the part's default clock
  int bilateral_radius = 1;   ///< 1: 3x3 (the thesis's choice when all five share the chip), 2: 5x5
  int frames = 10;            ///< frames simulated back to back; II and latency over frames 1 .. frames-2
  int sensor_width = 640, sensor_height = 480;
  int ratio = 2;              ///< mm2m_sample's ratio (1, 2, 4, 8)
  int levels = 3;             ///< pyramid levels
  int hybrid_ports = 2;       ///< hybrid: DMAs / ports the 256-bit element is split over (2 or 4)
  /// How the PS issues pipelined frames' calls. false: a frame is released on the plan and any
  /// call that is ready starts. true (a what-if): one program order, the contention-free
  /// pipelined schedule's, each call blocking the PS until it is ready (a bare-metal polling loop).
  bool ps_program_order = false;
  /// Part parameters changed for a what-if (with_parameter in part.hpp), applied in order.
  std::vector<std::pair<std::string, double>> part_parameters;
};

/// One interval of a unit's activity: an accelerator call, one DMA transfer, one pipeline stage.
struct TimedActivity {
  std::string unit;   ///< Gantt row: "depth2vertex", "DMA3 write", "stage 2 (window)"
  std::string task;   ///< what ran: "depth2vertex L1"
  int frame = 0;
  int level = 0;
  double start_ms = 0, end_ms = 0;
};

struct Utilisation {
  std::string resource;  ///< "port 2 write", "DDR", "PS", or an accelerator
  double fraction = 0;   ///< busy time / steady-state window
};

struct KernelTiming {
  std::string name;           ///< accelerator (coexistence) or kernel stage
  double isolated_ms = 0;     ///< coexistence: its calls one at a time on an idle SoC (table 5.2
                              ///< "actual"); a chained stage: its own loop, the I/O keeping up
  double hls_estimate_ms = 0; ///< its loops alone at II = 1, no port bound (table 5.2 "HLS report")
  double start_ms = 0, end_ms = 0;  ///< within one steady-state frame, from that frame's start
};

/// One accelerator call of the frame on an idle SoC: a level of a chained architecture, or one
/// kernel instance in coexistence.
struct CallTiming {
  std::string task;
  std::string unit;
  int level = 0;
  double isolated_ms = 0;  ///< alone on an idle SoC, PS overhead included
  std::string bound;       ///< what limits it alone: "port 3 write", "compute: stage 2 (shared window)"
};

struct ModelResult {
  std::string arch, part;
  Part part_description;               ///< the part as simulated, with any part_parameters applied
  double clock_mhz = 0;
  int frames = 0;
  double initiation_interval_ms = 0;   ///< steady state: mean time between frame completions
  double iteration_latency_ms = 0;     ///< steady state: first call's start to last call's end
  double fps = 0;                      ///< 1000 / initiation_interval_ms
  double single_frame_latency_ms = 0;  ///< one frame on an idle SoC (figure 5.6a)
  double theory_ii_ms = 0;             ///< from isolated call times, no contention (the thesis's formula)
  double theory_latency_ms = 0;
  double ddr_mb_s = 0;                 ///< mean DRAM traffic in the steady state
  std::string bottleneck;              ///< the busiest shared resource, or the compute unit
  std::vector<Utilisation> utilisation;
  std::vector<KernelTiming> kernels;
  std::vector<CallTiming> calls;          ///< the frame's calls in issue order
  std::vector<TimedActivity> activities;  ///< every call, DMA transfer and stage of the run
};

/// Simulates `o.frames` frames. Unsupported options: std::invalid_argument naming the option.
ModelResult simulate(const ModelOptions& o);

}  // namespace fpga
}  // namespace hf
