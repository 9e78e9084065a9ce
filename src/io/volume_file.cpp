#include "io/volume_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"

namespace hf::io {

namespace {

// Explicit little-endian bytes: the file reads the same on any host.
void put_u32(std::vector<uint8_t>& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void put_u64(std::vector<uint8_t>& b, uint64_t v) {
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void put_f32(std::vector<uint8_t>& b, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  put_u32(b, v);
}
uint32_t get_u32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(p[i]) << (8 * i);
  return v;
}
uint64_t get_u64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}
float get_f32(const uint8_t* p) {
  const uint32_t v = get_u32(p);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}

constexpr uint32_t kMinResolution = 8, kMaxResolution = 1024;  // Config::validate's range

}  // namespace

uint64_t fnv1a64(const uint8_t* data, size_t n, uint64_t h) {
  for (size_t i = 0; i < n; ++i) h = (h ^ data[i]) * 0x100000001b3ull;
  return h;
}

std::vector<uint8_t> encode_volume(const Volume& volume, const Pose& pose) {
  const size_t count = volume.voxels.size();
  std::vector<uint8_t> b;
  b.reserve(kVolumeHeaderBytes + 4 * count + kVolumeChecksumBytes);
  for (char c : kVolumeMagic) b.push_back(static_cast<uint8_t>(c));
  put_u32(b, kVolumeVersion);
  put_u32(b, static_cast<uint32_t>(volume.resolution));
  put_f32(b, volume.size_m);
  put_u32(b, kVoxelEncodingTsdf16Weight16);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) put_f32(b, pose(r, c));
  put_u64(b, count);
  for (const Voxel& v : volume.voxels) {
    const uint16_t t = static_cast<uint16_t>(v.tsdf), w = static_cast<uint16_t>(v.weight);
    b.push_back(static_cast<uint8_t>(t));
    b.push_back(static_cast<uint8_t>(t >> 8));
    b.push_back(static_cast<uint8_t>(w));
    b.push_back(static_cast<uint8_t>(w >> 8));
  }
  put_u64(b, fnv1a64(b.data(), b.size()));
  return b;
}

SavedMap decode_volume(const uint8_t* data, size_t n, const std::string& name) {
  auto fail = [&](const std::string& why) { throw InputError(name + ": " + why); };
  if (n < kVolumeHeaderBytes + kVolumeChecksumBytes)
    fail("truncated: " + std::to_string(n) + " bytes, shorter than the " +
         std::to_string(kVolumeHeaderBytes + kVolumeChecksumBytes) + "-byte header and checksum of a volume file");
  if (std::memcmp(data, kVolumeMagic, 8) != 0) fail("not an hlsfusion volume file (no HFVOLUME magic)");
  const uint32_t version = get_u32(data + 8);
  if (version != kVolumeVersion)
    fail("volume file version " + std::to_string(version) + ", this hlsfusion reads version " +
         std::to_string(kVolumeVersion));
  const uint32_t res = get_u32(data + 12);
  const float size_m = get_f32(data + 16);
  const uint32_t encoding = get_u32(data + 20);
  if (encoding != kVoxelEncodingTsdf16Weight16)
    fail("unknown voxel encoding " + std::to_string(encoding) + " (expected 1: int16 tsdf, int16 weight)");
  if (res < kMinResolution || res > kMaxResolution)
    fail("resolution " + std::to_string(res) + " outside [" + std::to_string(kMinResolution) + ", " +
         std::to_string(kMaxResolution) + "]");
  const uint64_t count = get_u64(data + 88);
  const uint64_t expected_count = static_cast<uint64_t>(res) * res * res;
  if (count != expected_count)
    fail("wrong size: the header says " + std::to_string(count) + " voxels, resolution " + std::to_string(res) +
         " means " + std::to_string(expected_count));
  const uint64_t expected_bytes = kVolumeHeaderBytes + 4 * count + kVolumeChecksumBytes;
  if (n < expected_bytes)
    fail("truncated: " + std::to_string(n) + " bytes, a " + std::to_string(res) + "^3 volume file has " +
         std::to_string(expected_bytes));
  if (n > expected_bytes)
    fail("wrong size: " + std::to_string(n) + " bytes, a " + std::to_string(res) + "^3 volume file has " +
         std::to_string(expected_bytes) + " (trailing data)");
  const size_t body = static_cast<size_t>(expected_bytes - kVolumeChecksumBytes);
  if (fnv1a64(data, body) != get_u64(data + body)) fail("corrupted: the checksum does not match the contents");
  // A file with a correct checksum can still have been written wrong: check the values too.
  if (!std::isfinite(size_m) || !(size_m > 0)) fail("volume size " + std::to_string(size_m) + " m is not positive");
  SavedMap m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.pose(r, c) = get_f32(data + 24 + 4 * (4 * r + c));
  if (!m.pose.allFinite()) fail("the camera pose is not finite");
  if (m.pose.row(3) != Eigen::RowVector4f(0, 0, 0, 1)) fail("the camera pose's last row is not 0 0 0 1");
  const float ortho = (m.pose.topLeftCorner<3, 3>() * m.pose.topLeftCorner<3, 3>().transpose() -
                       Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff();
  if (!(ortho < 1e-3f)) fail("the camera pose's rotation is not a rotation");
  m.volume = Volume(static_cast<int>(res), size_m);
  const uint8_t* p = data + kVolumeHeaderBytes;
  for (uint64_t i = 0; i < count; ++i, p += 4) {
    Voxel& v = m.volume.voxels[i];
    v.tsdf = static_cast<int16_t>(static_cast<uint16_t>(p[0] | p[1] << 8));
    v.weight = static_cast<int16_t>(static_cast<uint16_t>(p[2] | p[3] << 8));
    if (v.weight < 0) fail("voxel " + std::to_string(i) + " has a negative weight " + std::to_string(v.weight));
  }
  m.volume.invalidate_occupancy();
  return m;
}

void write_volume_file(const std::string& path, const Volume& volume, const Pose& pose) {
  const std::vector<uint8_t> bytes = encode_volume(volume, pose);
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw InputError(path + ": write error (" + std::strerror(errno) + ")");
  });
}

SavedMap read_volume_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such volume file (or not a regular file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open volume file (" + std::strerror(errno) + ")");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path + ": cannot read volume file");
  in.seekg(0);
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw InputError(path + ": read error");
  return decode_volume(bytes.data(), bytes.size(), path);
}

}  // namespace hf::io
