#pragma once
// Depth sequences people have: TUM RGB-D / ICL-NUIM PNG folders, 7-Scenes-style frame folders,
// SLAMBench1 .raw files, and the synthetic generator. Readers know nothing of SLAM.
#include <memory>
#include <optional>
#include <string>

#include "hlsfusion/types.hpp"

namespace hf::io {

struct DatasetInfo {
  std::string kind;            ///< "tum", "icl-nuim", "7scenes", "slambench-raw", "synthetic"
  std::string path;            ///< what the user passed
  int width = 0, height = 0;   ///< px
  Intrinsics camera;           ///< px
  float units_per_metre = 1000.0f;
  Trajectory ground_truth;     ///< camera-to-world, may be empty; its own timestamps
  /// A dataset may suggest where the camera starts in the volume (fractions of volume size,
  /// SLAMBench -p); used when the user gives no --init-pose.
  std::optional<Eigen::Vector3f> suggested_init_pose;
};

class Dataset {
 public:
  virtual ~Dataset() = default;
  virtual const DatasetInfo& info() const = 0;
  virtual size_t size() const = 0;
  /// Loads frame i (0-based). Throws InputError naming the file and the problem.
  virtual DepthFrame frame(size_t i) = 0;
};

/// User overrides, applied after the dataset's own values.
struct DatasetOverrides {
  std::optional<Intrinsics> camera;
  std::optional<float> units_per_metre;
};

/// Recognises a TUM/ICL-NUIM folder (depth.txt or associations.txt), a 7-Scenes-style folder
/// (frame-NNNNNN.depth.png) or a .raw file by itself. Throws InputError naming the path.
std::unique_ptr<Dataset> open_dataset(const std::string& path, const DatasetOverrides& overrides = {});

/// ICL-NUIM's intrinsics (481.2, 480, 319.5, 239.5), 640x480.
Intrinsics icl_nuim_intrinsics();
/// TUM RGB-D / Kinect default intrinsics used when a folder names none (525, 525, 319.5, 239.5).
Intrinsics tum_default_intrinsics();

}  // namespace hf::io
