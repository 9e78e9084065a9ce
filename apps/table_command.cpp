// `hlsfusion table`: a Markdown table of several runs' summary.json files, for README and
// docs/RESULTS.md (scripts/results.sh regenerates both from scratch).
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "hlsfusion/kernels.hpp"

namespace hf::cli {

void add_table_command(CLI::App& app, TableOptions& o) {
  app.add_option("runs", o.runs, "Output directories of `hlsfusion run` (each holds summary.json)")->required();
  app.add_flag("--kernels", o.kernels, "Print mean ms per frame of every kernel instead (one column per run)");
}

namespace {

nlohmann::json load_summary(const std::string& dir) {
  const std::string path = dir + "/summary.json";
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (is it an `hlsfusion run --out` directory?)");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("config") || !j.contains("kernel_ms"))
    throw InputError(path + ": not an hlsfusion summary");
  return j;
}

int kernel_table(const TableOptions& o) {
  std::vector<nlohmann::json> runs;
  for (const std::string& dir : o.runs) runs.push_back(load_summary(dir));
  std::printf("| kernel |");
  for (const std::string& dir : o.runs) std::printf(" %s |", dir.c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i < o.runs.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (int k = 0; k < kKernelCount; ++k) {
    const char* name = kernel_name(static_cast<Kernel>(k));
    std::printf("| %s |", name);
    for (const auto& j : runs) std::printf(" %.2f |", j["kernel_ms"].value(name, 0.0));
    std::printf("\n");
  }
  std::printf("| **frame (mean)** |");
  for (const auto& j : runs) std::printf(" **%.1f** |", j.value("mean_frame_ms", 0.0));
  std::printf("\n");
  return 0;
}

}  // namespace

int table_command(const TableOptions& o) {
  if (o.kernels) return kernel_table(o);
  std::printf("| run | frames | tracked | integrated | compute size | volume | rates (track/integrate) | ATE rmse [m] | ATE max [m] | recon mean [m] | FPS |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& dir : o.runs) {
    const nlohmann::json j = load_summary(dir);
    const auto& c = j["config"];
    auto num = [&](const char* k, const char* fmt) {
      char buf[64] = "n/a";
      if (j.contains(k)) std::snprintf(buf, sizeof buf, fmt, j[k].get<double>());
      return std::string(buf);
    };
    const int w = c["input_width"].get<int>() / c["compute_ratio"].get<int>();
    const int h = c["input_height"].get<int>() / c["compute_ratio"].get<int>();
    std::printf("| %s | %d | %d | %d | %dx%d | %d^3 / %.1f m | %d/%d | %s | %s | %s | %s |\n", dir.c_str(),
                j["frames"].get<int>(), j["tracked_frames"].get<int>(), j["integrated_frames"].get<int>(), w, h,
                c["volume_resolution"].get<int>(), c["volume_size_m"].get<double>(), c["tracking_rate"].get<int>(),
                c["integration_rate"].get<int>(), num("ate_rmse_m", "%.4f").c_str(), num("ate_max_m", "%.4f").c_str(),
                num("recon_mean_abs_m", "%.4f").c_str(), num("fps", "%.1f").c_str());
  }
  return 0;
}

}  // namespace hf::cli
