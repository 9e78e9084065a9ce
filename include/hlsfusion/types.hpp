#pragma once
// Public value types: images, camera intrinsics, poses, the TSDF volume, input frames.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "hlsfusion/vec.hpp"

namespace hf {

/// Row-major image; element (x, y) is data[y * width + x].
template <class T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> data;

  Image() = default;
  Image(int w, int h, const T& fill = T{}) : width(w), height(h), data(static_cast<size_t>(w) * h, fill) {}
  /// Resizes only when the size differs, so per-frame buffers are allocated once.
  void resize(int w, int h, const T& fill = T{}) {
    if (w != width || h != height) {
      width = w;
      height = h;
      data.assign(static_cast<size_t>(w) * h, fill);
    }
  }
  T& operator()(int x, int y) { return data[static_cast<size_t>(y) * width + x]; }
  const T& operator()(int x, int y) const { return data[static_cast<size_t>(y) * width + x]; }
  size_t size() const { return data.size(); }
  bool empty() const { return data.empty(); }
};

/// Pinhole intrinsics in pixels. Pixel centres are at integer coordinates (TUM/SLAMBench).
struct Intrinsics {
  float fx = 0, fy = 0, cx = 0, cy = 0;
  /// Intrinsics of an image downsampled by `factor` (SLAMBench: K scaled by 1/factor).
  Intrinsics scaled(float factor) const { return {fx / factor, fy / factor, cx / factor, cy / factor}; }
  /// Pyramid level l is downsampled by 2^l.
  Intrinsics level(int l) const { return scaled(static_cast<float>(1 << l)); }
};

/// Camera-to-world rigid transform (SE3) as a 4x4 matrix.
using Pose = Eigen::Matrix4f;

/// The kernels' 3x4 view of a pose.
inline Rigid<float> to_rigid(const Pose& p) {
  Rigid<float> m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.r[r][c] = p(r, c);
    m.t[r] = p(r, 3);
  }
  return m;
}

/// One TSDF voxel as SLAMBench stores it: tsdf in [-1, 1] packed as int16 x 32766, weight as int16.
struct Voxel {
  int16_t tsdf = 32766;  // +1: "far in front of any surface" (empty)
  int16_t weight = 0;
  static constexpr float kScale = 32766.0f;
  float tsdf_float() const { return tsdf * (1.0f / kScale); }
  static int16_t pack(float f) { return static_cast<int16_t>(f * kScale); }
};

/// Which 8^3-voxel bricks of a Volume may hold a surface: the fast raycast skips the others
/// (empty-space skipping; src/kernels/raycast/raycast_fast.cpp, rules in raycast_math.hpp).
/// Brick (i, j, k) holds voxels [8i, 8i + 8) x [8j, 8j + 8) x [8k, 8k + 8). About 2 bytes per
/// 512 voxels (64 KiB for 256^3).
struct BrickOccupancy {
  static constexpr int kShift = 3;  ///< log2 of the brick side in voxels
  int bricks = 0;                   ///< bricks per side: ceil(resolution / 8)
  /// Per brick: bit m set when a voxel with tsdf below the skip threshold lies in the brick's
  /// subset m (brick_subset_bits in raycast_math.hpp); bit 0 is the whole brick.
  std::vector<uint8_t> voxel_masks;
  /// Per brick of trilinear cells (cells whose lower corner is a voxel of the brick): 1 when a
  /// sample there may read such a voxel. Derived from voxel_masks by the fast raycast.
  std::vector<uint8_t> cells;
  bool masks_valid = false;  ///< voxel_masks describe the voxels (false: the fast raycast rescans them)
  bool cells_valid = false;  ///< cells derived from the current voxel_masks

  /// The state of a volume whose voxels are all Voxel{} (tsdf +1): nothing to cross anywhere.
  void reset(int resolution) {
    bricks = resolution > 0 ? (resolution + (1 << kShift) - 1) >> kShift : 0;
    const size_t n = static_cast<size_t>(bricks) * bricks * bricks;
    voxel_masks.assign(n, 0);
    cells.assign(n, 0);
    masks_valid = cells_valid = true;
  }
};

/// Cube of resolution^3 voxels covering [0, size_m]^3 in volume (world) coordinates.
/// Voxel (x, y, z) has its centre at ((x, y, z) + 0.5) * voxel_size_m() and index x + y*N + z*N*N.
struct Volume {
  int resolution = 0;
  float size_m = 0;
  std::vector<Voxel> voxels;
  /// Empty-space skipping cache of the fast schedule. fast::integrate keeps it up to date; any
  /// other writer leaves it stale and the next fast::raycast rescans the voxels (mutable: that
  /// raycast takes a const Volume; so two threads must not fast-raycast one stale volume at once).
  /// Writing voxels through the non-const at() marks it stale; code that writes `voxels` directly
  /// (or keeps a Voxel& across a fast raycast) must call invalidate_occupancy() afterwards.
  mutable BrickOccupancy occupancy;

  Volume() = default;
  Volume(int res, float size) : resolution(res), size_m(size), voxels(static_cast<size_t>(res) * res * res) {
    occupancy.reset(res);
  }
  float voxel_size_m() const { return size_m / resolution; }
  size_t index(int x, int y, int z) const {
    return static_cast<size_t>(x) + static_cast<size_t>(y) * resolution +
           static_cast<size_t>(z) * resolution * resolution;
  }
  /// Mutable access may change the voxel, so it marks the occupancy cache stale.
  Voxel& at(int x, int y, int z) {
    occupancy.masks_valid = false;
    return voxels[index(x, y, z)];
  }
  const Voxel& at(int x, int y, int z) const { return voxels[index(x, y, z)]; }
  void reset() {
    std::fill(voxels.begin(), voxels.end(), Voxel{});
    occupancy.reset(resolution);
  }
  /// Tells the fast raycast that voxels changed behind its back (see `occupancy`).
  void invalidate_occupancy() const { occupancy.masks_valid = false; }
};

/// One depth frame as a sensor delivers it: raw uint16 units, `units_per_metre` of them per metre
/// (1000 for millimetres / SLAMBench .raw / 7-Scenes, 5000 for TUM and ICL-NUIM PNGs). 0 = no data.
struct DepthFrame {
  double timestamp_s = 0;
  Image<uint16_t> depth;
  float units_per_metre = 1000.0f;
};

/// A pose with its timestamp, as in TUM trajectory files (camera to world).
struct TimedPose {
  double timestamp_s = 0;
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
};
using Trajectory = std::vector<TimedPose>;

/// Error for bad input (files, parameters): the message names the file or parameter and the problem.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hf
