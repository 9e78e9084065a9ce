// SyntheticDataset: the living room rendered along the ICL-NUIM living-room-2 trajectory.
#include <cmath>
#include <string>

#include "io/synthetic/renderer.hpp"
#include "io/synthetic/shared_file_search.hpp"
#include "io/synthetic/synthetic.hpp"
#include "io/trajectory_io.hpp"

namespace hf::io {
namespace {

/// Where the first camera pose sits in the volume, as fractions of its size. The room spans
/// x [-2.6, 2.6], y [-1.5, 1.3], z [-3.0, 1.6] (recesses to x -2.8 and z -3.12) and the camera
/// starts at (0, 0, -2.25) looking along +z; with an 8 m volume, (0.5, 0.5, 0.15) maps the room
/// to x [1.4, 6.6], y [2.5, 5.3], z [0.45, 5.05]: every wall lies inside the volume.
const Eigen::Vector3f kSuggestedInitPose(0.5f, 0.5f, 0.15f);

bool finite_positive(float v) { return std::isfinite(v) && v > 0.0f; }

void check_options(const SyntheticOptions& o, const std::string& where) {
  auto bad = [&](const std::string& what) { throw InputError(where + ": synthetic options: " + what); };
  if (o.width <= 0 || o.height <= 0 || o.width > 16384 || o.height > 16384) {
    bad("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " must be 1..16384 px");
  }
  const Intrinsics& k = o.camera;
  if (!finite_positive(k.fx) || !finite_positive(k.fy) || !std::isfinite(k.cx) || !std::isfinite(k.cy)) {
    bad("camera intrinsics must be finite with fx, fy > 0");
  }
  if (!(std::isfinite(o.fps) && o.fps > 0)) bad("fps " + std::to_string(o.fps) + " must be > 0");
  const NoiseModel& n = o.noise;
  if (!finite_positive(n.max_range_m) || !(n.min_range_m >= 0.0f) || n.min_range_m >= n.max_range_m) {
    bad("range [" + std::to_string(n.min_range_m) + ", " + std::to_string(n.max_range_m) +
        "] m must satisfy 0 <= min < max");
  }
  if (n.max_range_m * synth::kSyntheticUnitsPerMetre > 65535.0f) {
    bad("max_range_m " + std::to_string(n.max_range_m) + " exceeds the 16-bit depth range (13.1 m at 5000 units/m)");
  }
  if (!(n.disparity_sigma_px >= 0.0f) || !std::isfinite(n.disparity_sigma_px)) bad("disparity_sigma_px must be >= 0");
  if (!(n.disparity_quant_px >= 0.0f) || !std::isfinite(n.disparity_quant_px)) bad("disparity_quant_px must be >= 0");
  if (!(n.lateral_sigma_px >= 0.0f) || !std::isfinite(n.lateral_sigma_px)) bad("lateral_sigma_px must be >= 0");
  if (!(n.dropout_prob >= 0.0f && n.dropout_prob <= 1.0f)) bad("dropout_prob must be in [0, 1]");
  if (!std::isfinite(n.baseline_m)) bad("baseline_m must be finite");
  if (n.enabled && (n.disparity_sigma_px > 0.0f || n.disparity_quant_px > 0.0f) && n.baseline_m <= 0.0f) {
    bad("disparity noise needs baseline_m > 0");
  }
  if (!std::isfinite(n.grazing_angle_deg) || !std::isfinite(n.grazing_ramp_start_deg)) bad("grazing angles must be finite");
}

}  // namespace

std::string default_trajectory_path() {
  return synth::find_in_dirs("data/icl_nuim_lr2.gt.freiburg", synth::shared_dir_candidates());
}

/// For a generated path: the camera start (fractions of an 8 m volume, the default size) that puts
/// the centre of the room box, seen from the first pose, at the volume's centre.
Eigen::Vector3f centred_init_pose(const SyntheticScene& scene, const Eigen::Matrix4d& first_pose) {
  const Eigen::AlignedBox3f box = scene.room_box();
  const Eigen::Matrix4f world_to_cam = first_pose.inverse().cast<float>();
  Eigen::AlignedBox3f seen;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3f corner = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c));
    seen.extend((world_to_cam * corner.homogeneous()).head<3>());
  }
  constexpr float kVolume = 8.0f;
  return (Eigen::Vector3f::Constant(0.5f) - seen.center() / kVolume).cwiseMax(0.05f).cwiseMin(0.95f);
}

SyntheticDataset::SyntheticDataset(SyntheticOptions opts) : opts_(std::move(opts)), scene_(opts_.scene) {
  const bool generated = !opts_.path.empty();
  if (!generated && opts_.trajectory_path.empty()) opts_.trajectory_path = default_trajectory_path();
  const std::string where =
      generated ? std::string("synthetic ") + scene_layout_name(opts_.scene) + " path " + opts_.path : opts_.trajectory_path;
  check_options(opts_, where);
  if (generated && opts_.path_frames == 0) throw InputError(where + ": a generated path needs at least one frame");
  const Trajectory traj = generated ? camera_path(opts_.path, scene_, opts_.path_frames, opts_.fps)
                                    : read_tum_trajectory(opts_.trajectory_path);
  info_.kind = "synthetic";
  info_.path = where;
  info_.width = opts_.width;
  info_.height = opts_.height;
  info_.camera = opts_.camera;
  info_.units_per_metre = synth::kSyntheticUnitsPerMetre;
  info_.suggested_init_pose =
      generated ? centred_init_pose(scene_, traj.front().pose) : kSuggestedInitPose;
  info_.ground_truth.reserve(traj.size());
  for (size_t i = 0; i < traj.size(); ++i) {
    TimedPose p = traj[i];
    p.timestamp_s = static_cast<double>(i) / opts_.fps;
    info_.ground_truth.push_back(p);
  }
}

DepthFrame SyntheticDataset::frame(size_t i) {
  if (i >= size()) {
    throw InputError(info_.path + ": synthetic frame " + std::to_string(i) + " out of range (the trajectory has " +
                     std::to_string(size()) + " poses)");
  }
  DepthFrame f;
  f.timestamp_s = info_.ground_truth[i].timestamp_s;
  f.units_per_metre = synth::kSyntheticUnitsPerMetre;
  f.depth = synth::render_depth(scene_, opts_, info_.ground_truth[i].pose.cast<float>(), i);
  return f;
}

}  // namespace hf::io
