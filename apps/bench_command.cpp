// `hlsfusion bench`: ref and fast on the same frames in one process; per-kernel and end-to-end
// median / p90 ms per frame, FPS, speedups, peak memory and threads.
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "auto_init.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "hlsfusion/pipeline.hpp"
#include "source.hpp"

namespace hf::cli {

void add_bench_command(CLI::App& app, BenchOptions& o) {
  add_source_options(app, o.source);
  app.add_option("--frames", o.frames, "Frames to run per schedule")->capture_default_str();
  app.add_option("--ratio", o.ratio, "Compute size = input / ratio")->capture_default_str();
  app.add_option("--volume-resolution", o.volume_resolution, "Voxels per volume side")->capture_default_str();
  app.add_option("--tracking-rate", o.tracking_rate, "Track every Nth frame")->capture_default_str();
  app.add_option("--integration-rate", o.integration_rate, "Integrate every Nth frame")->capture_default_str();
  app.add_option("--volume-size", o.volume_size, "Volume side in metres (default 8)");
  app.add_option("--init-pose", o.init_pose, "Camera start as fractions x,y,z of the volume size, or auto");
  app.add_option("--schedules", o.schedules, "Schedules to compare, the first is the baseline")->capture_default_str();
  app.add_option("--json", o.json, "Also write the numbers as JSON (docs/RESULTS.md)");
}

namespace {

/// Resident set size now, MiB (/proc/self/statm).
double rss_mib() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * 4096.0 / (1024.0 * 1024.0);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

struct ScheduleRun {
  std::string name;
  std::vector<double> frame_ms;
  std::array<std::vector<double>, kKernelCount> kernel_ms;
  double peak_rss_mib = 0;
  int tracked = 0;
};

ScheduleRun run_schedule(const std::string& name, const Config& cfg, const std::vector<DepthFrame>& frames) {
  ScheduleRun run;
  run.name = name;
  Pipeline p(cfg, ScheduleTable(parse_schedule(name)));
  run.peak_rss_mib = rss_mib();
  for (const DepthFrame& f : frames) {
    const FrameResult r = p.process(f);
    run.frame_ms.push_back(r.total_ms);
    for (int k = 0; k < kKernelCount; ++k) run.kernel_ms[k].push_back(r.kernel_ms[k]);
    run.tracked += r.track.ok;
    run.peak_rss_mib = std::max(run.peak_rss_mib, rss_mib());
  }
  return run;
}

}  // namespace

int bench_command(const BenchOptions& o) {
  SourceOptions src = o.source;
  if (src.dataset.empty()) src.synthetic = true;
  auto data = open_source(src);
  const io::DatasetInfo& info = data->info();
  Config cfg;
  apply_dataset(cfg, info);
  if (info.suggested_init_pose) cfg.init_pose = *info.suggested_init_pose;
  if (o.volume_size != 0) cfg.volume_size_m = o.volume_size;
  if (!o.init_pose.empty() && o.init_pose != "auto") {
    const auto v = parse_numbers(o.init_pose, 3, "--init-pose");
    cfg.init_pose = {v[0], v[1], v[2]};
  }
  cfg.compute_ratio = o.ratio;
  cfg.volume_resolution = o.volume_resolution;
  cfg.tracking_rate = o.tracking_rate;
  cfg.integration_rate = o.integration_rate;
  cfg.validate();
  if (o.frames <= 0) throw UsageError("--frames must be positive");
  const size_t n = std::min(static_cast<size_t>(o.frames), data->size());

  // Load every frame first so both schedules see the same frames and no I/O is timed.
  std::fprintf(stderr, "bench: loading %zu frames of %s\n", n, info.path.c_str());
  std::vector<DepthFrame> frames;
  for (size_t i = 0; i < n; ++i) frames.push_back(data->frame(i));
  if (o.init_pose == "auto" && !auto_init_fractions(frames.front(), cfg, cfg.init_pose))
    throw InputError("--init-pose auto: the first frame has no valid depth");
  const double frames_mib = rss_mib();

  std::vector<std::string> names;
  for (size_t a = 0, b; a <= o.schedules.size(); a = b + 1) {
    b = o.schedules.find(',', a);
    if (b == std::string::npos) b = o.schedules.size();
    names.push_back(o.schedules.substr(a, b - a));
  }
  std::vector<ScheduleRun> runs;
  for (const std::string& s : names) {
    std::fprintf(stderr, "bench: %s, %zu frames, %dx%d, %d^3, rates %d/%d, %d threads\n", s.c_str(), n,
                 cfg.compute_width(), cfg.compute_height(), cfg.volume_resolution, cfg.tracking_rate,
                 cfg.integration_rate, omp_get_max_threads());
    runs.push_back(run_schedule(s, cfg, frames));
  }

  nlohmann::json j;
  j["frames"] = n;
  j["config"] = cfg;
  j["threads"] = omp_get_max_threads();
  j["frames_in_memory_mib"] = frames_mib;
  const ScheduleRun& base = runs.front();
  std::printf("%-18s", "kernel [ms]");
  for (const auto& r : runs) std::printf(" %10s med %8s p90", r.name.c_str(), "");
  if (runs.size() > 1) std::printf("  speedup");
  std::printf("\n");
  for (int k = 0; k < kKernelCount; ++k) {
    const char* kname = kernel_name(static_cast<Kernel>(k));
    std::printf("%-18s", kname);
    for (const auto& r : runs)
      std::printf(" %14.3f %12.3f", percentile(r.kernel_ms[k], 0.5), percentile(r.kernel_ms[k], 0.9));
    if (runs.size() > 1) {
      const double b = percentile(base.kernel_ms[k], 0.5), f = percentile(runs.back().kernel_ms[k], 0.5);
      if (f > 0) std::printf("  %7.1fx", b / f);
      else std::printf("  %8s", b > 0 ? "(fused)" : "-");
    }
    std::printf("\n");
  }
  std::printf("%-18s", "frame");
  for (const auto& r : runs) std::printf(" %14.3f %12.3f", percentile(r.frame_ms, 0.5), percentile(r.frame_ms, 0.9));
  if (runs.size() > 1)
    std::printf("  %7.1fx", percentile(base.frame_ms, 0.5) / std::max(1e-9, percentile(runs.back().frame_ms, 0.5)));
  std::printf("\n");
  for (const auto& r : runs) {
    const double med = percentile(r.frame_ms, 0.5);
    nlohmann::json s;
    s["median_frame_ms"] = med;
    s["p90_frame_ms"] = percentile(r.frame_ms, 0.9);
    s["fps"] = med > 0 ? 1000.0 / med : 0;
    s["peak_rss_mib"] = r.peak_rss_mib;
    s["threads"] = r.name == "ref" ? 1 : omp_get_max_threads();
    s["tracked_frames"] = r.tracked;
    nlohmann::json kms, speed;
    for (int k = 0; k < kKernelCount; ++k) {
      const char* kname = kernel_name(static_cast<Kernel>(k));
      const double m = percentile(r.kernel_ms[k], 0.5);
      kms[kname] = m;
      const double b = percentile(base.kernel_ms[k], 0.5);
      if (m > 0) speed[kname] = b / m;
    }
    speed["end_to_end"] = med > 0 ? percentile(base.frame_ms, 0.5) / med : 0;
    s["kernel_ms"] = kms;
    s["speedup"] = speed;
    j[r.name] = s;
    std::printf("%s: median %.2f ms, p90 %.2f ms, %.1f FPS, peak RSS %.0f MiB, tracked %d/%zu\n", r.name.c_str(), med,
                percentile(r.frame_ms, 0.9), med > 0 ? 1000.0 / med : 0.0, r.peak_rss_mib, r.tracked, n);
  }
  if (!o.json.empty()) write_json(o.json, j);
  return 0;
}

}  // namespace hf::cli
