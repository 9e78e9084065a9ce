// The resource estimates as a Markdown table per part, beside the thesis's figures.
#include <cmath>
#include <cstdio>
#include <string>

#include "fpga/model/resources.hpp"

namespace hf {
namespace fpga {

namespace {

std::string fmt(const char* f, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string pct4(const ResourceCount& c, const ResourceBudget& b) {
  return fmt("%.0f", percent_of(c.bram18k, b.bram18k)) + " / " + fmt("%.0f", percent_of(c.dsp, b.dsp)) + " / " +
         fmt("%.0f", percent_of(c.ff, b.ff)) + " / " + fmt("%.0f", percent_of(c.lut, b.lut));
}

bool has_thesis(const ResourceEstimate& e) { return e.thesis_bram_pct >= 0; }

std::string thesis4(const ResourceEstimate& e) {
  if (!has_thesis(e)) return "—";
  return fmt("%.0f", e.thesis_bram_pct) + " / " + fmt("%.0f", e.thesis_dsp_pct) + " / " + fmt("%.0f", e.thesis_ff_pct) +
         " / " + fmt("%.0f", e.thesis_lut_pct);
}

/// The estimate's percentage as printed (rounded) minus the thesis's, in points.
std::string diff1(int count, int budget, double thesis_pct) {
  return fmt("%+.0f", std::round(percent_of(count, budget)) - thesis_pct);
}

std::string diff4(const ResourceEstimate& e, const ResourceBudget& b) {
  if (!has_thesis(e)) return "—";
  const ResourceCount& c = e.total;
  return diff1(c.bram18k, b.bram18k, e.thesis_bram_pct) + " / " + diff1(c.dsp, b.dsp, e.thesis_dsp_pct) + " / " +
         diff1(c.ff, b.ff, e.thesis_ff_pct) + " / " + diff1(c.lut, b.lut, e.thesis_lut_pct);
}

}  // namespace

std::string resource_table_markdown(const Part& p) {
  const ResourceOptions base = resource_options_for(p);
  const ResourceBudget& b = p.budget;
  // The thesis's percentages are of the xc7z020: compared on that part only.
  const bool compare = p.name == "zynq7020";
  std::string s = "Resource ESTIMATES for " + p.device + " (" + dsp_family_name(base.dsp) + "; budget " +
                  std::to_string(b.bram18k) + " BRAM18K, " + std::to_string(b.dsp) + " DSP, " + std::to_string(b.ff) +
                  " FF, " + std::to_string(b.lut) + " LUT), from the designs' sources " +
                  "(src/fpga/model/resource_designs.cpp), not from synthesis.\n\n";
  s += "| design | BRAM18K | DSP | FF | LUT | % of part (BRAM / DSP / FF / LUT) | fits | thesis % | estimate - thesis "
       "(points) |\n";
  s += "|---|---:|---:|---:|---:|---|---|---|---|\n";
  auto row = [&](const std::string& label, const ResourceEstimate& e) {
    const ResourceCount& c = e.total;
    s += "| " + label + " | " + std::to_string(c.bram18k) + " | " + std::to_string(c.dsp) + " | " +
         std::to_string(c.ff) + " | " + std::to_string(c.lut) + " | " + pct4(c, b) + " | " +
         (fits(c, b) ? "yes" : "no") + " | " + (compare ? thesis4(e) : "—") + " | " + (compare ? diff4(e, b) : "—") +
         " |\n";
  };
  ResourceCount all;
  for (const std::string& k : resource_kernel_names()) {
    if (k == "bilateral_filter") {
      for (int r = 1; r <= 2; ++r) {
        ResourceOptions o = base;
        o.bilateral_radius = r;
        const ResourceEstimate e = estimate_kernel(k, o);
        row(k + (r == 1 ? " 3x3" : " 5x5"), e);
        if (r == base.bilateral_radius) all += e.total;
      }
      continue;
    }
    const ResourceEstimate e = estimate_kernel(k, base);
    row(k, e);
    all += e.total;
  }
  ResourceEstimate sum;
  sum.total = all;
  row("all nine kernel tops (sum, bilateral 3x3)", sum);
  for (const std::string& a : resource_architecture_names())
    row(a + " (first five, bilateral 3x3)", estimate_architecture(a, base));
  s += "\nThesis figures: table 4.2 (Vivado HLS's per-kernel estimates; bilateral_filter is its 5x5) and table 5.4 "
       "(the implemented architectures, bilateral 3x3), in % of the xc7z020. The thesis notes that real totals came "
       "out about 35 % below the sum of per-kernel estimates (resource sharing); these estimates model no sharing "
       "across operators beyond what each design's source states, no pipeline-balancing registers, and take the "
       "assumed IP figures of docs/fpga.md.\n";
  return s;
}

}  // namespace fpga
}  // namespace hf
