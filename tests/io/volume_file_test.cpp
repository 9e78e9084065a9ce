// The saved-map file: round trip, and every kind of damage named, never a crash or a wrong map.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/volume_file.hpp"

namespace hf::io {
namespace {

namespace fs = std::filesystem;

struct Saved {
  Volume volume{16, 2.0f};
  Pose pose = Pose::Identity();
  Saved() {
    for (size_t i = 0; i < volume.voxels.size(); ++i) {
      volume.voxels[i].tsdf = static_cast<int16_t>(static_cast<int>(i * 37 % 65535) - 32767);
      volume.voxels[i].weight = static_cast<int16_t>(i % 101);
    }
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisf(0.3f, Eigen::Vector3f(0, 1, 0)).toRotationMatrix();
    pose.topRightCorner<3, 1>() = Eigen::Vector3f(1.0f, 0.5f, 0.25f);
  }
};

std::string error_of(const std::vector<uint8_t>& b) {
  try {
    decode_volume(b.data(), b.size(), "map.vol");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void put_u32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (8 * i));
}

/// Rewrites the checksum so that only the damage under test is seen.
void reseal(std::vector<uint8_t>& b) {
  const uint64_t h = fnv1a64(b.data(), b.size() - 8);
  for (int i = 0; i < 8; ++i) b[b.size() - 8 + i] = static_cast<uint8_t>(h >> (8 * i));
}

TEST(VolumeFile, RoundTripsVoxelsPoseAndSize) {
  const Saved s;
  const std::string path = (fs::temp_directory_path() / ("hf_vol_" + std::to_string(::getpid()) + ".vol")).string();
  write_volume_file(path, s.volume, s.pose);
  EXPECT_FALSE(fs::exists(partial_name(path)));
  EXPECT_EQ(fs::file_size(path), kVolumeHeaderBytes + 4 * 16 * 16 * 16 + kVolumeChecksumBytes);
  const SavedMap m = read_volume_file(path);
  fs::remove(path);
  EXPECT_EQ(m.volume.resolution, 16);
  EXPECT_EQ(m.volume.size_m, 2.0f);
  EXPECT_TRUE(m.pose == s.pose);
  ASSERT_EQ(m.volume.voxels.size(), s.volume.voxels.size());
  for (size_t i = 0; i < s.volume.voxels.size(); ++i) {
    ASSERT_EQ(m.volume.voxels[i].tsdf, s.volume.voxels[i].tsdf) << i;
    ASSERT_EQ(m.volume.voxels[i].weight, s.volume.voxels[i].weight) << i;
  }
}

TEST(VolumeFile, EveryDamageIsNamed) {
  const Saved s;
  const std::vector<uint8_t> good = encode_volume(s.volume, s.pose);
  ASSERT_EQ(error_of(good), "");

  for (size_t n : {size_t{0}, size_t{10}, size_t{100}, good.size() / 2, good.size() - 1}) {
    const std::vector<uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_NE(error_of(cut).find("truncated"), std::string::npos) << n << ": " << error_of(cut);
  }
  std::vector<uint8_t> b = good;
  b.push_back(0);
  EXPECT_NE(error_of(b).find("trailing"), std::string::npos) << error_of(b);

  b = good;
  b[kVolumeHeaderBytes + 1234] ^= 0x10;  // one bit of one voxel
  EXPECT_NE(error_of(b).find("corrupted"), std::string::npos) << error_of(b);
  b = good;
  b[30] ^= 0x01;  // the pose
  EXPECT_NE(error_of(b).find("checksum"), std::string::npos) << error_of(b);

  b = good;
  b[0] = 'X';
  EXPECT_NE(error_of(b).find("magic"), std::string::npos) << error_of(b);
  b = good;
  put_u32(b, 8, 2);
  EXPECT_NE(error_of(b).find("version 2"), std::string::npos) << error_of(b);
  b = good;
  put_u32(b, 20, 7);
  EXPECT_NE(error_of(b).find("encoding 7"), std::string::npos) << error_of(b);
  b = good;
  put_u32(b, 12, 32);  // resolution 32 with 16^3 voxels inside
  EXPECT_NE(error_of(b).find("wrong size"), std::string::npos) << error_of(b);
  b = good;
  put_u32(b, 12, 100000);
  EXPECT_NE(error_of(b).find("resolution 100000"), std::string::npos) << error_of(b);

  // Sealed with a correct checksum, impossible values are still rejected.
  b = good;
  put_u32(b, 16, 0x7fc00000u);  // NaN size
  reseal(b);
  EXPECT_NE(error_of(b).find("volume size"), std::string::npos) << error_of(b);
  b = good;
  put_u32(b, 24, 0x7f800000u);  // an infinite pose entry
  reseal(b);
  EXPECT_NE(error_of(b).find("not finite"), std::string::npos) << error_of(b);
  b = good;
  put_u32(b, 24, 0x40000000u);  // pose(0, 0) = 2: not a rotation
  reseal(b);
  EXPECT_NE(error_of(b).find("rotation"), std::string::npos) << error_of(b);
  b = good;
  b[kVolumeHeaderBytes + 3] = 0x80;  // voxel 0's weight negative
  reseal(b);
  EXPECT_NE(error_of(b).find("negative weight"), std::string::npos) << error_of(b);
}

TEST(VolumeFile, MissingFileAndFolderAreNamed) {
  EXPECT_THROW(read_volume_file("/nonexistent/map.vol"), InputError);
  EXPECT_THROW(read_volume_file(fs::temp_directory_path().string()), InputError);
}

TEST(AtomicFile, AFailedWriteLeavesNeitherNameBehind) {
  const std::string path = (fs::temp_directory_path() / ("hf_atomic_" + std::to_string(::getpid()))).string();
  EXPECT_EQ(partial_name("/a/b/c.json"), "/a/b/.c.json.partial");
  EXPECT_THROW(write_atomically(path, [](const std::string& tmp) {
                 std::ofstream(tmp) << "half";
                 throw InputError("disk full");
               }),
               InputError);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(partial_name(path)));
  write_atomically(path, [](const std::string& tmp) { std::ofstream(tmp) << "whole"; });
  std::ifstream in(path);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "whole");
  EXPECT_FALSE(fs::exists(partial_name(path)));
  fs::remove(path);
}

}  // namespace
}  // namespace hf::io
