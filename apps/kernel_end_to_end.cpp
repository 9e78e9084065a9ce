// `hlsfusion kernels --end-to-end` (kernel_end_to_end.hpp).
#include "kernel_end_to_end.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli_common.hpp"
#include "hlsfusion/pipeline.hpp"
#include "run_report.hpp"
#include "source.hpp"

namespace hf::cli {

namespace {

/// The kernels that have a hw design (update_pose and check_pose run on the CPU).
constexpr Kernel kHwKernels[] = {Kernel::mm2m_sample, Kernel::bilateral_filter, Kernel::half_sample,
                                 Kernel::depth2vertex, Kernel::vertex2normal,   Kernel::track,
                                 Kernel::reduce,       Kernel::integrate,       Kernel::raycast};

struct E2eRun {
  std::string name;
  RunStats stats;
  RunReport report;
};

E2eRun run_one(const std::string& name, const ScheduleTable& table, const Config& cfg,
               const std::vector<DepthFrame>& frames, const io::DatasetInfo& info, io::Dataset& data) {
  E2eRun r;
  r.name = name;
  Pipeline p(cfg, table);
  Progress progress(frames.size(), true);
  for (size_t i = 0; i < frames.size(); ++i) {
    const FrameResult fr = p.process(frames[i]);
    if (!fr.pose.allFinite()) throw std::runtime_error(name + ": non-finite pose at frame " + std::to_string(i));
    r.stats.add(fr, frames[i].timestamp_s, i);
    progress.update(i + 1, name + ", tracked " + std::to_string(r.stats.tracked));
  }
  progress.finish();
  r.report = make_report(p, r.stats, info, data, name, /*skip_mesh=*/false, /*verbose=*/false);
  return r;
}

double get(const nlohmann::json& j, const char* key) { return j.contains(key) ? j[key].get<double>() : NAN; }

}  // namespace

nlohmann::json run_kernel_end_to_end(const KernelsOptions& o, std::string& markdown) {
  SourceOptions src = o.source;
  if (src.dataset.empty()) src.synthetic = true;
  auto data = open_source(src);
  const io::DatasetInfo& info = data->info();
  if (info.ground_truth.empty()) throw InputError(info.path + ": --end-to-end needs a ground-truth trajectory");
  const Config cfg = kernels_config(o, info);
  const size_t n = std::min<size_t>(o.frames > 0 ? size_t(o.frames) : 200, data->size());
  if (n < 5) throw UsageError("--end-to-end needs at least 5 frames");

  // Which swaps to run: the nine hw kernels and `all`, or the subset asked for.
  std::vector<std::string> names;
  if (o.kernels.empty()) {
    for (Kernel k : kHwKernels) names.push_back(kernel_name(k));
    names.push_back("all");
  } else {
    std::stringstream ss(o.kernels);
    for (std::string k; std::getline(ss, k, ',');) {
      if (k != "all") {
        const Kernel kk = parse_kernel(k);
        if (kk == Kernel::update_pose || kk == Kernel::check_pose)
          throw UsageError(k + " runs on the CPU in every schedule; it has no hw design to swap in");
      }
      names.push_back(k);
    }
  }

  std::fprintf(stderr, "kernels --end-to-end: loading %zu frames of %s\n", n, info.path.c_str());
  std::vector<DepthFrame> frames;
  for (size_t i = 0; i < n; ++i) frames.push_back(data->frame(i));

  const E2eRun base = run_one("ref", ScheduleTable(Schedule::ref), cfg, frames, info, *data);
  const nlohmann::json& bs = base.report.summary;
  const double ref_ate = get(bs, "ate_rmse_m"), ref_recon = get(bs, "recon_mean_abs_m");

  nlohmann::json j = nlohmann::json::object();
  std::ostringstream md;
  md << "| hw kernel(s) | ATE rmse [mm] | ref ATE [mm] | ATE change | tracked | ref tracked "
        "| recon mean abs [mm] | ref recon [mm] | ms/frame | ref ms/frame | time vs ref |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::printf("%-17s %9s %9s %8s %8s %8s %10s %10s %9s %9s\n", "hw", "ate_mm", "ref_mm", "change", "tracked",
              "ref_trk", "recon_mm", "ref_rec", "ms/frame", "ref_ms");
  for (const std::string& name : names) {
    ScheduleTable table(Schedule::ref);
    if (name == "all") {
      for (Kernel k : kHwKernels) table[k] = Schedule::hw;
    } else {
      table[parse_kernel(name)] = Schedule::hw;
    }
    const E2eRun r = run_one(name == "all" ? "all hw" : name + " hw", table, cfg, frames, info, *data);
    const nlohmann::json& s = r.report.summary;
    const double ate = get(s, "ate_rmse_m"), recon = get(s, "recon_mean_abs_m");
    const double change = 100.0 * (ate - ref_ate) / ref_ate;
    nlohmann::json k;
    k["ate_rmse_m"] = ate;
    k["ref_ate_rmse_m"] = ref_ate;
    k["ate_change_pct"] = change;
    k["tracked_frames"] = r.stats.tracked;
    k["ref_tracked_frames"] = base.stats.tracked;
    k["recon_mean_abs_m"] = recon;
    k["ref_recon_mean_abs_m"] = ref_recon;
    k["recon_completeness"] = get(s, "recon_completeness");
    k["ref_recon_completeness"] = get(bs, "recon_completeness");
    k["mean_frame_ms"] = get(s, "mean_frame_ms");
    k["ref_mean_frame_ms"] = get(bs, "mean_frame_ms");
    k["time_vs_ref"] = get(s, "mean_frame_ms") / get(bs, "mean_frame_ms");
    k["meets_target"] = std::fabs(change) < 10.0 && r.stats.tracked >= base.stats.tracked;
    j[name] = k;
    std::printf("%-17s %9.3f %9.3f %7.2f%% %8zu %8zu %10.3f %10.3f %9.1f %9.1f\n", name.c_str(), 1e3 * ate,
                1e3 * ref_ate, change, r.stats.tracked, base.stats.tracked, 1e3 * recon, 1e3 * ref_recon,
                get(s, "mean_frame_ms"), get(bs, "mean_frame_ms"));
    std::fflush(stdout);
    char row[512];
    std::snprintf(row, sizeof row, "| %s | %.3f | %.3f | %+.2f %% | %zu | %zu | %.3f | %.3f | %.1f | %.1f | %.2fx |\n",
                  name.c_str(), 1e3 * ate, 1e3 * ref_ate, change, r.stats.tracked, base.stats.tracked, 1e3 * recon,
                  1e3 * ref_recon, get(s, "mean_frame_ms"), get(bs, "mean_frame_ms"),
                  get(s, "mean_frame_ms") / get(bs, "mean_frame_ms"));
    md << row;
  }
  j["_meta"] = {{"dataset", info.path}, {"frames", n}, {"config", cfg}, {"baseline", "every kernel ref"}};
  markdown = md.str();
  return j;
}

}  // namespace hf::cli
