// TUM RGB-D folders and ICL-NUIM's TUM-compatible releases: depth/*.png (16-bit, 5000 units per
// metre) listed in depth.txt or associations.txt, optional groundtruth.txt and camera.txt.
#include <filesystem>

#include "io/dataset_readers.hpp"
#include "io/png.hpp"
#include "io/png_probe.hpp"
#include "io/text_table.hpp"
#include "io/trajectory_io.hpp"

namespace hf::io {
namespace fs = std::filesystem;

Intrinsics icl_nuim_intrinsics() { return {481.2f, 480.0f, 319.5f, 239.5f}; }
Intrinsics tum_default_intrinsics() { return {525.0f, 525.0f, 319.5f, 239.5f}; }

namespace {

struct FrameList {
  std::vector<double> timestamps;
  std::vector<std::string> files;  // as written in the list, relative to the folder
  std::vector<int> lines;          // where each came from, for messages
};

/// depth.txt: "timestamp depth/x.png".
FrameList read_depth_txt(const std::string& list) {
  FrameList out;
  for (const TextLine& line : read_text_table(list)) {
    if (line.fields.size() != 2) {
      throw InputError(where(list, line.number) + "expected 'timestamp filename' (2 fields), got " +
                       std::to_string(line.fields.size()));
    }
    out.timestamps.push_back(parse_number(line.fields[0], list, line.number, "timestamp"));
    out.files.push_back(line.fields[1]);
    out.lines.push_back(line.number);
  }
  return out;
}

bool is_depth_png(const fs::path& p) {
  auto h = probe_png(p.string());
  return h && h->bit_depth == 16 && h->color_type == 0;
}

/// associations.txt from TUM's associate.py: "ts rgb/x.png ts depth/y.png" or the reverse order.
/// The depth column is the one naming "depth"; when the names do not tell, the 16-bit PNG.
FrameList read_associations(const std::string& list, const fs::path& dir) {
  FrameList out;
  int depth_col = -1;
  for (const TextLine& line : read_text_table(list)) {
    if (line.fields.size() != 4) {
      throw InputError(where(list, line.number) +
                       "expected 'timestamp file timestamp file' (4 fields, one file under depth/), got " +
                       std::to_string(line.fields.size()));
    }
    if (depth_col < 0) {
      const bool a = lower_case(line.fields[1]).find("depth") != std::string::npos;
      const bool b = lower_case(line.fields[3]).find("depth") != std::string::npos;
      if (a != b) {
        depth_col = a ? 1 : 3;
      } else {
        const bool pa = is_depth_png(dir / line.fields[1]);
        const bool pb = is_depth_png(dir / line.fields[3]);
        if (pa == pb) {
          throw InputError(where(list, line.number) + "cannot tell which of '" + line.fields[1] + "' and '" +
                           line.fields[3] + "' is the depth image (" + (pa ? "both are" : "neither is") +
                           " a 16-bit grayscale PNG)");
        }
        depth_col = pa ? 1 : 3;
      }
    }
    out.timestamps.push_back(parse_number(line.fields[depth_col - 1], list, line.number, "timestamp"));
    out.files.push_back(line.fields[depth_col]);
    out.lines.push_back(line.number);
  }
  return out;
}

/// camera.txt (written by write_tum_folder): one line "fx fy cx cy".
Intrinsics read_camera_txt(const std::string& file) {
  const std::vector<TextLine> lines = read_text_table(file);
  if (lines.empty()) throw InputError(file + ": empty, expected one line 'fx fy cx cy'");
  if (lines.size() > 1) throw InputError(where(file, lines[1].number) + "expected only one line 'fx fy cx cy'");
  if (lines[0].fields.size() != 4) {
    throw InputError(where(file, lines[0].number) + "expected 'fx fy cx cy' (4 fields), got " +
                     std::to_string(lines[0].fields.size()));
  }
  const auto& f = lines[0].fields;
  const int n = lines[0].number;
  Intrinsics k{
      static_cast<float>(parse_number(f[0], file, n, "fx")), static_cast<float>(parse_number(f[1], file, n, "fy")),
      static_cast<float>(parse_number(f[2], file, n, "cx")), static_cast<float>(parse_number(f[3], file, n, "cy"))};
  if (k.fx <= 0 || k.fy <= 0) throw InputError(where(file, n) + "fx and fy must be > 0");
  return k;
}

/// ICL-NUIM's folders are named like living_room_traj2_frei_png, lr_kt2, office_room_traj0,
/// of_kt0 or carry "icl"; TUM's are rgbd_dataset_freiburg*, some of which also say "office".
bool looks_like_icl_nuim(const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  const std::string name = lower_case(p.filename().string());
  if (name.find("rgbd_dataset") != std::string::npos || name.find("freiburg") != std::string::npos) return false;
  for (const char* key : {"icl", "living_room", "livingroom", "lr_kt", "office", "of_kt"}) {
    if (name.find(key) != std::string::npos) return true;
  }
  return false;
}

class TumDataset : public PngSequenceDataset {
 public:
  TumDataset(const std::string& path, const DatasetOverrides& overrides, std::string list_name) {
    const fs::path dir(path);
    // depth.txt lists every depth frame; associations.txt only those paired with a colour frame.
    if (list_name.empty()) list_name = fs::is_regular_file(dir / "depth.txt") ? "depth.txt" : "associations.txt";
    const std::string list = (dir / list_name).string();
    FrameList frames = list_name == "depth.txt" ? read_depth_txt(list) : read_associations(list, dir);
    if (frames.files.empty()) throw InputError(list + ": lists no frames");
    for (size_t i = 0; i < frames.files.size(); ++i) {
      const fs::path file = dir / frames.files[i];
      if (!fs::is_regular_file(file)) {
        throw InputError(where(list, frames.lines[i]) + file.string() + ": no such file");
      }
      files_.push_back(file.string());
    }
    timestamps_ = std::move(frames.timestamps);

    const bool icl = looks_like_icl_nuim(dir);
    info_.kind = icl ? "icl-nuim" : "tum";
    info_.path = path;
    info_.units_per_metre = 5000.0f;
    const fs::path camera = dir / "camera.txt";
    info_.camera = fs::is_regular_file(camera) ? read_camera_txt(camera.string())
                                               : (icl ? icl_nuim_intrinsics() : tum_default_intrinsics());
    const fs::path gt = dir / "groundtruth.txt";
    if (fs::is_regular_file(gt)) info_.ground_truth = read_tum_trajectory(gt.string());

    finish_open(overrides);
  }
};

}  // namespace

std::unique_ptr<Dataset> open_tum_folder(const std::string& path, const DatasetOverrides& overrides,
                                         const std::string& list) {
  return std::make_unique<TumDataset>(path, overrides, list);
}

}  // namespace hf::io
