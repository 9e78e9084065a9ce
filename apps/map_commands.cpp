// `hlsfusion mesh` and `hlsfusion render`: a saved map (run --save-volume) as a mesh or a picture,
// without the dataset that built it.
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eval/mesh.hpp"
#include "io/atomic_file.hpp"
#include "io/outputs.hpp"
#include "io/volume_file.hpp"
#include "run_report.hpp"

namespace hf::cli {

void add_mesh_command(CLI::App& app, MapOptions& o) {
  app.add_option("--volume", o.volume, "Saved map (run --save-volume FILE)")->required();
  app.add_option("--out", o.out, "Output PLY file")->required();
}

void add_render_command(CLI::App& app, MapOptions& o) {
  app.add_option("--volume", o.volume, "Saved map (run --save-volume FILE)")->required();
  app.add_option("--out", o.out, "Output PNG file")->required();
  app.add_option("--view", o.view, "camera: from the saved camera pose; top: floor plan from above")->capture_default_str();
  app.add_option("--camera", o.camera, "camera view: intrinsics fx,fy,cx,cy (default 525,525,319.5,239.5)");
  app.add_option("--width", o.width, "camera view: width in px (top view: the side)")->capture_default_str();
  app.add_option("--height", o.height, "camera view: height in px")->capture_default_str();
  app.add_option("--mu", o.mu, "TSDF truncation distance the map was built with, metres")->capture_default_str();
}

int mesh_command(const MapOptions& o) {
  const io::SavedMap map = io::read_volume_file(o.volume);
  const eval::Mesh mesh = eval::marching_cubes(map.volume);
  io::write_atomically(o.out, [&](const std::string& tmp) { io::write_ply(tmp, mesh); });
  std::printf("wrote %s: %zu vertices, %zu triangles (map %d^3 over %.2f m)\n", o.out.c_str(), mesh.vertices.size(),
              mesh.triangles.size(), map.volume.resolution, map.volume.size_m);
  return 0;
}

int render_command(const MapOptions& o) {
  if (o.view != "camera" && o.view != "top") throw UsageError("--view must be camera or top (got '" + o.view + "')");
  if (o.width < 1 || o.height < 1 || o.width > 8192 || o.height > 8192)
    throw UsageError("--width and --height must be in [1, 8192]");
  if (!(o.mu > 0)) throw UsageError("--mu must be positive metres");
  const io::SavedMap map = io::read_volume_file(o.volume);
  Pose pose = map.pose;
  Intrinsics K{525.0f, 525.0f, 319.5f, 239.5f};
  int w = o.width, h = o.height;
  float near_m = 0.4f, far_m = 4.0f;
  if (o.view == "top") {
    const BirdseyeView v = birdseye_view(map.volume.size_m, map.pose(1, 3), o.width);
    pose = v.pose;
    K = v.K;
    h = w;
    near_m = v.near_m;
    far_m = v.far_m;
  } else if (!o.camera.empty()) {
    const auto c = parse_numbers(o.camera, 4, "--camera");
    if (c[0] <= 0 || c[1] <= 0) throw UsageError("--camera: focal lengths must be positive");
    K = Intrinsics{c[0], c[1], c[2], c[3]};
  }
  Image<Vec3f> vertex, normal;
  raycast(vertex, normal, w, h, map.volume, K, pose, RaycastParams{o.mu, near_m, far_m}, Schedule::fast);
  const Image<io::Rgb8> img = io::shade(vertex, normal, pose.topRightCorner<3, 1>());
  io::write_atomically(o.out, [&](const std::string& tmp) { io::write_png_rgb8(tmp, img); });
  std::printf("wrote %s (%dx%d, %s view)\n", o.out.c_str(), w, h, o.view.c_str());
  return 0;
}

}  // namespace hf::cli
