// Markdown of `hlsfusion fpga --arch full` / `--select` from their JSON (docs/fpga_results.md).
#include <cstdio>
#include <string>

#include "fpga_report.hpp"

namespace hf::cli {

namespace {

std::string res_cell(const nlohmann::json& r, const char* key) {
  return r.is_object() && r.contains(key) ? std::to_string(r[key].get<int>()) : "-";
}

}  // namespace

std::string full_markdown(const nlohmann::json& p) {
  std::string md = "### " + p["part"].get<std::string>() + fmt(" at %.0f MHz", p["clock_mhz"].get<double>()) + "\n\n";
  md += "First five as " + p["front_architecture"].get<std::string>() + " (the chapter-5 architecture with the shortest frame on this part). " +
        fmt("Frame: mean **%.2f ms**", p["mean_frame_ms"].get<double>()) + fmt(", p90 %.2f ms", p["p90_frame_ms"].get<double>()) +
        fmt(", **%.1f FPS**", p["fps"].get<double>()) + " over " + std::to_string(p["frames"].get<int>()) + " frames (" +
        std::to_string(p["tracked_frames"].get<int>()) + " tracked, " + std::to_string(p["integrated_frames"].get<int>()) +
        " integrated; tracking rate " + std::to_string(p["tracking_rate"].get<int>()) + ", integration rate " +
        std::to_string(p["integration_rate"].get<int>()) + "). Bottleneck: " + p["bottleneck"].get<std::string>() +
        fmt(". DRAM traffic %.0f MB/s.", p["ddr_mb_s"].get<double>()) + "\n\n";
  md += "| kernel | where | ms / frame | share | calls / frame | BRAM18K | DSP | FF | LUT | bound |\n";
  md += "|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& k : p["kernels"]) {
    const nlohmann::json r = k.contains("resources") ? k["resources"] : nlohmann::json();
    md += "| " + k["kernel"].get<std::string>() + " | " + k["where"].get<std::string>() + " | " +
          fmt("%.3f", k["ms_per_frame"].get<double>()) + " | " + fmt("%.1f %%", 100 * k["share"].get<double>()) + " | " +
          fmt("%.1f", k["calls_per_frame"].get<double>()) + " | " + res_cell(r, "bram18k") + " | " + res_cell(r, "dsp") +
          " | " + res_cell(r, "ff") + " | " + res_cell(r, "lut") + " | " + k["bound"].get<std::string>() + " |\n";
  }
  const nlohmann::json& t = p["resources"];
  md += "| **total on the part (estimate)** | | | | | " + res_cell(t, "bram18k") + " | " + res_cell(t, "dsp") + " | " +
        res_cell(t, "ff") + " | " + res_cell(t, "lut") + " | " + (t["fits"].get<bool>() ? "fits" : "**does not fit**") +
        " |\n\nTime by what bounds it:";
  for (const auto& [cls, share] : p["time_by_bound"].items()) md += " " + cls + fmt(" %.0f %%;", 100 * share.get<double>());
  md += "\n";
  return md;
}

std::string select_markdown(const nlohmann::json& p) {
  std::string md = "### " + p["part"].get<std::string>() + fmt(" at %.0f MHz", p["clock_mhz"].get<double>()) + "\n\n";
  md += "CPU times: " + p["cpu_times"].get<std::string>() + fmt(", divided by %.2f for this part's PS. ", p["ps_speed_vs_a9"].get<double>()) +
        fmt("Everything on the PS: %.1f ms per frame.", p["all_on_cpu_ms"].get<double>()) + "\n\n";
  md += "| kernel | t_CPU [ms] | t_FPGA alone [ms] | BRAM18K | DSP | FF | LUT |\n|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& c : p["candidates"])
    md += "| " + c["kernel"].get<std::string>() + " | " + fmt("%.2f", c["cpu_ms"].get<double>()) + " | " +
          fmt("%.3f", c["fpga_ms"].get<double>()) + " | " + res_cell(c["resources"], "bram18k") + " | " +
          res_cell(c["resources"], "dsp") + " | " + res_cell(c["resources"], "ff") + " | " + res_cell(c["resources"], "lut") + " |\n";
  const nlohmann::json& a = p["equation_5_1"];
  const nlohmann::json& b = p["model_optimum"];
  md += "\n| choice | placement | eq. 5.1 sum [ms] | SoC model [ms] | FPS (model) |\n|---|---|---:|---:|---:|\n";
  md += "| (a) eq. 5.1, exact over " + std::to_string(a["subsets"].get<int>()) + " subsets (" +
        std::to_string(a["fitting"].get<int>()) + " fit) | " + a["placement"].get<std::string>() + " | " +
        fmt("%.2f", a["objective_ms"].get<double>()) + " | " + fmt("%.2f", a["model_ms"].get<double>()) + " | " +
        fmt("%.1f", 1000 / a["model_ms"].get<double>()) + " |\n";
  md += "| (b) the SoC model's optimum | " + b["placement"].get<std::string>() + " | " +
        fmt("%.2f", b["objective_ms"].get<double>()) + " | " + fmt("%.2f", b["model_ms"].get<double>()) + " | " +
        fmt("%.1f", 1000 / b["model_ms"].get<double>()) + " |\n\n";
  md += "Why they differ, for (a)'s placement: " + p["why"].get<std::string>() + "\n";
  return md;
}

}  // namespace hf::cli
