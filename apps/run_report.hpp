#pragma once
// What a run measured, and the files and table that show it.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "eval/mesh.hpp"
#include "eval/reconstruction_error.hpp"
#include "eval/trajectory_error.hpp"
#include "hlsfusion/pipeline.hpp"
#include "io/dataset.hpp"

namespace hf::cli {

struct RunStats {
  size_t frames = 0, tracked = 0, integrated = 0;
  double pipeline_ms = 0;
  std::array<double, kKernelCount> kernel_ms_sum{};
  Trajectory trajectory;  ///< camera to volume frame, one pose per processed frame
  void add(const FrameResult& r, double timestamp_s);
  double fps() const { return pipeline_ms > 0 ? 1000.0 * frames / pipeline_ms : 0; }
};

struct RunReport {
  nlohmann::json summary;
  std::optional<eval::AteResult> ate;
  std::optional<eval::RpeResult> rpe;
  std::optional<eval::ReconstructionError> recon;
  eval::Mesh mesh;  ///< volume frame
  Trajectory gt_in_volume;  ///< ground truth mapped into the volume frame (for plots)
};

/// Scores the run (ATE/RPE with ground truth; reconstruction error on the synthetic scene).
RunReport make_report(const Pipeline& p, const RunStats& s, const io::DatasetInfo& info, io::Dataset& data,
                      const std::string& schedule, bool skip_mesh, bool verbose);
/// trajectory.tum, groundtruth.tum (with ground truth), summary.json, mesh.ply, render_final.png,
/// render_birdseye.png, trajectory_top.png.
void write_run_outputs(const std::string& dir, const RunReport& r, const Pipeline& p, const RunStats& s,
                       const io::DatasetInfo& info, bool no_renders);
void print_run_summary(FILE* f, const std::string& dir, const RunReport& r);

}  // namespace hf::cli
