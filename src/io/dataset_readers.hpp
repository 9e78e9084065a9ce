#pragma once
// Private to src/io: one reader per on-disk layout, and what they share. open_dataset() picks one.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/dataset.hpp"

namespace hf::io {

/// TUM RGB-D or ICL-NUIM TUM-compatible folder. `list` names the frame list inside it; empty:
/// depth.txt when present (every depth frame), else associations.txt.
std::unique_ptr<Dataset> open_tum_folder(const std::string& path, const DatasetOverrides& overrides,
                                         const std::string& list = {});
/// 7-Scenes / 3DMatch / tsdf-fusion folder of frame-NNNNNN.depth.png (+ .pose.txt).
std::unique_ptr<Dataset> open_seven_scenes_folder(const std::string& path, const DatasetOverrides& overrides);
/// SLAMBench1 .raw file.
std::unique_ptr<Dataset> open_slambench_raw(const std::string& path, const DatasetOverrides& overrides);

/// A dataset of one 16-bit depth PNG per frame: what the TUM and 7-Scenes readers share. A
/// reader fills info_, files_ and timestamps_, then calls finish_open().
class PngSequenceDataset : public Dataset {
 public:
  const DatasetInfo& info() const override { return info_; }
  size_t size() const override { return files_.size(); }
  DepthFrame frame(size_t i) override;

 protected:
  /// Takes the image size from the first frame and applies the user's overrides.
  void finish_open(const DatasetOverrides& overrides);

  DatasetInfo info_;
  std::vector<std::string> files_;
  std::vector<double> timestamps_;
  /// A raw value besides 0 that means "no depth" (7-Scenes: 65535); frame() maps it to 0.
  std::optional<uint16_t> no_data_value_;
};

/// Validates the overrides and writes them over the dataset's own camera and units.
void apply_overrides(DatasetInfo& info, const DatasetOverrides& overrides);
/// InputError unless `img` (read from `file`) has the size of the first frame (`first_file`).
void check_frame_size(const Image<uint16_t>& img, const std::string& file, const DatasetInfo& info,
                      const std::string& first_file);
/// InputError unless i < n.
void check_frame_index(size_t i, size_t n, const DatasetInfo& info);
/// ASCII lower case, for name matching.
std::string lower_case(std::string s);

}  // namespace hf::io
