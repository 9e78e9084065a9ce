// SLAMBench1 .raw files. Per frame, little-endian: uint32 w, uint32 h, uint16 depth[w*h] (mm),
// uint32 w, uint32 h, uint8 rgb[3*w*h]. The headers are scanned once at open so that a truncated
// or corrupt file is reported before any frame is processed, and frames can be read in any order.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/dataset_readers.hpp"

namespace hf::io {
namespace {

constexpr double kRawFrameRateHz = 30.0;  // SLAMBench replays .raw files as 30 Hz
constexpr uint32_t kRawMaxSide = 8192;

uint32_t le32(const unsigned char* b) {
  return static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 | static_cast<uint32_t>(b[2]) << 16 |
         static_cast<uint32_t>(b[3]) << 24;
}

class SlambenchRawDataset : public Dataset {
 public:
  SlambenchRawDataset(const std::string& path, const DatasetOverrides& overrides) : in_(path, std::ios::binary) {
    if (!in_) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
    const uint64_t file_size = std::filesystem::file_size(path);
    if (file_size == 0) throw InputError(path + ": empty file, expected SLAMBench .raw frames");

    uint32_t rgb_w = 0, rgb_h = 0;
    for (uint64_t offset = 0; offset < file_size;) {
      const size_t k = depth_offsets_.size();
      const std::string at = path + ": frame " + std::to_string(k) + " at byte offset " + std::to_string(offset);
      uint32_t w = 0, h = 0;
      read_header(offset, file_size, at, "depth", &w, &h);
      if (k == 0) {
        width_ = w;
        height_ = h;
      } else if (w != width_ || h != height_) {
        throw InputError(at + ": depth is " + std::to_string(w) + "x" + std::to_string(h) + " px, but frame 0 is " +
                         std::to_string(width_) + "x" + std::to_string(height_) +
                         "; every frame must have the same size");
      }
      const uint64_t depth_at = offset + 8;
      const uint64_t rgb_header = depth_at + 2ull * w * h;
      require(rgb_header, file_size, at, "depth image");
      read_header(rgb_header, file_size, at, "rgb", &w, &h);
      if (k == 0) {
        rgb_w = w;
        rgb_h = h;
      } else if (w != rgb_w || h != rgb_h) {
        throw InputError(at + ": rgb is " + std::to_string(w) + "x" + std::to_string(h) + " px, but frame 0's is " +
                         std::to_string(rgb_w) + "x" + std::to_string(rgb_h));
      }
      offset = rgb_header + 8 + 3ull * w * h;
      require(offset, file_size, at, "rgb image");
      depth_offsets_.push_back(depth_at);
    }

    info_.kind = "slambench-raw";
    info_.path = path;
    info_.width = static_cast<int>(width_);
    info_.height = static_cast<int>(height_);
    info_.units_per_metre = 1000.0f;
    info_.camera = {531.15f, 531.15f, 320.0f, 240.0f};  // SLAMBench's default (ICL-NUIM .raw files)
    apply_overrides(info_, overrides);
  }

  const DatasetInfo& info() const override { return info_; }
  size_t size() const override { return depth_offsets_.size(); }

  DepthFrame frame(size_t i) override {
    check_frame_index(i, size(), info_);
    const size_t n = static_cast<size_t>(width_) * height_;
    bytes_.resize(2 * n);
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(depth_offsets_[i]));
    if (!in_.read(reinterpret_cast<char*>(bytes_.data()), static_cast<std::streamsize>(bytes_.size()))) {
      throw InputError(info_.path + ": frame " + std::to_string(i) + " at byte offset " +
                       std::to_string(depth_offsets_[i] - 8) + ": read error (was the file changed?)");
    }
    DepthFrame f;
    f.timestamp_s = i / kRawFrameRateHz;
    f.depth.resize(info_.width, info_.height);
    for (size_t p = 0; p < n; ++p) f.depth.data[p] = static_cast<uint16_t>(bytes_[2 * p] | bytes_[2 * p + 1] << 8);
    f.units_per_metre = info_.units_per_metre;
    return f;
  }

 private:
  /// InputError unless the file has `end` bytes; `what` is the part that does not fit.
  static void require(uint64_t end, uint64_t file_size, const std::string& at, const std::string& what) {
    if (end > file_size) {
      throw InputError(at + " is truncated: its " + what + " needs " + std::to_string(end) + " bytes, the file has " +
                       std::to_string(file_size));
    }
  }

  void read_header(uint64_t offset, uint64_t file_size, const std::string& at, const char* what, uint32_t* w,
                   uint32_t* h) {
    require(offset + 8, file_size, at, std::string(what) + " header");
    unsigned char b[8];
    in_.seekg(static_cast<std::streamoff>(offset));
    if (!in_.read(reinterpret_cast<char*>(b), 8)) throw InputError(at + ": read error");
    *w = le32(b);
    *h = le32(b + 4);
    if (*w == 0 || *h == 0 || *w > kRawMaxSide || *h > kRawMaxSide) {
      throw InputError(at + ": " + what + " header says " + std::to_string(*w) + "x" + std::to_string(*h) +
                       " px (expected 1.." + std::to_string(kRawMaxSide) + "); not a SLAMBench .raw file or corrupt");
    }
  }

  std::ifstream in_;
  DatasetInfo info_;
  uint32_t width_ = 0, height_ = 0;
  std::vector<uint64_t> depth_offsets_;  // first depth sample of each frame
  std::vector<unsigned char> bytes_;
};

}  // namespace

std::unique_ptr<Dataset> open_slambench_raw(const std::string& path, const DatasetOverrides& overrides) {
  return std::make_unique<SlambenchRawDataset>(path, overrides);
}

}  // namespace hf::io
