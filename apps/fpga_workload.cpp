// measure_work(): the per-frame work of the full-system model from two runs of the sequence.
#include "fpga_workload.hpp"

#include <cstdio>

#include "cli_common.hpp"
#include "hlsfusion/pipeline.hpp"
#include "source.hpp"

namespace hf::cli {

namespace {

/// Thesis table 3.1 (one thread, 320x240, 256^3): ms per frame on the i7-6700HQ and the
/// ZedBoard's Cortex-A9. update_pose and check_pose are not listed: they take the total's ratio
/// (0.32 FPS against 1.77 FPS).
struct Table31 {
  Kernel kernel;
  double i7_ms, a9_ms;
};
constexpr Table31 kTable31[] = {
    {Kernel::mm2m_sample, 0.4, 2.7},     {Kernel::bilateral_filter, 58.2, 425.9}, {Kernel::half_sample, 0.6, 1.8},
    {Kernel::depth2vertex, 3.0, 7.9},    {Kernel::vertex2normal, 7.8, 27.4},      {Kernel::track, 20.9, 125.7},
    {Kernel::reduce, 35.1, 27.7},        {Kernel::integrate, 205.0, 1236.1},      {Kernel::raycast, 233.0, 1293.6}};
constexpr double kTotalRatio = 1.77 / 0.32;

}  // namespace

CpuModel cpu_model(const std::string& name) {
  CpuModel m;
  m.name = name;
  m.scale.fill(1.0);
  if (name == "ref" || name == "fast") {
    m.source = "the " + name + " schedule's times as measured on this machine";
  } else if (name == "a9") {
    m.scale.fill(kTotalRatio);
    for (const Table31& t : kTable31) m.scale[static_cast<int>(t.kernel)] = t.a9_ms / t.i7_ms;
    m.source =
        "the ref schedule's times on this machine, each kernel scaled by its Cortex-A9 / i7-6700HQ ratio of "
        "thesis table 3.1 (update_pose, check_pose: the total's 1.77 / 0.32 FPS)";
  } else {
    throw UsageError("--cpu must be a9, ref or fast (got '" + name + "')");
  }
  return m;
}

MeasuredWork measure_work(const SourceOptions& source, const WorkSettings& s, const CpuModel& cpu) {
  SourceOptions src = source;
  if (src.dataset.empty()) src.synthetic = true;
  auto data = open_source(src);
  const io::DatasetInfo& info = data->info();
  MeasuredWork w;
  w.cpu = cpu;
  w.dataset = info.path;
  Config& cfg = w.config;
  apply_dataset(cfg, info);
  if (info.suggested_init_pose) cfg.init_pose = *info.suggested_init_pose;
  cfg.compute_ratio = s.ratio;
  if (s.volume_resolution) cfg.volume_resolution = s.volume_resolution;
  if (s.tracking_rate) cfg.tracking_rate = s.tracking_rate;
  if (s.integration_rate) cfg.integration_rate = s.integration_rate;
  cfg.validate();
  const size_t n = std::min(static_cast<size_t>(s.frames), data->size());
  if (n == 0) throw InputError(info.path + ": no frames");

  Pipeline hw_run(cfg, ScheduleTable(Schedule::hw));
  Pipeline cpu_run(cfg, ScheduleTable(cpu.name == "fast" ? Schedule::fast : Schedule::ref));
  Progress progress(n, true);
  for (size_t i = 0; i < n; ++i) {
    const DepthFrame frame = data->frame(i);
    const hw::HwCounters before = hw_run.hw_context().counters;
    const FrameResult r = hw_run.process(frame);
    const hw::HwCounters& after = hw_run.hw_context().counters;
    fpga::FrameWorkload f;
    f.tracked = r.track.ran;
    f.icp_iterations = r.icp_iterations;
    f.integrated = r.integrate.ran;
    f.integrate_voxels = static_cast<double>(after.integrate_voxels - before.integrate_voxels);
    f.raycast = r.raycast.ran;
    f.raycast_steps = static_cast<double>(after.raycast_steps - before.raycast_steps);
    f.raycast_brick_fetches = static_cast<double>(after.raycast_brick_fetches - before.raycast_brick_fetches);
    const FrameResult c = cpu_run.process(frame);
    for (int k = 0; k < kKernelCount; ++k) {
      f.cpu_ms[k] = c.kernel_ms[k];
      w.cpu_mean_ms[k] += c.kernel_ms[k] / static_cast<double>(n);
    }
    w.frames.push_back(f);
    progress.update(i + 1, "frames run on the hw schedule (counts) and " + std::string(cpu.name == "fast" ? "fast" : "ref") +
                               " (CPU times)");
  }
  progress.finish();
  return w;
}

std::vector<fpga::FrameWorkload> work_on_ps(const MeasuredWork& w, double speed) {
  std::vector<fpga::FrameWorkload> out = w.frames;
  for (fpga::FrameWorkload& f : out)
    for (int k = 0; k < kKernelCount; ++k) f.cpu_ms[k] *= w.cpu.scale[k] / speed;
  return out;
}

}  // namespace hf::cli
