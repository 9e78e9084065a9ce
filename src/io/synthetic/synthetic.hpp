#pragma once
// The embedded default dataset: an analytic indoor room with furniture, rendered as 640x480
// depth by sphere tracing its signed distance field along a camera trajectory, with a
// Kinect v1 noise model (docs/synthetic.md). Deterministic by seed.
#include <memory>
#include <string>
#include <vector>

#include "io/dataset.hpp"

namespace hf::io {

/// The rooms the generator can render (docs/synthetic.md): the living room built around the
/// ICL-NUIM lr2 path (the default), and a larger office for the generated camera paths.
enum class SceneLayout { living_room, office };
/// "living_room" / "office"; parse_scene_layout throws InputError naming the choices.
const char* scene_layout_name(SceneLayout layout);
SceneLayout parse_scene_layout(const std::string& name);

/// The room's exact surface. World frame = the trajectory file's frame (camera convention
/// x right, y down, z forward; world +y points to the floor).
class SyntheticScene {
 public:
  explicit SyntheticScene(SceneLayout layout = SceneLayout::living_room);
  ~SyntheticScene();
  /// Signed distance in metres to the nearest surface (negative inside solids / outside the room).
  float sdf(const Eigen::Vector3f& p_world) const;
  /// Roughly uniform points on the visible surfaces, for completeness measurements.
  std::vector<Eigen::Vector3f> sample_surface(size_t n, uint64_t seed = 1) const;
  size_t object_count() const;
  SceneLayout layout() const { return layout_; }
  /// The room box (floor, ceiling, walls; recesses not included), world metres.
  Eigen::AlignedBox3f room_box() const;
  struct Impl;
  /// The scene's primitives, for the renderer (src/io/synthetic/scene_impl.hpp).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
  SceneLayout layout_;
};

/// Camera path families generated for any room (camera_paths.cpp, docs/synthetic.md), each
/// stressing the kernels as real rooms do: "across" (views across the room from near one wall,
/// the 4 m far plane fully used), "closeup" (facing a wall at about a metre, moving along it),
/// "grazing" (looking along a wall, much of it at 60-85 degrees incidence).
const std::vector<std::string>& camera_path_families();
/// `frames` poses of family `family` in `scene`'s room, camera to world, timestamps i / fps.
/// Throws InputError for an unknown family.
Trajectory camera_path(const std::string& family, const SyntheticScene& scene, size_t frames, double fps);

struct NoiseModel {
  bool enabled = true;
  uint64_t seed = 42;
  float disparity_sigma_px = 1.0f / 18.0f; ///< Gaussian disparity noise: Nguyen 2012's measured Kinect v1
  float disparity_quant_px = 1.0f / 8.0f;  ///< disparity quantisation step
  float baseline_m = 0.075f;               ///< projector-camera baseline
  float lateral_sigma_px = 0.0f;           ///< optional lateral jitter (see docs)
  float grazing_angle_deg = 75.0f;         ///< beyond this incidence data goes missing (ramped)
  float grazing_ramp_start_deg = 60.0f;    ///< dropout probability ramps from 0 here to 1 at grazing_angle_deg
  float dropout_prob = 0.01f;              ///< independent random missing pixels
  float min_range_m = 0.4f, max_range_m = 4.5f;
  bool edge_shadows = true;                ///< projector shadow / depth-edge dropouts
};

struct SyntheticOptions {
  SceneLayout scene = SceneLayout::living_room;
  /// A generated camera path family (camera_path_families()); empty: trajectory_path.
  std::string path;
  size_t path_frames = 300;     ///< poses of a generated path (10 s at 30 Hz)
  std::string trajectory_path;  ///< default: ../shared/data/icl_nuim_lr2.gt.freiburg (found by search)
  int width = 640, height = 480;
  Intrinsics camera{481.2f, 480.0f, 319.5f, 239.5f};  ///< ICL-NUIM's
  NoiseModel noise;
  double fps = 30.0;            ///< timestamps are frame index / fps
};

/// Locates ../shared/data/icl_nuim_lr2.gt.freiburg relative to the executable, the working
/// directory and HF_SHARED_DIR; throws InputError listing where it looked.
std::string default_trajectory_path();

/// Renders frames on demand (multi-threaded over rows); frame(i) is a pure function of (options, i).
class SyntheticDataset : public Dataset {
 public:
  explicit SyntheticDataset(SyntheticOptions opts);
  const DatasetInfo& info() const override { return info_; }
  size_t size() const override { return info_.ground_truth.size(); }
  DepthFrame frame(size_t i) override;
  const SyntheticScene& scene() const { return scene_; }
  const SyntheticOptions& options() const { return opts_; }

 private:
  SyntheticOptions opts_;
  DatasetInfo info_;
  SyntheticScene scene_;
};

}  // namespace hf::io
