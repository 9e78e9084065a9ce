#pragma once
// Every KinectFusion parameter, with its unit and SLAMBench1 default (SPEC.md).
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "hlsfusion/types.hpp"

namespace hf {

struct Config {
  // --- input -----------------------------------------------------------------------------
  int input_width = 640;                 ///< px, sensor image width (set from the dataset)
  int input_height = 480;                ///< px, sensor image height (set from the dataset)
  Intrinsics camera{525.0f, 525.0f, 319.5f, 239.5f};  ///< px, sensor intrinsics (from the dataset)
  int compute_ratio = 2;                 ///< input px per compute px (1, 2, 4 or 8); SLAMBench -c

  // --- volume ----------------------------------------------------------------------------
  int volume_resolution = 256;           ///< voxels per side; SLAMBench -r
  float volume_size_m = 8.0f;            ///< metres per side; SLAMBench -s
  Eigen::Vector3f init_pose{0.5f, 0.5f, 0.0f};  ///< camera start as fractions of volume_size; -p
  bool init_pose_auto = false;           ///< place the volume around the first frame's points

  // --- rates -----------------------------------------------------------------------------
  int tracking_rate = 2;                 ///< frames; track every Nth frame; SLAMBench -t
  int integration_rate = 2;              ///< frames; integrate every Nth frame; SLAMBench -i
  int rendering_rate = 4;                ///< frames; (SLAMBench -z) kept for config compatibility

  // --- TSDF ------------------------------------------------------------------------------
  float mu_m = 0.1f;                     ///< metres, truncation distance; SLAMBench -m
  int max_weight = 100;                  ///< integrate's weight cap

  // --- preprocessing ---------------------------------------------------------------------
  int bilateral_radius = 2;              ///< px, 5x5 window
  float bilateral_gaussian_delta = 4.0f; ///< px, spatial sigma
  float bilateral_e_delta_m = 0.1f;      ///< metres, range sigma (half_sample rejects 3x this)

  // --- tracking --------------------------------------------------------------------------
  int pyramid_iterations[3] = {10, 5, 4};  ///< ICP iterations per level, level 0 = finest; -y
  float icp_threshold = 1e-5f;           ///< stop a level when |xi| < this; SLAMBench -l
  float dist_threshold_m = 0.1f;         ///< metres, reject associations further apart
  float normal_threshold = 0.8f;         ///< cosine, reject associations with dot(n, n_ref) below
  float track_threshold = 0.15f;         ///< fraction of compute pixels that must be inliers
  float max_residual_rms_m = 2e-2f;      ///< metres, check_pose's residual limit

  // --- raycast ---------------------------------------------------------------------------
  float near_plane_m = 0.4f;             ///< metres
  float far_plane_m = 4.0f;              ///< metres

  int compute_width() const { return input_width / compute_ratio; }
  int compute_height() const { return input_height / compute_ratio; }
  /// Throws InputError naming the first impossible parameter.
  void validate() const;
};

void to_json(nlohmann::json& j, const Config& c);
/// Reads the keys present in `j` over `c` (missing keys keep their values); unknown keys are errors.
void from_json(const nlohmann::json& j, Config& c);
/// Loads a JSON config file over `c`; throws InputError naming the file on any problem.
void load_config_file(const std::string& path, Config& c);

}  // namespace hf
