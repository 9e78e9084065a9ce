// 7-Scenes-style folders (Microsoft 7-Scenes, 3DMatch, tsdf-fusion): frame-NNNNNN.depth.png
// (16-bit millimetres, 65535 = no data), frame-NNNNNN.pose.txt (4x4 camera to world) and an
// optional camera-intrinsics.txt (3x3 K) in the folder or, as 3DMatch keeps it, one level up.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/dataset_readers.hpp"
#include "io/png.hpp"
#include "io/text_table.hpp"

namespace hf::io {
namespace fs = std::filesystem;
namespace {

constexpr double kFrameRateHz = 30.0;  // Kinect v1, which recorded 7-Scenes
constexpr uint16_t kNoData = 65535;

struct FrameFile {
  long index = 0;
  std::string digits;  // as in the name, so the pose file matches exactly
};

/// "frame-000123.depth.png" -> 123.
bool parse_frame_name(const std::string& name, FrameFile* out) {
  static const std::string prefix = "frame-", suffix = ".depth.png";
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return false;
  }
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); })) {
    return false;
  }
  out->index = std::stol(digits);
  out->digits = digits;
  return true;
}

/// `rows` x `cols` numbers, one row per line.
std::vector<double> read_matrix(const std::string& file, size_t rows, size_t cols) {
  const std::vector<TextLine> lines = read_text_table(file);
  if (lines.size() != rows) {
    throw InputError(file + ": expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix (" +
                     std::to_string(rows) + " rows), got " + std::to_string(lines.size()) + " rows");
  }
  std::vector<double> m;
  for (const TextLine& line : lines) {
    if (line.fields.size() != cols) {
      throw InputError(where(file, line.number) + "expected " + std::to_string(cols) + " numbers, got " +
                       std::to_string(line.fields.size()));
    }
    for (const std::string& f : line.fields) m.push_back(parse_number(f, file, line.number, "value"));
  }
  return m;
}

/// Pose files hold "-inf" where the capture lost track; such frames simply have no ground truth.
std::vector<double> read_pose_values(const std::string& file) {
  const std::vector<TextLine> lines = read_text_table(file);
  bool lost = false;
  for (const TextLine& line : lines) {
    for (const std::string& f : line.fields) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      if (end != f.c_str() && *end == '\0' && !std::isfinite(v)) lost = true;
    }
  }
  if (lost) return {};
  return read_matrix(file, 4, 4);
}

Intrinsics read_k_matrix(const std::string& file) {
  const std::vector<double> k = read_matrix(file, 3, 3);
  const bool shape = std::fabs(k[1]) < 1e-9 && std::fabs(k[3]) < 1e-9 && std::fabs(k[6]) < 1e-9 &&
                     std::fabs(k[7]) < 1e-9 && std::fabs(k[8] - 1.0) < 1e-9;
  if (!shape || k[0] <= 0 || k[4] <= 0) {
    throw InputError(file + ": expected a camera matrix 'fx 0 cx / 0 fy cy / 0 0 1' with fx, fy > 0");
  }
  return {static_cast<float>(k[0]), static_cast<float>(k[4]), static_cast<float>(k[2]), static_cast<float>(k[5])};
}

class SevenScenesDataset : public PngSequenceDataset {
 public:
  SevenScenesDataset(const std::string& path, const DatasetOverrides& overrides) {
    const fs::path dir(path);
    std::vector<FrameFile> frames;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      FrameFile f;
      if (parse_frame_name(e.path().filename().string(), &f)) frames.push_back(f);
    }
    if (frames.empty()) throw InputError(path + ": no frame-NNNNNN.depth.png files");
    std::sort(frames.begin(), frames.end(), [](const FrameFile& a, const FrameFile& b) { return a.index < b.index; });
    for (size_t i = 1; i < frames.size(); ++i) {
      if (frames[i].index == frames[i - 1].index) {
        throw InputError(path + ": frame-" + frames[i - 1].digits + ".depth.png and frame-" + frames[i].digits +
                         ".depth.png have the same frame number");
      }
    }

    info_.kind = "7scenes";
    info_.path = path;
    info_.units_per_metre = 1000.0f;
    no_data_value_ = kNoData;
    info_.camera = {585.0f, 585.0f, 320.0f, 240.0f};
    for (const fs::path& k : {dir / "camera-intrinsics.txt",
                              fs::absolute(dir).lexically_normal().parent_path() / "camera-intrinsics.txt"}) {
      if (fs::is_regular_file(k)) {
        info_.camera = read_k_matrix(k.string());
        break;
      }
    }

    // Ground truth: every frame's pose file, or none at all.
    std::string missing_pose, some_pose;
    for (const FrameFile& f : frames) {
      const double t = f.index / kFrameRateHz;
      files_.push_back((dir / ("frame-" + f.digits + ".depth.png")).string());
      timestamps_.push_back(t);
      const fs::path pose_file = dir / ("frame-" + f.digits + ".pose.txt");
      if (!fs::is_regular_file(pose_file)) {
        if (missing_pose.empty()) missing_pose = pose_file.string();
        continue;
      }
      some_pose = pose_file.string();
      const std::vector<double> m = read_pose_values(pose_file.string());
      if (m.empty()) continue;
      TimedPose p;
      p.timestamp_s = t;
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) p.pose(r, c) = m[4 * r + c];
      }
      if ((p.pose.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6) {
        throw InputError(pose_file.string() + ": last row must be '0 0 0 1' (a rigid camera-to-world transform)");
      }
      info_.ground_truth.push_back(p);
    }
    if (!some_pose.empty() && !missing_pose.empty()) {
      throw InputError(missing_pose + ": no such file (other frames have pose files, e.g. " + some_pose + ")");
    }

    finish_open(overrides);
  }
};

}  // namespace

std::unique_ptr<Dataset> open_seven_scenes_folder(const std::string& path, const DatasetOverrides& overrides) {
  return std::make_unique<SevenScenesDataset>(path, overrides);
}

}  // namespace hf::io
