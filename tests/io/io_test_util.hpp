#pragma once
// Helpers for the io tests: scratch folders, files, random frames, an in-memory Dataset, and a
// check that a call fails with an InputError whose message names what it should.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/dataset.hpp"

namespace hf::io::test {

namespace fs = std::filesystem;

/// A fresh folder under the system temp dir, removed with everything in it at scope exit.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("hf_io_" + tag + "_" + std::to_string(::getpid()) + "_" +
                                         std::to_string(counter++) + "_" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string str(const std::string& child = {}) const {
    return child.empty() ? path_.string() : (path_ / child).string();
  }

 private:
  fs::path path_;
};

inline void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline void write_bytes(const fs::path& p, const std::vector<unsigned char>& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

inline std::vector<unsigned char> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Depth in [lo, hi] with about 10 % holes (0).
inline Image<uint16_t> random_depth(int w, int h, uint32_t seed, uint16_t lo = 1, uint16_t hi = 65535) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(lo, hi), hole(0, 9);
  Image<uint16_t> img(w, h);
  for (uint16_t& d : img.data) d = hole(rng) == 0 ? 0 : static_cast<uint16_t>(value(rng));
  return img;
}

/// A Dataset held in memory, to feed the writers.
class MemoryDataset : public Dataset {
 public:
  DatasetInfo info_;
  std::vector<DepthFrame> frames_;
  const DatasetInfo& info() const override { return info_; }
  size_t size() const override { return frames_.size(); }
  DepthFrame frame(size_t i) override { return frames_.at(i); }
};

/// Runs `f`; passes when it throws InputError whose message contains every one of `parts`.
inline ::testing::AssertionResult fails_naming(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) {
      if (msg.find(p) == std::string::npos) {
        return ::testing::AssertionFailure() << "message \"" << msg << "\" does not contain \"" << p << "\"";
      }
    }
    return ::testing::AssertionSuccess() << msg;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace hf::io::test
