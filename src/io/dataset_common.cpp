// What every dataset reader shares: overrides, frame-size and index checks.
#include <cctype>
#include <cmath>

#include "io/dataset_readers.hpp"
#include "io/png.hpp"

namespace hf::io {

void PngSequenceDataset::finish_open(const DatasetOverrides& overrides) {
  const Image<uint16_t> first = read_png_u16(files_.at(0));
  info_.width = first.width;
  info_.height = first.height;
  apply_overrides(info_, overrides);
}

DepthFrame PngSequenceDataset::frame(size_t i) {
  check_frame_index(i, size(), info_);
  DepthFrame f;
  f.timestamp_s = timestamps_[i];
  f.depth = read_png_u16(files_[i]);
  check_frame_size(f.depth, files_[i], info_, files_[0]);
  if (no_data_value_)
    for (uint16_t& d : f.depth.data)
      if (d == *no_data_value_) d = 0;
  f.units_per_metre = info_.units_per_metre;
  return f;
}

void apply_overrides(DatasetInfo& info, const DatasetOverrides& overrides) {
  if (overrides.camera) {
    const Intrinsics& k = *overrides.camera;
    const bool finite = std::isfinite(k.fx) && std::isfinite(k.fy) && std::isfinite(k.cx) && std::isfinite(k.cy);
    if (!finite || k.fx <= 0 || k.fy <= 0) {
      throw InputError(info.path + ": camera override fx=" + std::to_string(k.fx) + " fy=" + std::to_string(k.fy) +
                       " cx=" + std::to_string(k.cx) + " cy=" + std::to_string(k.cy) +
                       " is invalid: fx and fy must be > 0 and all values finite");
    }
    info.camera = k;
  }
  if (overrides.units_per_metre) {
    const float u = *overrides.units_per_metre;
    if (!std::isfinite(u) || u <= 0) {
      throw InputError(info.path + ": units_per_metre override " + std::to_string(u) + " must be > 0");
    }
    info.units_per_metre = u;
  }
}

void check_frame_size(const Image<uint16_t>& img, const std::string& file, const DatasetInfo& info,
                      const std::string& first_file) {
  if (img.width != info.width || img.height != info.height) {
    throw InputError(file + " is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                     " px, but the first frame (" + first_file + ") is " + std::to_string(info.width) + "x" +
                     std::to_string(info.height) + "; every frame must have the same size");
  }
}

void check_frame_index(size_t i, size_t n, const DatasetInfo& info) {
  if (i >= n) {
    throw InputError(info.path + ": frame " + std::to_string(i) + " out of range (the dataset has " +
                     std::to_string(n) + " frames)");
  }
}

std::string lower_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace hf::io
