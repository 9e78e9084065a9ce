// `hlsfusion fpga --arch full` and `hlsfusion fpga --select`: the whole frame on the timed SoC
// model with the work a real run of the sequence measured, resource estimates, the offload choice.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eval/hw_cost_model.hpp"
#include "fpga/model/full_system.hpp"
#include "fpga/model/offload.hpp"
#include "fpga/model/part.hpp"
#include "fpga/model/resources.hpp"
#include "fpga_report.hpp"
#include "fpga_workload.hpp"
#include "io/outputs.hpp"
#include "io/png.hpp"

namespace hf::cli {

namespace {

std::vector<std::string> parts_of(const std::string& part) {
  if (part != "all") return {part};
  std::vector<std::string> all;
  for (const fpga::Part& p : fpga::parts()) all.push_back(p.name);
  return all;
}

nlohmann::json resource_json(const fpga::ResourceCount& c, const fpga::ResourceBudget& b) {
  return {{"bram18k", c.bram18k}, {"dsp", c.dsp}, {"ff", c.ff}, {"lut", c.lut}, {"fits", fpga::fits(c, b)}};
}

std::string pct(int used, int budget) { return fmt("%.0f %%", budget ? 100.0 * used / budget : 0.0); }

/// A row's resource estimate: a kernel's design, or the chained first five's architecture.
fpga::ResourceEstimate row_resources(const fpga::FullKernelTime& k, const fpga::ResourceOptions& ro,
                                     const std::string& front) {
  if (k.kernel.rfind("first five", 0) == 0) return fpga::estimate_architecture(front, ro);
  return fpga::estimate_kernel(k.kernel, ro);
}

/// The full-system prediction on one part: the text table, and its JSON.
fpga::FullOptions full_options(const fpga::ModelOptions& mo, const MeasuredWork& work, const std::string& part_name) {
  fpga::FullOptions fo;
  fo.base = mo;
  fo.base.part = part_name;
  fo.base.ratio = work.config.compute_ratio;
  fo.base.sensor_width = work.config.input_width;
  fo.base.sensor_height = work.config.input_height;
  fo.volume_resolution = work.config.volume_resolution;
  return fo;
}

/// The designs sized for the run (hw_limits.hpp's maxima at the run's compute size, sensor and
/// volume: `-D` builds them so), on the part's DSP family.
fpga::ResourceOptions resource_options(const fpga::Part& part, const Config& cfg, int bilateral_radius) {
  fpga::ResourceOptions ro = fpga::resource_options_for(part);
  ro.bilateral_radius = bilateral_radius;
  ro.max_cols = cfg.compute_width();
  ro.max_rows = cfg.compute_height();
  ro.sensor_cols = cfg.input_width;
  ro.sensor_rows = cfg.input_height;
  ro.volume_res = cfg.volume_resolution;
  return ro;
}

fpga::Part part_with(const fpga::ModelOptions& mo, const std::string& part_name) {
  fpga::Part part = fpga::part_by_name(part_name);
  for (const auto& [name, value] : mo.part_parameters) part = fpga::with_parameter(part, name, value);
  return part;
}

nlohmann::json report_full(const fpga::ModelOptions& mo, const MeasuredWork& work, const std::string& part_name,
                           std::string& text, fpga::FullResult* result_out) {
  fpga::FullOptions fo = full_options(mo, work, part_name);
  const std::string front = fpga::best_front_architecture(fo.base);
  const fpga::Part part = part_with(mo, part_name);
  fo.frames = work_on_ps(work, part.ps_speed_vs_a9);
  const fpga::FullResult r = fpga::simulate_full(fo);
  if (result_out) *result_out = r;
  const fpga::ResourceOptions ro = resource_options(part, work.config, fo.base.bilateral_radius);

  std::string t;
  t += "full system on " + r.part + fmt(" at %.0f MHz", r.clock_mhz) + " (" + part.device + ")\n";
  t += "  first five: " + front + " (the chapter-5 architecture with the shortest frame here)\n";
  t += fmt("  frame: mean %.2f ms", r.mean_ms) + fmt(", p90 %.2f ms", r.p90_ms) + fmt(", %.1f FPS", r.fps) +
       fmt(" over %.0f frames", static_cast<double>(r.frame_ms.size())) +
       fmt(" (tracked %.0f,", r.tracked_frames) + fmt(" integrated %.0f,", r.integrated_frames) +
       fmt(" raycast %.0f)\n", r.raycast_frames);
  t += "  bottleneck: " + r.bottleneck + "\n  time by bound:";
  for (const auto& [cls, share] : r.bound_share) t += " " + cls + fmt(" %.0f %%", 100 * share);
  t += fmt("\n  DRAM traffic %.0f MB/s\n", r.ddr_mb_s);
  t += "  resources are estimates (src/fpga/model/resources.hpp), not synthesis results\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-26s %-5s %10s %6s %7s %6s %8s %8s  %s\n", "kernel", "where", "ms/frame", "share",
                "calls", "BRAM", "DSP", "LUT", "bound");
  t += line;
  fpga::ResourceCount total;
  nlohmann::json kernels = nlohmann::json::array();
  // Every kernel on the part takes its resources, also one these frames never called (raycast
  // before the model exists): such a kernel gets a row of zero time.
  std::vector<fpga::FullKernelTime> rows = r.kernels;
  const bool chained = std::any_of(rows.begin(), rows.end(),
                                   [](const fpga::FullKernelTime& k) { return k.kernel.rfind("first five", 0) == 0; });
  for (int k = 0; k < kKernelCount; ++k) {
    const Kernel kk = static_cast<Kernel>(k);
    if (!has_hw_design(kk) || !fo.on_fpga[k] || (chained && k <= static_cast<int>(Kernel::vertex2normal))) continue;
    if (std::none_of(rows.begin(), rows.end(), [&](const fpga::FullKernelTime& row) { return row.kernel == kernel_name(kk); }))
      rows.push_back({kernel_name(kk), "FPGA", 0, 0, 0, "not called in these frames"});
  }
  for (const fpga::FullKernelTime& k : rows) {
    nlohmann::json kj = {{"kernel", k.kernel},       {"where", k.where}, {"ms_per_frame", k.ms_per_frame},
                         {"share", k.share},         {"calls_per_frame", k.calls_per_frame},
                         {"bound", k.bound}};
    std::string bram = "-", dsp = "-", lut = "-";
    if (k.where == "FPGA") {
      const fpga::ResourceEstimate e = row_resources(k, ro, front);
      total += e.total;
      kj["resources"] = resource_json(e.total, part.budget);
      bram = std::to_string(e.total.bram18k), dsp = std::to_string(e.total.dsp), lut = std::to_string(e.total.lut);
    }
    std::snprintf(line, sizeof line, "  %-26s %-5s %10.3f %5.1f%% %7.1f %6s %8s %8s  %s\n", k.kernel.c_str(),
                  k.where.c_str(), k.ms_per_frame, 100 * k.share, k.calls_per_frame, bram.c_str(), dsp.c_str(),
                  lut.c_str(), k.bound.c_str());
    t += line;
    kernels.push_back(kj);
  }
  const fpga::ResourceBudget& b = part.budget;
  t += "  total on the part (estimate): BRAM18K " + std::to_string(total.bram18k) + " (" + pct(total.bram18k, b.bram18k) +
       "), DSP " + std::to_string(total.dsp) + " (" + pct(total.dsp, b.dsp) + "), FF " + std::to_string(total.ff) +
       " (" + pct(total.ff, b.ff) + "), LUT " + std::to_string(total.lut) + " (" + pct(total.lut, b.lut) + "): " +
       (fpga::fits(total, b) ? "fits" : "does NOT fit") + "\n";
  text += t;

  nlohmann::json bounds = nlohmann::json::object();
  for (const auto& [cls, share] : r.bound_share) bounds[cls] = share;
  return {{"part", r.part},
          {"clock_mhz", r.clock_mhz},
          {"front_architecture", front},
          {"frames", r.frame_ms.size()},
          {"mean_frame_ms", r.mean_ms},
          {"p90_frame_ms", r.p90_ms},
          {"fps", r.fps},
          {"frame_ms", r.frame_ms},
          {"tracking_rate", work.config.tracking_rate},
          {"integration_rate", work.config.integration_rate},
          {"tracked_frames", r.tracked_frames},
          {"integrated_frames", r.integrated_frames},
          {"bottleneck", r.bottleneck},
          {"time_by_bound", bounds},
          {"ddr_mb_s", r.ddr_mb_s},
          {"kernels", kernels},
          {"resources", resource_json(total, b)},
          {"resources_are_estimates", true}};
}

constexpr int kSearchFrames = 8;

/// Up to n frames spread evenly over the tracked frames (all frames when none tracked).
std::vector<fpga::FrameWorkload> search_frames(const std::vector<fpga::FrameWorkload>& all, int n) {
  std::vector<fpga::FrameWorkload> tracked;
  for (const fpga::FrameWorkload& f : all)
    if (f.tracked) tracked.push_back(f);
  const std::vector<fpga::FrameWorkload>& from = tracked.empty() ? all : tracked;
  if (static_cast<int>(from.size()) <= n) return from;
  std::vector<fpga::FrameWorkload> out;
  for (int i = 0; i < n; ++i) out.push_back(from[(2 * i + 1) * from.size() / (2 * n)]);
  return out;
}

/// t_FPGA of eq. 5.1 per kernel: the hw cost model (each design's loops alone, no port or PS
/// cost) with each frame's own counts, for the calls that frame makes, at `clock_mhz`; the mean
/// over the frames.
std::map<std::string, double> isolated_fpga_ms(const Config& cfg, const std::vector<fpga::FrameWorkload>& frames,
                                               double clock_mhz) {
  std::map<std::string, double> mean;
  const double scale = 1000.0 / eval::kHwClockNs / clock_mhz;  // the cost model's ms are at kHwClockNs
  for (const fpga::FrameWorkload& f : frames) {
    eval::HwCostInputs ci;
    ci.input_width = cfg.input_width;
    ci.input_height = cfg.input_height;
    ci.ratio = cfg.compute_ratio;
    ci.volume_resolution = cfg.volume_resolution;
    for (int l = 0; l < 3; ++l) ci.icp_iterations[l] = f.icp_iterations[l];
    ci.integrate_voxels_per_frame = std::max(1.0, f.integrate_voxels);
    ci.raycast_steps_per_frame = std::max(1.0, f.raycast_steps);
    ci.raycast_brick_fetches_per_frame = std::max(1.0, f.raycast_brick_fetches);
    for (const eval::HwCostEstimate& e : eval::hw_cost_model(ci)) {
      const Kernel k = parse_kernel(e.kernel);
      const bool ran = k == Kernel::mm2m_sample || k == Kernel::bilateral_filter ||
                       (k == Kernel::integrate ? f.integrated : k == Kernel::raycast ? f.raycast : f.tracked);
      mean[e.kernel] += ran ? e.ms * scale / static_cast<double>(frames.size()) : 0.0;
    }
  }
  return mean;
}

/// Why the model's frame differs from eq. 5.1's sum for a placement: per accelerator, its time in
/// the frame against its isolated time, with what bounds it, largest differences first.
std::string explain_difference(const fpga::FullResult& r, const std::vector<fpga::OffloadKernel>& cand) {
  std::vector<std::pair<double, std::string>> lines;
  for (const fpga::FullKernelTime& k : r.kernels) {
    if (k.where != "FPGA") continue;
    for (const fpga::OffloadKernel& c : cand)
      if (k.kernel == kernel_name(c.kernel)) {
        const double d = k.ms_per_frame - c.fpga_ms;
        lines.push_back({std::abs(d), k.kernel + fmt(" %.2f ms alone,", c.fpga_ms) +
                                          fmt(" %.2f ms in the frame", k.ms_per_frame) + " (" + k.bound + ")"});
      }
  }
  std::sort(lines.rbegin(), lines.rend());
  std::string out;
  for (size_t i = 0; i < lines.size() && i < 4; ++i) out += (i ? "; " : "") + lines[i].second;
  return out.empty() ? "no kernel on the FPGA" : out;
}

/// --select on one part: eq. 5.1 and the model's optimum.
nlohmann::json report_select(const fpga::ModelOptions& mo, const MeasuredWork& work, const std::string& part_name,
                             std::string& text) {
  const fpga::Part part = part_with(mo, part_name);
  const double clock = mo.clock_mhz > 0 ? mo.clock_mhz : part.clock_mhz;
  const std::vector<fpga::FrameWorkload> on_ps = work_on_ps(work, part.ps_speed_vs_a9);
  const std::map<std::string, double> fpga_ms = isolated_fpga_ms(work.config, on_ps, clock);
  const double n = static_cast<double>(on_ps.size());
  const fpga::ResourceOptions ro = resource_options(part, work.config, mo.bilateral_radius);
  std::vector<fpga::OffloadKernel> cand;
  for (int k = 0; k < kKernelCount; ++k) {
    const Kernel kk = static_cast<Kernel>(k);
    if (!has_hw_design(kk)) continue;
    double cpu = 0;
    for (const fpga::FrameWorkload& f : on_ps) cpu += f.cpu_ms[k] / n;
    cand.push_back({kk, cpu, fpga_ms.at(kernel_name(kk)), fpga::estimate_kernel(kernel_name(kk), ro).total});
  }
  const fpga::OffloadChoice eq = fpga::select_by_equation(cand, part.budget);

  // The model's search times every fitting subset on a few frames of the run (evenly spaced
  // tracked frames); both winners are then timed on every frame.
  fpga::FullOptions fo = full_options(mo, work, part_name);
  fo.frames = search_frames(on_ps, kSearchFrames);
  fpga::OffloadChoice model = fpga::select_by_model(cand, part.budget, fo);
  fo.frames = on_ps;
  fo.on_fpga = model.on_fpga;
  model.model_ms = fpga::simulate_full(fo).mean_ms;
  fo.on_fpga = eq.on_fpga;
  const fpga::FullResult eq_run = fpga::simulate_full(fo);
  const double eq_model_ms = eq_run.mean_ms;
  double all_cpu = 0;
  for (int k = 0; k < kKernelCount; ++k)
    for (const fpga::FrameWorkload& f : on_ps) all_cpu += f.cpu_ms[k] / n;

  std::string t = "offload choice on " + part.name + fmt(" at %.0f MHz", clock) + " (" + part.device + ")\n";
  t += "  CPU times: " + work.cpu.source + fmt(", then / %.2f for this part's PS\n", part.ps_speed_vs_a9);
  t += fmt("  everything on the PS: %.1f ms per frame\n", all_cpu);
  char line[200];
  std::snprintf(line, sizeof line, "  %-17s %11s %11s %6s %6s %7s %7s\n", "kernel", "t_CPU [ms]", "t_FPGA [ms]",
                "BRAM", "DSP", "FF", "LUT");
  t += line;
  nlohmann::json cj = nlohmann::json::array();
  for (const fpga::OffloadKernel& k : cand) {
    std::snprintf(line, sizeof line, "  %-17s %11.2f %11.3f %6d %6d %7d %7d\n", kernel_name(k.kernel), k.cpu_ms,
                  k.fpga_ms, k.resources.bram18k, k.resources.dsp, k.resources.ff, k.resources.lut);
    t += line;
    cj.push_back({{"kernel", kernel_name(k.kernel)},
                  {"cpu_ms", k.cpu_ms},
                  {"fpga_ms", k.fpga_ms},
                  {"resources", resource_json(k.resources, part.budget)}});
  }
  t += "  (a) eq. 5.1, exact over " + std::to_string(eq.subsets_tried) + " subsets (" +
       std::to_string(eq.subsets_fitting) + " fit): " + fpga::describe_placement(eq.on_fpga) + "\n";
  t += fmt("      its sum %.2f ms", eq.objective_ms) + fmt(" (%.1f FPS);", 1000 / eq.objective_ms) +
       fmt(" the SoC model times that frame at %.2f ms", eq_model_ms) + fmt(" (%.1f FPS)\n", 1000 / eq_model_ms);
  t += "  (b) the SoC model's optimum over the " + std::to_string(model.subsets_fitting) + " subsets that fit (each timed on " +
       std::to_string(std::min<size_t>(kSearchFrames, on_ps.size())) + " frames): " +
       fpga::describe_placement(model.on_fpga) + "\n";
  t += fmt("      %.2f ms per frame", model.model_ms) + fmt(" (%.1f FPS);", 1000 / model.model_ms) +
       fmt(" eq. 5.1 would say %.2f ms\n", model.objective_ms);
  std::string why =
      "eq. 5.1 times each kernel by its loops alone with free PS-PL communication; the model adds each call's start "
      "on the PS (track and reduce are called per ICP iteration), the DMAs through the ports and the DRAM, and "
      "overlaps what the data allows. ";
  why += explain_difference(eq_run, cand) + "; frame time by bound:";
  for (const auto& [cls, share] : eq_run.bound_share) why += " " + cls + fmt(" %.0f %%", 100 * share);
  t += "  why they differ: " + why + "\n";
  text += t;
  return {{"part", part.name},
          {"clock_mhz", clock},
          {"cpu_times", work.cpu.source},
          {"ps_speed_vs_a9", part.ps_speed_vs_a9},
          {"all_on_cpu_ms", all_cpu},
          {"candidates", cj},
          {"equation_5_1",
           {{"placement", fpga::describe_placement(eq.on_fpga)},
            {"objective_ms", eq.objective_ms},
            {"model_ms", eq_model_ms},
            {"subsets", eq.subsets_tried},
            {"fitting", eq.subsets_fitting},
            {"resources", resource_json(eq.used, part.budget)}}},
          {"model_optimum",
           {{"placement", fpga::describe_placement(model.on_fpga)},
            {"model_ms", model.model_ms},
            {"objective_ms", model.objective_ms},
            {"fitting", model.subsets_fitting},
            {"resources", resource_json(model.used, part.budget)}}},
          {"why", why},
          {"resources_are_estimates", true}};
}

/// One frame of the full system as a Gantt chart: a row per accelerator, DMA and PS task.
void write_full_gantt(const std::string& path, const fpga::FullResult& r) {
  std::vector<io::GanttBar> bars;
  double t1 = 0;
  for (const fpga::TimedActivity& a : r.gantt) {
    // The colour says the level: the label names the kernel alone ("track", not "track L2").
    std::string label = a.task;
    const size_t lv = label.rfind(" L");
    if (lv != std::string::npos && lv + 3 == label.size()) label.resize(lv);
    bars.push_back({a.unit, label, a.level, a.start_ms, a.end_ms});
    t1 = std::max(t1, a.end_ms);
  }
  const std::string title = "hlsfusion fpga --arch full: " + r.part + fmt(" at %.0f MHz", r.clock_mhz) +
                            ", first five " + r.front_arch + ", frame " + std::to_string(r.gantt_frame) +
                            fmt(" (%.2f ms)", r.frame_ms[r.gantt_frame]);
  io::write_png_rgb8(path, io::plot_gantt(bars, {"level 0", "level 1", "level 2"}, title, "ms", 0.0, t1));
}

}  // namespace

int fpga_full_command(const FpgaOptions& o, const CLI::App& sub, const fpga::ModelOptions& mo) {
  const std::vector<std::string> names = parts_of(o.part);
  for (const std::string& p : names) fpga::part_by_name(p);  // an unknown part first
  if (!o.gantt.empty() && names.size() != 1) throw UsageError("--gantt draws one part: give --part NAME");
  const int frames = sub.count("--frames") ? o.frames : 30;
  if (frames < 1) throw UsageError("--frames must be positive");
  if (o.verify) throw UsageError("--verify checks the chapter-5 architectures: use it without --arch full / --select");
  const CpuModel cpu = cpu_model(o.cpu);  // a bad name before the run
  const MeasuredWork work =
      measure_work(o.source, {frames, o.ratio, o.volume_resolution, o.tracking_rate, o.integration_rate}, cpu);

  // The bilateral window the run filtered with, unless --bilateral says otherwise.
  fpga::ModelOptions base = mo;
  if (!sub.count("--bilateral")) base.bilateral_radius = work.config.bilateral_radius;

  nlohmann::json out = nlohmann::json::object();
  out["dataset"] = work.dataset;
  out["frames"] = work.frames.size();
  out["cpu_times"] = work.cpu.source;
  nlohmann::json per_part = nlohmann::json::array();
  std::string text;
  for (const std::string& p : names) {
    if (o.select) {
      per_part.push_back(report_select(base, work, p, text));
    } else {
      fpga::FullResult r;
      per_part.push_back(report_full(base, work, p, text, &r));
      if (!o.gantt.empty()) write_full_gantt(o.gantt, r);
    }
    text += "\n";
  }
  std::cout << text;
  out[o.select ? "select" : "full"] = per_part;
  if (!o.json.empty()) write_json(o.json, out);
  if (!o.markdown.empty()) {
    std::string md;
    for (const nlohmann::json& p : per_part) md += (o.select ? select_markdown(p) : full_markdown(p)) + "\n";
    std::ofstream out(o.markdown);
    if (!(out << md)) throw InputError(o.markdown + ": cannot write");
  }
  return 0;
}

}  // namespace hf::cli
