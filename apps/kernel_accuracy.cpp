// `hlsfusion kernels --accuracy` (kernel_accuracy.hpp). A fast pipeline runs the sequence to give
// real states (model maps, poses, a volume built from real frames); at `samples` frames spread
// over it, each hw kernel and its ref get identical inputs computed by ref, and their outputs are
// compared with the thesis's statistic (src/eval/kernel_error.hpp).
#include "kernel_accuracy.hpp"

#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "cli_common.hpp"
#include "eval/hw_cost_model.hpp"
#include "eval/kernel_error.hpp"
#include "hlsfusion/pipeline.hpp"
#include "hlsfusion/hw_context.hpp"
#include "hlsfusion/kernels.hpp"
#include "source.hpp"
#include "thesis_table.hpp"

namespace hf::cli {

namespace {

/// Statistics of one kernel summed over samples and levels, and the time each schedule took.
struct KernelTally {
  eval::KernelError err;
  double ref_ms = 0, hw_ms = 0;
  int calls = 0;
  void add(const eval::KernelError& e) { eval::merge(err, e); }
};

double time_ms(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// Runs ref and hw of one kernel on the same inputs (each call writes its own outputs), times
/// both and adds the comparison.
void compare(KernelTally& t, const std::function<void()>& ref, const std::function<void()>& hw,
             const std::function<eval::KernelError()>& cmp) {
  t.ref_ms += time_ms(ref);
  t.hw_ms += time_ms(hw);
  ++t.calls;
  t.add(cmp());
}

std::vector<size_t> sample_frames(size_t n, int samples) {
  // The first raycast is at frame 3: model maps exist from frame 4 on.
  std::vector<size_t> v;
  if (n < 5) return v;
  for (int s = 0; s < samples; ++s) v.push_back(4 + (n - 5) * (s + 1) / samples);
  return v;
}

}  // namespace

nlohmann::json run_kernel_accuracy(const KernelsOptions& o, std::string& markdown) {
  SourceOptions src = o.source;
  if (src.dataset.empty()) src.synthetic = true;
  auto data = open_source(src);
  const io::DatasetInfo& info = data->info();
  const Config cfg = kernels_config(o, info);
  const size_t n = std::min<size_t>(o.frames > 0 ? size_t(o.frames) : 120, data->size());
  if (o.samples < 1) throw UsageError("--samples must be positive");
  const std::vector<size_t> samples = sample_frames(n, o.samples);
  if (samples.empty()) throw InputError(info.path + ": --accuracy needs at least 5 frames");

  Pipeline pipe(cfg, ScheduleTable(Schedule::fast));
  const Intrinsics K = cfg.camera.scaled(static_cast<float>(cfg.compute_ratio));
  std::map<std::string, KernelTally> tally;
  // The designs run in a context of their own: its counts are this comparison's alone (the
  // pipeline, on fast, has its own).
  hw::HwContext hwc;
  size_t next = 0;
  Progress progress(n, true);
  for (size_t i = 0; i < n; ++i) {
    const DepthFrame frame = data->frame(i);
    if (next < samples.size() && samples[next] == i) {
      ++next;
      // The state the pipeline tracks frame i against, then the frame's own inputs by ref.
      const Pose prior = pipe.pose();
      const Pose model_pose = pipe.model_pose();
      const Image<Vec3f> model_v = pipe.model_vertex(), model_n = pipe.model_normal();
      const Volume before = pipe.volume();

      Image<float> mm_ref, mm_hw;
      const Mm2mParams mp{cfg.compute_ratio, frame.units_per_metre};
      compare(
          tally["mm2m_sample"], [&] { mm2m_sample(mm_ref, frame.depth, mp); },
          [&] { mm2m_sample(mm_hw, frame.depth, mp, Schedule::hw, &hwc); },
          [&] { return eval::compare_depth(mm_ref, mm_hw); });

      Image<float> bf_ref, bf_hw;
      const BilateralParams bp{cfg.bilateral_radius, cfg.bilateral_gaussian_delta, cfg.bilateral_e_delta_m};
      compare(
          tally["bilateral_filter"], [&] { bilateral_filter(bf_ref, mm_ref, bp); },
          [&] { bilateral_filter(bf_hw, mm_ref, bp, Schedule::hw, &hwc); },
          [&] { return eval::compare_depth(bf_ref, bf_hw); });

      std::array<Image<float>, 3> pyr;
      pyr[0] = bf_ref;
      for (int l = 1; l < 3; ++l) {
        Image<float> hs_hw;
        const HalfSampleParams hp{cfg.bilateral_e_delta_m};
        compare(
            tally["half_sample"], [&] { half_sample(pyr[l], pyr[l - 1], hp); },
            [&] { half_sample(hs_hw, pyr[l - 1], hp, Schedule::hw, &hwc); },
            [&] { return eval::compare_depth(pyr[l], hs_hw); });
      }
      std::array<Image<Vec3f>, 3> vert, norm;
      for (int l = 0; l < 3; ++l) {
        Image<Vec3f> v_hw, n_hw;
        const Intrinsics Kl = K.level(l);
        compare(
            tally["depth2vertex"], [&] { depth2vertex(vert[l], pyr[l], Kl); },
            [&] { depth2vertex(v_hw, pyr[l], Kl, Schedule::hw, &hwc); },
            [&] { return eval::compare_vertex(vert[l], v_hw); });
        compare(
            tally["vertex2normal"], [&] { vertex2normal(norm[l], vert[l]); },
            [&] { vertex2normal(n_hw, vert[l], Schedule::hw, &hwc); },
            [&] { return eval::compare_normal(norm[l], n_hw); });
      }

      Image<TrackData> tr_ref, tr_hw;
      const TrackParams tp{cfg.dist_threshold_m, cfg.normal_threshold};
      compare(
          tally["track"], [&] { track(tr_ref, vert[0], norm[0], model_v, model_n, prior, model_pose, K, tp); },
          [&] { track(tr_hw, vert[0], norm[0], model_v, model_n, prior, model_pose, K, tp, Schedule::hw, &hwc); },
          [&] { return eval::compare_track(tr_ref, tr_hw); });
      ReduceSums rs_ref, rs_hw;
      compare(
          tally["reduce"], [&] { reduce(rs_ref, tr_ref); }, [&] { reduce(rs_hw, tr_ref, Schedule::hw, &hwc); },
          [&] { return eval::compare_reduce(rs_ref, rs_hw); });

      // Integrate and raycast from the pose the pipeline settles on for this frame.
      pipe.process(frame);
      const Pose pose = pipe.pose();
      Volume vol_ref = before, vol_hw = before;
      const IntegrateParams ip{cfg.mu_m, cfg.max_weight};
      compare(
          tally["integrate"], [&] { integrate(vol_ref, mm_ref, K, pose, ip); },
          [&] { integrate(vol_hw, mm_ref, K, pose, ip, Schedule::hw, &hwc); },
          [&] { return eval::compare_volume_update(before, vol_ref, vol_hw); });
      Image<Vec3f> rv_ref, rn_ref, rv_hw, rn_hw;
      const RaycastParams rp{cfg.mu_m, cfg.near_plane_m, cfg.far_plane_m};
      const int w = cfg.compute_width(), h = cfg.compute_height();
      compare(
          tally["raycast"], [&] { raycast(rv_ref, rn_ref, w, h, vol_ref, K, pose, rp); },
          [&] { raycast(rv_hw, rn_hw, w, h, vol_ref, K, pose, rp, Schedule::hw, &hwc); },
          [&] { return eval::compare_vertex(rv_ref, rv_hw); });
      tally["raycast_normal"].add(eval::compare_normal(rn_ref, rn_hw));
    } else {
      pipe.process(frame);
    }
    progress.update(i + 1, "compared " + std::to_string(next) + " of " + std::to_string(samples.size()) + " frames");
  }
  progress.finish();

  // The cost model at this configuration, with the data-dependent figures C-simulation counted.
  eval::HwCostInputs ci;
  ci.input_width = cfg.input_width;
  ci.input_height = cfg.input_height;
  ci.ratio = cfg.compute_ratio;
  for (int l = 0; l < 3; ++l) ci.icp_iterations[l] = cfg.pyramid_iterations[l];
  ci.volume_resolution = cfg.volume_resolution;
  const hw::HwCounters& c = hwc.counters;
  const double ns = double(samples.size());
  ci.integrate_voxels_per_frame = double(c.integrate_voxels) / ns;
  ci.raycast_steps_per_frame = double(c.raycast_steps) / ns;
  ci.raycast_brick_fetches_per_frame = double(c.raycast_brick_fetches) / ns;
  std::map<std::string, eval::HwCostEstimate> cost;
  for (const auto& e : eval::hw_cost_model(ci)) cost[e.kernel] = e;

  nlohmann::json j = nlohmann::json::object();
  std::ostringstream md;
  md << "| kernel | thesis error | our error | target | max abs error | validity mismatches | elements "
        "| hw model [ms] | thesis HLS [ms] | ref CPU [ms] | hw C-sim [ms] |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::printf("%-17s %9s %10s %7s %11s %9s %10s %9s %9s %8s %9s\n", "kernel", "thesis%", "ours%", "target%",
              "max_abs", "mismatch", "elements", "model_ms", "thesis_ms", "ref_ms", "csim_ms");
  for (const auto& f : kThesisTable) {
    const KernelTally& t = tally[f.kernel];
    const eval::HwCostEstimate& ce = cost[f.kernel];
    nlohmann::json k;
    k["mean_rel_error_pct"] = t.err.mean_rel_error_pct;
    k["max_abs_error"] = t.err.max_abs_error;
    k["validity_mismatches"] = t.err.validity_mismatches;
    k["elements"] = t.err.elements;
    k["thesis_error_pct"] = f.thesis_error_pct >= 0 ? nlohmann::json(f.thesis_error_pct) : nlohmann::json();
    k["target_error_pct"] = f.target_error_pct >= 0 ? nlohmann::json(f.target_error_pct) : nlohmann::json();
    k["meets_target"] = f.target_error_pct < 0 || t.err.mean_rel_error_pct <= f.target_error_pct;
    k["hw_model_ms"] = ce.ms;
    k["hw_model_cycles"] = ce.cycles;
    k["hw_model_formula"] = ce.formula;
    k["stream_word_bytes"] = {{"in", ce.in_word_bytes}, {"out", ce.out_word_bytes}};
    k["thesis_hls_ms"] = ce.thesis_ms >= 0 ? nlohmann::json(ce.thesis_ms) : nlohmann::json();
    k["ref_ms_per_call"] = t.calls ? t.ref_ms / t.calls : 0.0;
    k["hw_csim_ms_per_call"] = t.calls ? t.hw_ms / t.calls : 0.0;
    k["calls"] = t.calls;
    if (std::string(f.kernel) == "raycast") {
      const eval::KernelError& nr = tally["raycast_normal"].err;
      k["normal"] = {{"mean_rel_error_pct", nr.mean_rel_error_pct}, {"max_abs_error", nr.max_abs_error},
                     {"validity_mismatches", nr.validity_mismatches}, {"elements", nr.elements}};
    }
    j[f.kernel] = k;
    auto pct = [](double v) { return v < 0 ? std::string("-") : std::to_string(v).substr(0, 6) + " %"; };
    std::printf("%-17s %9s %10.5f %7s %11.3g %9llu %10llu %9.3f %9s %8.2f %9.2f\n", f.kernel,
                pct(f.thesis_error_pct).c_str(), t.err.mean_rel_error_pct, pct(f.target_error_pct).c_str(),
                t.err.max_abs_error, (unsigned long long)t.err.validity_mismatches,
                (unsigned long long)t.err.elements, ce.ms,
                ce.thesis_ms >= 0 ? std::to_string(ce.thesis_ms).substr(0, 5).c_str() : "-",
                t.calls ? t.ref_ms / t.calls : 0.0, t.calls ? t.hw_ms / t.calls : 0.0);
    char row[512];
    std::snprintf(row, sizeof row, "| %s | %s | %.4f %% | %s | %.3g | %llu | %llu | %.3f | %s | %.2f | %.2f |\n",
                  f.kernel, pct(f.thesis_error_pct).c_str(), t.err.mean_rel_error_pct,
                  pct(f.target_error_pct).c_str(), t.err.max_abs_error, (unsigned long long)t.err.validity_mismatches,
                  (unsigned long long)t.err.elements, ce.ms,
                  ce.thesis_ms >= 0 ? std::to_string(ce.thesis_ms).substr(0, 5).c_str() : "-",
                  t.calls ? t.ref_ms / t.calls : 0.0, t.calls ? t.hw_ms / t.calls : 0.0);
    md << row;
  }
  const eval::KernelError& nr = tally["raycast_normal"].err;
  std::printf("raycast normals: %.5f %%, max abs %.3g, %llu mismatches of %llu\n", nr.mean_rel_error_pct,
              nr.max_abs_error, (unsigned long long)nr.validity_mismatches, (unsigned long long)nr.elements);
  j["_meta"] = {{"dataset", info.path}, {"frames", n}, {"sampled_frames", samples}, {"config", cfg}};
  markdown = md.str();
  return j;
}

}  // namespace hf::cli
