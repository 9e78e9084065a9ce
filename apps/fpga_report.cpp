// `hlsfusion fpga`'s text, JSON and Gantt chart (fpga_report.hpp).
#include "fpga_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "fpga/model/part.hpp"
#include "fpga/model/thesis_figures.hpp"
#include "io/outputs.hpp"

namespace hf::cli {

std::string fmt(const char* f, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

namespace {

/// "+4.1 %" of model against reference.
std::string diff(double model, double ref) { return fmt("%+.1f %%", 100.0 * (model - ref) / ref); }

}  // namespace

bool thesis_setup(const fpga::ModelOptions& o, double clock_mhz) {
  return o.part == "zynq7020" && std::fabs(clock_mhz - 100.0) < 1e-9 && o.sensor_width == 640 &&
         o.sensor_height == 480 && o.ratio == 2 && o.levels == 3;
}

std::string fpga_text_report(const fpga::ModelOptions& o, const fpga::ModelResult& r) {
  using namespace fpga;
  const bool thesis = thesis_setup(o, r.clock_mhz);
  const thesis::ArchFigure* t54 = thesis ? thesis::table54(o.arch) : nullptr;
  const Part& part = r.part_description;
  std::ostringstream s;
  s << "== " << r.arch << (o.arch == Arch::hybrid ? " (" + std::to_string(o.hybrid_ports) + " ports)" : "") << " on "
    << part.name << " (" << part.device << ") at " << r.clock_mhz << " MHz; " << o.sensor_width << "x"
    << o.sensor_height << " sensor, ratio " << o.ratio << ", " << o.levels << " levels, bilateral "
    << (o.bilateral_radius == 1 ? "3x3" : "5x5") << ", " << r.frames << " frames simulated"
    << (o.ps_program_order ? "; what if: the PS issues in one blocking program order" : "") << "\n";
  s << fmt("  initiation interval  %8.3f ms", r.initiation_interval_ms)
    << (t54 ? fmt("   thesis %5.2f ms", t54->ii_ms) + "  " + diff(r.initiation_interval_ms, t54->ii_ms) : "") << "\n";
  s << fmt("  iteration latency    %8.3f ms", r.iteration_latency_ms)
    << (t54 ? fmt("   thesis %5.2f ms", t54->latency_ms) + "  " + diff(r.iteration_latency_ms, t54->latency_ms) : "")
    << "\n";
  s << fmt("  frame rate           %8.0f FPS", r.fps) << (t54 ? fmt("  thesis %5.0f FPS", t54->fps) : "") << "\n";
  s << fmt("  one frame alone      %8.3f ms", r.single_frame_latency_ms);
  if (thesis && o.arch == Arch::coexistence)
    s << fmt("   thesis %5.2f ms", thesis::kSingleFrameMeasuredMs) << "  "
      << diff(r.single_frame_latency_ms, thesis::kSingleFrameMeasuredMs) << " (figure 5.6a)";
  s << "\n";
  s << fmt("  contention-free      II %.3f ms,", r.theory_ii_ms) << fmt(" latency %.3f ms", r.theory_latency_ms)
    << " (isolated call times, no shared DRAM: the thesis's formula)\n";
  s << fmt("  DRAM traffic         %8.0f MB/s", r.ddr_mb_s) << fmt(" of %.0f MB/s peak\n", part.ddr_peak_mb_s);
  s << "  bottleneck           " << r.bottleneck << "\n";
  s << "  " << (o.arch == Arch::coexistence ? "accelerator" : "stage") << "                    isolated [ms]";
  if (thesis && o.arch == Arch::coexistence) s << "  thesis actual        HLS estimate  thesis HLS";
  s << "   in frame 1 [ms]\n";
  for (const KernelTiming& k : r.kernels) {
    char line[256];
    std::snprintf(line, sizeof line, "    %-26s %8.3f", k.name.c_str(), k.isolated_ms);
    s << line;
    const thesis::KernelFigure* t52 = thesis && o.arch == Arch::coexistence ? thesis::table52(k.name) : nullptr;
    if (t52)
      s << fmt("       %5.2f ", t52->actual_ms) << diff(k.isolated_ms, t52->actual_ms)
        << fmt("   %6.3f", k.hls_estimate_ms) << fmt("       %5.2f", t52->hls_report_ms);
    s << fmt("      %6.3f", k.start_ms) << fmt(" .. %6.3f", k.end_ms) << "\n";
  }
  if (thesis && o.arch == Arch::coexistence)
    s << "  (the thesis measured bilateral_filter at " << fmt("%.2f", thesis::kBilateralCoexistingMs)
      << " ms when it coexists with the others and could not explain it; the model does not reproduce that)\n";
  if (o.arch != Arch::coexistence) {
    s << "  level calls alone:";
    for (const CallTiming& c : r.calls) s << " L" << c.level << fmt(" %.3f ms", c.isolated_ms) << " (" << c.bound << ");";
    s << "\n";
  }
  s << "  busy:";
  for (const Utilisation& u : r.utilisation) s << " " << u.resource << fmt(" %.0f %%;", 100 * u.fraction);
  s << "\n";
  return s.str();
}

nlohmann::json fpga_json(const fpga::ModelOptions& o, const fpga::ModelResult& r) {
  using namespace fpga;
  nlohmann::json j;
  j["arch"] = r.arch;
  if (o.arch == Arch::hybrid) j["hybrid_ports"] = o.hybrid_ports;
  j["part"] = r.part;
  j["clock_mhz"] = r.clock_mhz;
  j["sensor"] = {o.sensor_width, o.sensor_height};
  j["ratio"] = o.ratio;
  j["levels"] = o.levels;
  j["bilateral"] = o.bilateral_radius == 1 ? "3x3" : "5x5";
  j["frames"] = r.frames;
  if (o.ps_program_order) j["ps_program_order"] = true;  // a what-if, not the default PS
  j["initiation_interval_ms"] = r.initiation_interval_ms;
  j["iteration_latency_ms"] = r.iteration_latency_ms;
  j["fps"] = r.fps;
  j["single_frame_latency_ms"] = r.single_frame_latency_ms;
  j["contention_free"] = {{"initiation_interval_ms", r.theory_ii_ms}, {"iteration_latency_ms", r.theory_latency_ms}};
  j["ddr_mb_s"] = r.ddr_mb_s;
  j["bottleneck"] = r.bottleneck;
  for (const KernelTiming& k : r.kernels)
    j["kernels"].push_back({{"name", k.name},
                            {"isolated_ms", k.isolated_ms},
                            {"hls_estimate_ms", k.hls_estimate_ms},
                            {"start_ms", k.start_ms},
                            {"end_ms", k.end_ms}});
  for (const Utilisation& u : r.utilisation) j["utilisation"][u.resource] = u.fraction;
  for (const CallTiming& c : r.calls)
    j["calls"].push_back({{"task", c.task}, {"unit", c.unit}, {"level", c.level}, {"isolated_ms", c.isolated_ms},
                          {"bound", c.bound}});
  if (thesis_setup(o, r.clock_mhz)) {
    nlohmann::json t;
    if (const thesis::ArchFigure* f = thesis::table54(o.arch))
      t["table_5_4"] = {{"initiation_interval_ms", f->ii_ms}, {"iteration_latency_ms", f->latency_ms}, {"fps", f->fps}};
    if (o.arch == Arch::coexistence) {
      t["figure_5_6a_ms"] = thesis::kSingleFrameMeasuredMs;
      for (const thesis::KernelFigure& f : thesis::kTable52)
        t["table_5_2"][f.kernel] = {{"hls_report_ms", f.hls_report_ms}, {"actual_ms", f.actual_ms}};
    }
    if (!t.empty()) j["thesis"] = t;
  }
  for (const auto& [name, source] : r.part_description.sources) j["part_sources"][name] = source;
  return j;
}

std::string fpga_markdown(const std::vector<std::pair<fpga::ModelOptions, fpga::ModelResult>>& runs,
                          const std::vector<fpga::VerifyCounts>& verified) {
  using namespace fpga;
  std::ostringstream s;
  s << "| architecture | part | clock [MHz] | II [ms] | thesis II [ms] | diff | latency [ms] | thesis latency [ms] | "
       "diff | FPS | thesis FPS | bottleneck |"
    << (verified.empty() ? "" : " verified elements | mismatches |") << "\n";
  s << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|" << (verified.empty() ? "" : "---:|---:|") << "\n";
  const std::pair<ModelOptions, ModelResult>* coexistence = nullptr;
  for (size_t i = 0; i < runs.size(); ++i) {
    const ModelOptions& o = runs[i].first;
    const ModelResult& r = runs[i].second;
    if (o.arch == Arch::coexistence) coexistence = &runs[i];
    const thesis::ArchFigure* t = thesis_setup(o, r.clock_mhz) ? thesis::table54(o.arch) : nullptr;
    const std::string name = o.arch == Arch::hybrid ? "hybrid, " + std::to_string(o.hybrid_ports) + " ports" : r.arch;
    s << "| " << name << " | " << r.part << " | " << fmt("%.0f", r.clock_mhz) << " | "
      << fmt("%.3f", r.initiation_interval_ms) << " | " << (t ? fmt("%.2f", t->ii_ms) : "-") << " | "
      << (t ? diff(r.initiation_interval_ms, t->ii_ms) : "-") << " | " << fmt("%.3f", r.iteration_latency_ms) << " | "
      << (t ? fmt("%.2f", t->latency_ms) : "-") << " | " << (t ? diff(r.iteration_latency_ms, t->latency_ms) : "-")
      << " | " << fmt("%.0f", r.fps) << " | " << (t ? fmt("%.0f", t->fps) : "-") << " | " << r.bottleneck << " |";
    if (!verified.empty())
      s << " " << verified[i].elements << " | " << verified[i].mismatches << " |";
    s << "\n";
  }
  if (coexistence && thesis_setup(coexistence->first, coexistence->second.clock_mhz)) {
    const ModelResult& r = coexistence->second;
    s << "\nCoexistence, each accelerator alone (table 5.2) and one frame alone (figure 5.6a):\n\n";
    s << "| kernel | isolated [ms] | thesis actual [ms] | diff | HLS estimate [ms] | thesis HLS report [ms] |\n";
    s << "|---|---:|---:|---:|---:|---:|\n";
    for (const KernelTiming& k : r.kernels)
      if (const thesis::KernelFigure* t = thesis::table52(k.name))
        s << "| " << k.name << " | " << fmt("%.3f", k.isolated_ms) << " | " << fmt("%.2f", t->actual_ms) << " | "
          << diff(k.isolated_ms, t->actual_ms) << " | " << fmt("%.3f", k.hls_estimate_ms) << " | "
          << fmt("%.2f", t->hls_report_ms) << " |\n";
    s << "| one frame (figure 5.6a) | " << fmt("%.3f", r.single_frame_latency_ms) << " | "
      << fmt("%.2f", thesis::kSingleFrameMeasuredMs) << " | " << diff(r.single_frame_latency_ms, thesis::kSingleFrameMeasuredMs)
      << " | " << fmt("%.3f", r.theory_latency_ms) << " | " << fmt("%.2f", thesis::kSingleFrameTheoryMs) << " |\n";
  }
  return s.str();
}

void write_fpga_gantt(const std::string& path, const fpga::ModelResult& r, int frames) {
  // Rows of whole calls (an accelerator, a chained design) first, then their stages and DMAs.
  auto is_call_unit = [&](const std::string& unit) {
    for (const fpga::CallTiming& c : r.calls)
      if (c.unit == unit) return true;
    return false;
  };
  std::vector<io::GanttBar> bars, parts;
  double t1 = 0;
  for (const fpga::TimedActivity& a : r.activities) {
    if (a.frame >= frames) continue;
    (is_call_unit(a.unit) ? bars : parts).push_back({a.unit, "F" + std::to_string(a.frame), a.level, a.start_ms, a.end_ms});
    t1 = std::max(t1, a.end_ms);
  }
  bars.insert(bars.end(), parts.begin(), parts.end());
  const std::string title = "hlsfusion fpga: " + r.arch + " on " + r.part + fmt(" at %.0f MHz", r.clock_mhz) +
                            fmt(", II %.3f ms", r.initiation_interval_ms) +
                            fmt(", latency %.3f ms", r.iteration_latency_ms) + " (F = frame)";
  io::write_png_rgb8(path, io::plot_gantt(bars, {"level 0", "level 1", "level 2"}, title, "ms", 0.0, t1));
}

}  // namespace hf::cli
