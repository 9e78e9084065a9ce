#pragma once
// The whole KinectFusion frame on the timed SoC model (issue 10): the first five kernels as a
// chapter-5 architecture, then track + reduce per ICP iteration with update_pose on the PS in the
// loop, check_pose, integrate and raycast, each frame with the work the C-simulation counted on
// that frame of a real run (ICP iterations run, frustum-box voxels, march steps, brick refills).
// Kernels left on the CPU become PS tasks of their measured CPU time. No SystemC type here.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "fpga/model/soc_model.hpp"
#include "hlsfusion/kernels.hpp"

namespace hf {
namespace fpga {

/// One frame's data-dependent work, as a run of the sequence measured it.
struct FrameWorkload {
  bool tracked = false;                ///< the pyramid and ICP ran (half_sample .. check_pose)
  std::array<int, 3> icp_iterations{}; ///< per level, 0 finest: track + reduce + update_pose passes
  bool integrated = false;
  double integrate_voxels = 0;         ///< frustum-box voxels integrate_hw visited
  bool raycast = false;
  double raycast_steps = 0;            ///< raycast_hw's march iterations
  double raycast_brick_fetches = 0;    ///< its brick refills from DRAM
  /// Each kernel's time this frame on the PS's CPU (ms): what a kernel left on the CPU costs, and
  /// update_pose / check_pose, which always run there.
  std::array<double, kKernelCount> cpu_ms{};
};

struct FullOptions {
  ModelOptions base;        ///< part, clock, sizes, bilateral radius, part parameters; arch: the first five's
  int volume_resolution = 256;
  /// Which kernels are accelerators. update_pose and check_pose always run on the PS. When any
  /// of the first five runs on the CPU the others are per-kernel accelerators (coexistence).
  std::array<bool, kKernelCount> on_fpga = default_placement();
  std::vector<FrameWorkload> frames;
  int gantt_frame = -1;     ///< frame whose activities are kept (-1: the one nearest the mean time)
  /// The four parts of a frame to simulate. They run one after another (the ICP loop starts once
  /// the pyramid is complete, as the pipeline does; integrate after check_pose; raycast after
  /// integrate), so a frame's time is the sum of its parts' — the offload search times each
  /// part's variants once instead of every subset whole.
  bool with_front = true, with_tracking = true, with_integrate = true, with_raycast = true;

  static std::array<bool, kKernelCount> default_placement() {
    std::array<bool, kKernelCount> a{};
    a.fill(true);
    a[static_cast<int>(Kernel::update_pose)] = a[static_cast<int>(Kernel::check_pose)] = false;
    return a;
  }
};

/// One kernel's part of the frame.
struct FullKernelTime {
  std::string kernel;          ///< a kernel, or "first five (block)" for a chained architecture
  std::string where;           ///< "FPGA" or "PS"
  double ms_per_frame = 0;     ///< its calls' time per frame (mean over frames), PS call cost included
  double share = 0;            ///< of the mean frame time
  double calls_per_frame = 0;
  std::string bound;           ///< what limits its calls most of the time: "compute", "port 1 read", "DDR", "PS"
};

struct FullResult {
  std::string part, front_arch;
  double clock_mhz = 0;
  std::vector<double> frame_ms;     ///< per frame of the workload
  double mean_ms = 0, p90_ms = 0, fps = 0;
  int tracked_frames = 0, integrated_frames = 0, raycast_frames = 0;
  std::vector<FullKernelTime> kernels;
  /// Share of the mean frame time by what bounds it: compute, port, DDR, PS (its own work), PS-PL
  /// calls (the PS's cost of starting accelerator calls).
  std::vector<std::pair<std::string, double>> bound_share;
  std::string bottleneck;           ///< the largest of bound_share, with the kernel that contributes most
  double ddr_mb_s = 0;              ///< mean DRAM traffic over the frames
  int gantt_frame = 0;
  std::vector<TimedActivity> gantt; ///< that frame's activities (ms from its start)
};

/// Simulates each frame of o.frames on an idle SoC (frames run one after another: each frame's
/// tracking needs the previous frame's raycast). Unsupported options: std::invalid_argument.
FullResult simulate_full(const FullOptions& o);

/// The chapter-5 architecture (and hybrid port count) with the shortest frame for the first five
/// on this part: the full system's front end when the caller names none. Returns "block",
/// "hybrid2", ... and sets o.arch / o.hybrid_ports accordingly.
std::string best_front_architecture(ModelOptions& o);

}  // namespace fpga
}  // namespace hf
