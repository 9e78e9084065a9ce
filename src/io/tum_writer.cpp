// Any Dataset as a TUM RGB-D folder, readable again by open_dataset().
#include "io/tum_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "io/file_closer.hpp"
#include "io/png.hpp"
#include "io/trajectory_io.hpp"

namespace hf::io {
namespace fs = std::filesystem;
namespace {

constexpr float kTumUnitsPerMetre = 5000.0f;

std::FILE* open_for_writing(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  return f;
}

void close_checked(FileCloser& file, const std::string& path) {
  std::FILE* f = file.f;
  file.f = nullptr;
  if (std::ferror(f) || std::fclose(f) != 0) throw InputError(path + ": write error (" + std::strerror(errno) + ")");
}

/// raw_out = round(raw_in * 5000 / units_per_metre), saturated; 0 (no data) stays 0.
Image<uint16_t> to_tum_units(Image<uint16_t> depth, float units_per_metre) {
  if (units_per_metre == kTumUnitsPerMetre) return depth;
  const double scale = static_cast<double>(kTumUnitsPerMetre) / units_per_metre;
  for (uint16_t& d : depth.data) d = static_cast<uint16_t>(std::min(65535.0, std::round(d * scale)));
  return depth;
}

}  // namespace

void write_tum_folder(const std::string& dir, Dataset& data, size_t n,
                      const std::function<void(size_t, size_t)>& progress) {
  const fs::path root(dir);
  std::error_code ec;
  fs::create_directories(root / "depth", ec);
  if (ec) throw InputError((root / "depth").string() + ": cannot create directory (" + ec.message() + ")");
  n = (n == 0) ? data.size() : std::min(n, data.size());

  const std::string list = (root / "depth.txt").string();
  FileCloser depth_txt;
  depth_txt.f = open_for_writing(list);
  std::fprintf(depth_txt.f, "# depth maps (written by hlsfusion)\n# timestamp filename\n");
  std::set<std::string> names;
  for (size_t i = 0; i < n; ++i) {
    const DepthFrame f = data.frame(i);
    if (!(f.units_per_metre > 0) || !std::isfinite(f.units_per_metre)) {
      throw InputError(data.info().path + ": frame " + std::to_string(i) + " has units_per_metre " +
                       std::to_string(f.units_per_metre) + ", expected > 0");
    }
    char stamp[64];
    std::snprintf(stamp, sizeof stamp, "%.6f", f.timestamp_s);
    // Equal timestamps would overwrite each other's file; the list keeps both under distinct names.
    std::string name = std::string("depth/") + stamp + ".png";
    if (!names.insert(name).second) {
      name = std::string("depth/") + stamp + "_" + std::to_string(i) + ".png";
      names.insert(name);
    }
    write_png_u16((root / name).string(), to_tum_units(f.depth, f.units_per_metre));
    std::fprintf(depth_txt.f, "%s %s\n", stamp, name.c_str());
    if (progress) progress(i + 1, n);
  }
  close_checked(depth_txt, list);

  const fs::path gt = root / "groundtruth.txt";
  if (!data.info().ground_truth.empty()) {
    write_tum_trajectory(gt.string(), data.info().ground_truth);
  } else {
    fs::remove(gt, ec);  // a stale one from an earlier write would be read back as this dataset's
    if (ec) throw InputError(gt.string() + ": cannot remove (" + ec.message() + ")");
  }

  const std::string camera = (root / "camera.txt").string();
  FileCloser cam;
  cam.f = open_for_writing(camera);
  const Intrinsics& k = data.info().camera;
  // %.9g round-trips a float exactly.
  std::fprintf(cam.f, "# fx fy cx cy in pixels (hlsfusion; not part of TUM RGB-D)\n%.9g %.9g %.9g %.9g\n", k.fx, k.fy,
               k.cx, k.cy);
  close_checked(cam, camera);
}

}  // namespace hf::io
