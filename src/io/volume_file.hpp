#pragma once
// The saved map: a TSDF volume and the camera pose it was left at, in one binary file
// (`run --save-volume`, `run --load-volume`, `mesh --volume`, `render --volume`). The layout is
// documented in docs/reliability.md; every field is checked on reading.
#include <cstdint>
#include <string>
#include <vector>

#include "hlsfusion/types.hpp"

namespace hf::io {

constexpr char kVolumeMagic[8] = {'H', 'F', 'V', 'O', 'L', 'U', 'M', 'E'};
constexpr uint32_t kVolumeVersion = 1;
/// Voxel encoding 1: per voxel int16 tsdf (x 32766, SLAMBench's) then int16 weight, little
/// endian, x fastest then y then z (Volume::index).
constexpr uint32_t kVoxelEncodingTsdf16Weight16 = 1;
constexpr size_t kVolumeHeaderBytes = 96;  ///< magic .. voxel count
constexpr size_t kVolumeChecksumBytes = 8;

struct SavedMap {
  Volume volume;
  Pose pose = Pose::Identity();  ///< camera to volume, after the last processed frame
};

/// FNV-1a, 64 bit: the file's checksum over every byte before it.
uint64_t fnv1a64(const uint8_t* data, size_t n, uint64_t h = 0xcbf29ce484222325ull);

/// The file's bytes (what write_volume_file writes).
std::vector<uint8_t> encode_volume(const Volume& volume, const Pose& pose);
/// Parses a file's bytes; `name` is the file named in errors. Throws InputError for a truncated,
/// corrupted (checksum), wrong-version, wrong-encoding or wrong-size file or impossible values.
SavedMap decode_volume(const uint8_t* data, size_t n, const std::string& name);

/// Writes atomically (io/atomic_file.hpp); InputError naming the file.
void write_volume_file(const std::string& path, const Volume& volume, const Pose& pose);
SavedMap read_volume_file(const std::string& path);

}  // namespace hf::io
