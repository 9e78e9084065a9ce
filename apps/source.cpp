#include "source.hpp"

#include <cmath>

#include "cli_common.hpp"

namespace hf::cli {

void add_source_options(CLI::App& app, SourceOptions& o, bool synthetic_only) {
  if (!synthetic_only) {
    app.add_flag("--synthetic", o.synthetic, "Use the embedded synthetic room sequence (the default dataset)");
    app.add_option("--dataset", o.dataset, "TUM RGB-D / ICL-NUIM folder, 7-Scenes-style folder, or SLAMBench .raw file");
    app.add_option("--depth-scale", o.depth_scale, "Depth units per metre (default: the format's: 5000 TUM, 1000 mm)");
  }
  app.add_option("--camera", o.camera, "Intrinsics fx,fy,cx,cy in pixels of the input image");
  app.add_flag("--no-noise", o.no_noise, "Synthetic: exact depth, no sensor noise model");
  app.add_option("--seed", o.seed, "Synthetic: noise seed")->capture_default_str();
  app.add_option("--trajectory", o.trajectory, "Synthetic: camera path (TUM format; default: ../shared/data/icl_nuim_lr2.gt.freiburg)");
  app.add_option("--scene", o.scene, "Synthetic: room layout (living_room, office)")->capture_default_str();
  app.add_option("--path", o.path, "Synthetic: a generated camera path instead of --trajectory (across, closeup, grazing)");
  app.add_option("--path-frames", o.path_frames, "Synthetic: poses of a generated --path")->capture_default_str();
}

std::unique_ptr<io::Dataset> open_source(const SourceOptions& o) {
  if (o.synthetic == !o.dataset.empty()) throw UsageError("give exactly one of --synthetic or --dataset PATH");
  if (o.depth_scale != -1 && (!(o.depth_scale > 0) || !std::isfinite(o.depth_scale)))
    throw UsageError("--depth-scale must be a positive number of depth units per metre");
  std::optional<Intrinsics> camera;
  if (!o.camera.empty()) {
    const auto v = parse_numbers(o.camera, 4, "--camera");
    if (v[0] <= 0 || v[1] <= 0) throw UsageError("--camera: focal lengths must be positive");
    camera = Intrinsics{v[0], v[1], v[2], v[3]};
  }
  if (o.synthetic) {
    io::SyntheticOptions so;
    so.scene = io::parse_scene_layout(o.scene);
    if (!o.path.empty()) {
      if (!o.trajectory.empty()) throw UsageError("give at most one of --trajectory and --path");
      if (o.path_frames <= 0) throw UsageError("--path-frames must be positive");
      so.path = o.path;
      so.path_frames = static_cast<size_t>(o.path_frames);
    } else {
      so.trajectory_path = o.trajectory.empty() ? io::default_trajectory_path() : o.trajectory;
    }
    so.noise.enabled = !o.no_noise;
    so.noise.seed = o.seed;
    if (camera) so.camera = *camera;
    return std::make_unique<io::SyntheticDataset>(so);
  }
  io::DatasetOverrides ov;
  ov.camera = camera;
  if (o.depth_scale != -1) ov.units_per_metre = o.depth_scale;
  return io::open_dataset(o.dataset, ov);
}

void apply_dataset(Config& cfg, const io::DatasetInfo& info) {
  cfg.input_width = info.width;
  cfg.input_height = info.height;
  cfg.camera = info.camera;
}

}  // namespace hf::cli
