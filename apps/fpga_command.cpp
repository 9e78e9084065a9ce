// `hlsfusion fpga`: the chapter-5 architectures on the timed SoC model (src/fpga/model), and
// with --verify their C-simulation against the per-kernel hw schedule on real frames.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "fpga/arch/architectures.hpp"
#include "fpga/model/part.hpp"
#include "fpga/model/resources.hpp"
#include "fpga/model/soc_model.hpp"
#include "fpga_report.hpp"
#include "hlsfusion/types.hpp"
#include "source.hpp"

namespace hf::cli {

void add_fpga_command(CLI::App& app, FpgaOptions& o) {
  add_source_options(app, o.source);
  app.add_option("--arch", o.arch,
                 "coexistence, block, hls, hybrid, all (the hybrid with 2 and 4 ports), or full (the whole frame, "
                 "with the work a run of --synthetic / --dataset measures)")
      ->capture_default_str();
  app.add_option("--part", o.part, "zynq7020 (ZedBoard, the thesis's) or zu9eg (ZCU102); all: both (--arch full, --select)")
      ->capture_default_str();
  app.add_flag("--select", o.select,
               "Offload choice: eq. 5.1's optimum and the SoC model's over every subset of the nine kernels that fits");
  app.add_flag("--resources", o.resources,
               "Print the resource estimates (BRAM18K, DSP, FF, LUT) of each kernel's design and each architecture "
               "for --part (all: both), beside the thesis's tables 4.2 and 5.4");
  app.add_option("--cpu", o.cpu,
                 "--arch full / --select: kernels on the CPU timed as a9 (ref here, scaled per kernel by thesis "
                 "table 3.1), ref or fast (as measured here)")
      ->capture_default_str();
  app.add_option("--part-param", o.part_parameters,
                 "What if: NAME=VALUE changes one part parameter (e.g. ddr.mixed=0.65, dma_outstanding=2); repeatable");
  app.add_flag("--ps-program-order", o.ps_program_order,
               "What if: the PS issues pipelined frames' calls in one program order, blocking on each until ready "
               "(default: frames released on the plan, any ready call starts)");
  app.add_option("--clock-mhz", o.clock_mhz, "Fabric clock (default: the part's: 100 zynq7020, 300 zu9eg)");
  app.add_option("--bilateral", o.bilateral, "Bilateral window, 3x3 (when all five share a chip) or 5x5 (--arch full / --select: default the run's)")
      ->capture_default_str();
  app.add_option("--hybrid-ports", o.hybrid_ports, "hybrid: DMAs / ports for the 256-bit element (2 or 4)")
      ->capture_default_str();
  app.add_option("--frames", o.frames,
                 "Frames the timed model runs back to back (steady state: 1 .. N-2); --arch full / --select: frames "
                 "of the sequence measured and modelled (default 30)")
      ->capture_default_str();
  app.add_option("--verify-frames", o.verify_frames, "--verify: frames C-simulated")->capture_default_str();
  app.add_option("--ratio", o.ratio, "mm2m_sample's ratio, sensor / compute size (1, 2, 4, 8)")->capture_default_str();
  app.add_option("--volume-resolution", o.volume_resolution, "--arch full / --select: voxels per side (default: run's)");
  app.add_option("--tracking-rate", o.tracking_rate, "--arch full / --select: track every Nth frame (default: run's)");
  app.add_option("--integration-rate", o.integration_rate,
                 "--arch full / --select: integrate every Nth frame (default: run's)");
  app.add_flag("--verify", o.verify,
               "C-simulate each architecture on --synthetic or --dataset frames against the per-kernel hw schedule");
  app.add_option("--json", o.json, "Write the figures as JSON");
  app.add_option("--gantt", o.gantt, "Draw the schedule of the first three frames as a PNG (one --arch; --arch full: one whole frame, one --part)");
  app.add_option("--markdown", o.markdown, "Write the model-vs-thesis tables as Markdown (docs/fpga_results.md)");
}

/// --arch full and --select (fpga_full.cpp).
int fpga_full_command(const FpgaOptions& o, const CLI::App& sub, const fpga::ModelOptions& mo);  // fpga_full.cpp

namespace {

/// One architecture to model: the hybrid comes with its port count.
struct Variant {
  fpga::Arch arch;
  int hybrid_ports;
};

/// --arch NAME, or all: the thesis's three and the hybrid with 2 and 4 ports.
std::vector<Variant> variants_of(const FpgaOptions& o) {
  if (o.arch == "all")
    return {{fpga::Arch::coexistence, 2}, {fpga::Arch::block, 2}, {fpga::Arch::hls, 2}, {fpga::Arch::hybrid, 2},
            {fpga::Arch::hybrid, 4}};
  return {{fpga::parse_arch(o.arch), o.hybrid_ports}};
}

int bilateral_radius_of(const std::string& s) {
  if (s == "3x3") return 1;
  if (s == "5x5") return 2;
  throw UsageError("--bilateral must be 3x3 or 5x5 (got '" + s + "')");
}

/// --verify: each frame through every variant and through the per-kernel hw schedule.
std::vector<fpga::VerifyCounts> verify(const FpgaOptions& o, const std::vector<Variant>& variants,
                                       fpga::ModelOptions& mo) {
  auto data = open_source(o.source);
  const io::DatasetInfo& info = data->info();
  mo.sensor_width = info.width;
  mo.sensor_height = info.height;
  const size_t frames = std::min<size_t>(static_cast<size_t>(o.verify_frames), data->size());
  std::vector<fpga::VerifyCounts> counts(variants.size());
  Progress progress(frames, true);
  for (size_t i = 0; i < frames; ++i) {
    const DepthFrame frame = data->frame(i);
    fpga::PreprocessParams p;
    p.mm2m.ratio = o.ratio;
    p.mm2m.units_per_metre = frame.units_per_metre;
    p.bilateral.radius = mo.bilateral_radius;
    p.K = info.camera.scaled(static_cast<float>(o.ratio));
    fpga::SevenOutputs reference, out;
    fpga::run_per_kernel_hw(reference, frame.depth, p);
    for (size_t v = 0; v < variants.size(); ++v) {
      p.hybrid_ports = variants[v].hybrid_ports;
      fpga::run_architecture(out, variants[v].arch, frame.depth, p);
      fpga::compare_outputs(counts[v], out, reference);
    }
    progress.update(i + 1, "frames C-simulated");
  }
  progress.finish();
  return counts;
}

}  // namespace

int fpga_command(const FpgaOptions& o, const CLI::App& sub) {
  if (o.resources) {
    std::string md;
    for (const fpga::Part& p : fpga::parts())
      if (o.part == "all" || o.part == p.name) md += fpga::resource_table_markdown(p) + "\n";
    if (md.empty()) fpga::part_by_name(o.part);  // names the known parts
    std::cout << md;
    if (!o.markdown.empty()) {
      std::ofstream out(o.markdown);
      if (!(out << md)) throw InputError(o.markdown + ": cannot write");
    }
    return 0;
  }
  const bool whole_frame = o.arch == "full" || o.select;
  if (o.select && o.arch != "all" && o.arch != "full") throw UsageError("--select chooses the placement itself: drop --arch");
  const std::vector<Variant> variants = whole_frame ? std::vector<Variant>{} : variants_of(o);
  if (!(whole_frame && o.part == "all")) fpga::part_by_name(o.part);  // an unknown part first
  if (!whole_frame && !o.gantt.empty() && variants.size() != 1)
    throw UsageError("--gantt draws one architecture: give --arch NAME");
  if (!whole_frame && o.frames < 3) throw UsageError("--frames must be at least 3 (the steady state is frames 1 .. N-2)");
  if (o.verify_frames < 1) throw UsageError("--verify-frames must be positive");
  if (!whole_frame && !o.verify && (o.source.synthetic || !o.source.dataset.empty()))
    throw UsageError("--synthetic / --dataset are the frames of --verify: add --verify");
  fpga::ModelOptions mo;
  mo.part = o.part;
  mo.clock_mhz = o.clock_mhz;
  mo.bilateral_radius = bilateral_radius_of(o.bilateral);
  mo.frames = o.frames;
  mo.ratio = o.ratio;
  mo.ps_program_order = o.ps_program_order;
  for (const std::string& kv : o.part_parameters) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) throw UsageError("--part-param wants NAME=VALUE (got '" + kv + "')");
    mo.part_parameters.push_back({kv.substr(0, eq), parse_numbers(kv.substr(eq + 1), 1, "--part-param " + kv)[0]});
  }
  for (const fpga::Part& p : fpga::parts()) {  // a bad name or value is a usage error before anything runs
    fpga::Part check = p;
    for (const auto& [name, value] : mo.part_parameters) check = fpga::with_parameter(check, name, value);
  }
  if (whole_frame) return fpga_full_command(o, sub, mo);

  std::vector<fpga::VerifyCounts> checked;
  if (o.verify) checked = verify(o, variants, mo);

  nlohmann::json all = nlohmann::json::array();
  std::vector<std::pair<fpga::ModelOptions, fpga::ModelResult>> results;
  int failures = 0;
  for (size_t v = 0; v < variants.size(); ++v) {
    mo.arch = variants[v].arch;
    mo.hybrid_ports = variants[v].hybrid_ports;
    const fpga::ModelResult r = fpga::simulate(mo);
    std::string text = fpga_text_report(mo, r);
    nlohmann::json j = fpga_json(mo, r);
    if (o.verify) {
      const fpga::VerifyCounts& c = checked[v];
      j["verify"] = {{"frames", c.frames}, {"elements", c.elements}, {"mismatches", c.mismatches}};
      char line[160];
      std::snprintf(line, sizeof line,
                    "  verify: %d frames, %llu elements, %llu mismatches against the per-kernel hw schedule\n", c.frames,
                    static_cast<unsigned long long>(c.elements), static_cast<unsigned long long>(c.mismatches));
      text += line;
      if (c.mismatches != 0) ++failures;
    }
    std::cout << text << "\n";
    all.push_back(j);
    results.push_back({mo, r});
    if (!o.gantt.empty()) write_fpga_gantt(o.gantt, r, std::min(3, o.frames));
  }
  if (!o.json.empty()) write_json(o.json, variants.size() == 1 ? all[0] : nlohmann::json{{"architectures", all}});
  if (!o.markdown.empty()) {
    std::ofstream out(o.markdown);
    if (!(out << fpga_markdown(results, checked))) throw InputError(o.markdown + ": cannot write");
  }
  if (failures) {
    std::fprintf(stderr, "hlsfusion fpga: %d architecture(s) differ from the per-kernel hw schedule\n", failures);
    return 1;
  }
  return 0;
}

}  // namespace hf::cli
