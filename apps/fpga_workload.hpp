#pragma once
// The data-dependent work of a real run, for the full-system FPGA model: the sequence run once on
// the hw schedule (the C-simulation counts each frame's ICP iterations, frustum-box voxels,
// march steps and brick refills) and once on a CPU schedule (each kernel's time per frame).
#include <array>
#include <string>
#include <vector>

#include "commands.hpp"
#include "fpga/model/full_system.hpp"
#include "hlsfusion/config.hpp"

namespace hf::cli {

/// How the CPU's times are obtained: "ref" or "fast" as measured on this machine, or "a9": ref's
/// times scaled kernel by kernel to the ZedBoard's Cortex-A9 by the thesis's table 3.1 (its A9
/// time over its i7-6700HQ time for the same kernel, one thread each).
struct CpuModel {
  std::string name = "a9";
  /// Per kernel: A9 ms per i7 ms from table 3.1 (1 for ref / fast).
  std::array<double, kKernelCount> scale{};
  std::string source;  ///< the sentence for the report
};
CpuModel cpu_model(const std::string& name);

struct MeasuredWork {
  Config config;
  std::string dataset;
  std::vector<fpga::FrameWorkload> frames;  ///< cpu_ms on this machine's scale (see CpuModel)
  std::array<double, kKernelCount> cpu_mean_ms{};  ///< per frame, on the machine's scale
  CpuModel cpu;
};

/// The run's settings (0: the defaults of `hlsfusion run`).
struct WorkSettings {
  int frames = 30, ratio = 2, volume_resolution = 0, tracking_rate = 0, integration_rate = 0;
};

/// Runs the first `s.frames` frames of the source twice (hw for the counts, `cpu.name`'s schedule
/// for the times: ref for "a9"), with progress on stderr.
MeasuredWork measure_work(const SourceOptions& source, const WorkSettings& s, const CpuModel& cpu);

/// The work with each CPU time scaled for a PS that is `speed` times the Cortex-A9 (1 for the
/// ZedBoard; cpu.scale applied).
std::vector<fpga::FrameWorkload> work_on_ps(const MeasuredWork& w, double speed);

}  // namespace hf::cli
