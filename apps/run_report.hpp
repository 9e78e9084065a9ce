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
  /// Dataset frame indices where tracking ran and was rejected, and frames skipped unread
  /// (undecodable, another size): tracking is lost for both.
  std::vector<size_t> lost, skipped;
  void add(const FrameResult& r, double timestamp_s, size_t index = 0);
  void add_skipped(size_t index) { skipped.push_back(index); }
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
/// groundtruth.tum (with ground truth), mesh.ply, render_final.png, render_birdseye.png,
/// trajectory_top.png and last summary.json, each written under a temporary name and renamed
/// (io/atomic_file.hpp). trajectory.tum is the caller's: written frame by frame during the run.
void write_run_outputs(const std::string& dir, const RunReport& r, const Pipeline& p, const RunStats& s,
                       const io::DatasetInfo& info, bool no_renders);
/// A camera high above the volume looking straight down (+y is down in the camera convention
/// the datasets use), whose near plane cuts the model 0.1 m above `min_camera_y` so the ceiling
/// does not hide the room: a floor-plan section, size_px square.
struct BirdseyeView {
  Pose pose;
  Intrinsics K;
  float near_m = 0, far_m = 0;
};
BirdseyeView birdseye_view(float volume_size_m, double min_camera_y, int size_px);

void print_run_summary(FILE* f, const std::string& dir, const RunReport& r);

}  // namespace hf::cli
