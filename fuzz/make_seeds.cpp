// Writes the seed corpora of the fuzz targets into <dir>/<target>/: valid files of every format,
// made the way the tests make theirs (the writers of src/io and small hand-written text files),
// plus the ICL-NUIM trajectory the tests read. Usage: make_seeds DIR [SHARED_TRAJECTORY]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "eval/mesh.hpp"
#include "hlsfusion/config.hpp"
#include "io/outputs.hpp"
#include "io/png.hpp"
#include "io/volume_file.hpp"

namespace fs = std::filesystem;
using namespace hf;

namespace {

fs::path g_root;

void seed(const std::string& target, const std::string& name, const std::string& bytes) {
  fs::create_directories(g_root / target);
  std::ofstream(g_root / target / name, std::ios::binary) << bytes;
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put_u32(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>(v >> (8 * i)));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: make_seeds DIR [TRAJECTORY]\n");
    return 2;
  }
  g_root = argv[1];
  const fs::path tmp = g_root / "tmp";
  fs::create_directories(tmp);

  Image<uint16_t> depth(16, 12);
  for (size_t i = 0; i < depth.data.size(); ++i) depth.data[i] = static_cast<uint16_t>(i % 7 == 0 ? 0 : 900 + 11 * i);
  io::write_png_u16((tmp / "d.png").string(), depth);
  seed("depth_png", "small.png", file_bytes(tmp / "d.png"));
  io::write_png_rgb8((tmp / "rgb.png").string(), Image<io::Rgb8>(4, 3));
  seed("depth_png", "rgb8.png", file_bytes(tmp / "rgb.png"));  // a PNG of the wrong kind

  seed("tum_depth_txt", "depth.txt", "# depth maps\n# timestamp filename\n0.0 depth/0.png\n0.1 depth/1.png\n0.2 depth/2.png\n");
  seed("tum_associations_txt", "associations.txt",
       "0.0 rgb/0.png 0.0 depth/0.png\n0.1 rgb/1.png 0.1 depth/1.png\n0.2 rgb/2.png 0.2 depth/2.png\n");
  seed("tum_associations_txt", "two_columns.txt", "0.0 depth/0.png\n0.1 depth/1.png\n");
  const std::string gt = "# timestamp tx ty tz qx qy qz qw\n0.0 1 2 3 0 0 0 1\n0.1 1.01 2 3 0 0.0087 0 0.99996\n";
  seed("tum_groundtruth_txt", "groundtruth.txt", gt);
  seed("tum_camera_txt", "camera.txt", "525 525 7.5 5.5\n");
  seed("trajectory", "groundtruth.txt", gt);
  if (argc > 2) {
    // The first 40 lines of the ICL-NUIM lr2 path the synthetic sequence follows.
    std::ifstream in(argv[2]);
    std::string lines, l;
    for (int i = 0; i < 40 && std::getline(in, l); ++i) lines += l + "\n";
    if (!lines.empty()) seed("trajectory", "icl_nuim_lr2.freiburg", lines);
  }
  seed("seven_scenes_pose", "frame-000000.pose.txt", "1 0 0 0.1\n0 1 0 0.2\n0 0 1 0.3\n0 0 0 1\n");
  seed("seven_scenes_pose", "lost.pose.txt", "-inf -inf -inf -inf\n-inf -inf -inf -inf\n-inf -inf -inf -inf\n-inf -inf -inf -inf\n");
  seed("seven_scenes_intrinsics", "camera-intrinsics.txt", "585 0 320\n0 585 240\n0 0 1\n");

  // SLAMBench .raw: per frame u32 w, u32 h, u16 depth[w*h], u32 w, u32 h, u8 rgb[3*w*h].
  std::string raw;
  for (int f = 0; f < 2; ++f) {
    put_u32(raw, 8);
    put_u32(raw, 6);
    for (int i = 0; i < 48; ++i) raw += std::string{static_cast<char>(i), static_cast<char>(f + 3)};
    put_u32(raw, 8);
    put_u32(raw, 6);
    raw += std::string(3 * 48, '\x40');
  }
  seed("slambench_raw", "two_frames.raw", raw);

  eval::Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  io::write_ply((tmp / "m.ply").string(), mesh);
  seed("ply", "binary.ply", file_bytes(tmp / "m.ply"));
  seed("ply", "ascii.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
       "property float nx\nproperty float ny\nproperty float nz\nelement face 1\n"
       "property list uchar int vertex_indices\nend_header\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");

  nlohmann::json cfg = Config{};
  seed("config_json", "config.json", cfg.dump(2));
  seed("config_json", "partial.json", R"({"volume_resolution": 128, "mu_m": 0.05, "init_pose": [0.5, 0.5, 0.2]})");

  Volume vol(8, 1.0f);
  for (size_t i = 0; i < vol.voxels.size(); ++i) vol.voxels[i] = Voxel{static_cast<int16_t>(1000 * (i % 60) - 30000), 3};
  Pose pose = Pose::Identity();
  pose.topRightCorner<3, 1>() = Eigen::Vector3f(0.5f, 0.5f, 0.0f);
  const std::vector<uint8_t> v = io::encode_volume(vol, pose);
  seed("volume_file", "8cubed.vol", std::string(v.begin(), v.end()));

  fs::remove_all(tmp);
  std::printf("seeds written under %s\n", g_root.c_str());
  return 0;
}
