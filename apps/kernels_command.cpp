// `hlsfusion kernels`: what the hw schedule's designs cost in accuracy, kernel by kernel
// (--accuracy, the thesis's table 4.1 with our error beside it) and inside the SLAM loop
// (--end-to-end).
#include <cstdio>
#include <fstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "hlsfusion/types.hpp"
#include "kernel_accuracy.hpp"
#include "kernel_end_to_end.hpp"
#include "source.hpp"

namespace hf::cli {

void add_kernels_command(CLI::App& app, KernelsOptions& o) {
  add_source_options(app, o.source);
  app.add_flag("--accuracy", o.accuracy, "Each hw kernel against ref on real frames (table 4.1) with the cost model");
  app.add_flag("--end-to-end", o.end_to_end, "ATE and reconstruction error with each hw kernel swapped in, and all");
  app.add_option("--frames", o.frames, "Pipeline frames (default: 120 for --accuracy, 200 for --end-to-end)");
  app.add_option("--ratio", o.ratio, "Compute size = input / ratio (1, 2, 4, 8; default 2)");
  app.add_option("--volume-resolution", o.volume_resolution, "Voxels per volume side (default 256)");
  app.add_option("--tracking-rate", o.tracking_rate, "Track every Nth frame (default 2)");
  app.add_option("--integration-rate", o.integration_rate, "Integrate every Nth frame (default 2)");
  app.add_option("--samples", o.samples, "--accuracy: frames compared kernel by kernel")->capture_default_str();
  app.add_option("--kernels", o.kernels, "--end-to-end: comma-separated kernels to swap (default: each, and all)");
  app.add_option("--json", o.json, "Write the numbers as JSON");
  app.add_option("--markdown", o.markdown, "Write the table as Markdown (docs/RESULTS.md)");
}

Config kernels_config(const KernelsOptions& o, const io::DatasetInfo& info) {
  Config cfg;
  apply_dataset(cfg, info);
  if (info.suggested_init_pose) cfg.init_pose = *info.suggested_init_pose;
  if (o.ratio) cfg.compute_ratio = o.ratio;
  if (o.volume_resolution) cfg.volume_resolution = o.volume_resolution;
  if (o.tracking_rate) cfg.tracking_rate = o.tracking_rate;
  if (o.integration_rate) cfg.integration_rate = o.integration_rate;
  cfg.validate();
  return cfg;
}

int kernels_command(const KernelsOptions& o, const CLI::App& sub) {
  if (o.accuracy == o.end_to_end) throw UsageError("kernels: give exactly one of --accuracy and --end-to-end");
  if (sub.count("--frames") && o.frames <= 0) throw UsageError("--frames must be positive");
  std::string markdown;
  const nlohmann::json j = o.accuracy ? run_kernel_accuracy(o, markdown) : run_kernel_end_to_end(o, markdown);
  if (!o.json.empty()) write_json(o.json, j);
  if (!o.markdown.empty()) {
    std::ofstream out(o.markdown);
    if (!(out << markdown)) throw InputError(o.markdown + ": cannot write");
  }
  return 0;
}

}  // namespace hf::cli
