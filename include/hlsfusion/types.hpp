#pragma once
// Public value types: images, camera intrinsics, poses, the TSDF volume, input frames.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "hlsfusion/huge_page_allocator.hpp"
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

/// Where a Volume may hold a surface, for the fast raycast's empty-space skipping
/// (src/kernels/raycast/raycast_fast.cpp; the rules are in raycast_math.hpp). Sub-brick (i, j, k)
/// holds voxels [4i, 4i + 4) x [4j, 4j + 4) x [4k, 4k + 4), brick (i, j, k) the 8^3 voxels
/// [8i, 8i + 8)^3. 5 bytes per 512 voxels: 320 KiB for 256^3 (0.5 % of the voxels' 64 MiB).
struct BrickOccupancy {
  static constexpr int kShift = 3;     ///< log2 of the brick side in voxels
  static constexpr int kSubShift = 2;  ///< log2 of the sub-brick side in voxels
  int bricks = 0;                      ///< bricks per side: ceil(resolution / 8)
  int sub_bricks = 0;                  ///< sub-bricks per side: ceil(resolution / 4)
  /// Per sub-brick: bit m set when a voxel with tsdf below the skip threshold lies in the
  /// sub-brick's subset m (brick_subset_bits in raycast_math.hpp); bit 0 is the whole sub-brick.
  std::vector<uint8_t> voxel_masks;
  /// Per brick of trilinear cells (cells whose lower corner voxel lies in the brick): bit
  /// i + 2j + 4k set when its sub-brick (i, j, k) of cells may read such a voxel.
  std::vector<uint8_t> sub_cells;
  /// Per brick of cells: 0 when sub_cells is not 0, else the Chebyshev distance in bricks to
  /// the nearest such brick (at most 255).
  std::vector<uint8_t> distance;
  bool masks_valid = false;  ///< voxel_masks describe the voxels (false: the fast raycast rescans them)
  bool cells_valid = false;  ///< sub_cells and distance derived from the current voxel_masks

  /// The state of a volume whose voxels are all Voxel{} (tsdf +1): nothing to cross anywhere.
  void reset(int resolution) {
    bricks = resolution > 0 ? (resolution + (1 << kShift) - 1) >> kShift : 0;
    sub_bricks = resolution > 0 ? (resolution + (1 << kSubShift) - 1) >> kSubShift : 0;
    voxel_masks.assign(static_cast<size_t>(sub_bricks) * sub_bricks * sub_bricks, 0);
    sub_cells.assign(static_cast<size_t>(bricks) * bricks * bricks, 0);
    distance.assign(static_cast<size_t>(bricks) * bricks * bricks, 255);
    masks_valid = cells_valid = true;
  }
};

/// Which 8^3 bricks fast::integrate may leave alone (src/kernels/integrate/integrate_saturation.hpp):
/// flag 1 when every voxel of the brick sits at weight `weight` with a tsdf that integrate's
/// free-space update (f = 1) leaves unchanged, so a frame that sees only depths more than mu
/// beyond the brick changes none of its voxels. 1 byte per brick (32 KiB for 256^3).
struct SaturatedBricks {
  int bricks = 0;       ///< bricks per side: ceil(resolution / 8)
  int weight = -1;      ///< the max_weight the flags describe
  bool valid = false;   ///< false: fast::integrate rescans the voxels before trusting a flag
  std::vector<uint8_t> flags;
  long long skipped_last_call = 0;  ///< brick slabs the last fast::integrate left alone (a statistic)
  /// Per brick: the voxel (0-511, x fastest) that last failed the test, where the next starts.
  std::vector<uint16_t> witness;
};

/// Cube of resolution^3 voxels covering [0, size_m]^3 in volume (world) coordinates.
/// Voxel (x, y, z) has its centre at ((x, y, z) + 0.5) * voxel_size_m() and index x + y*N + z*N*N.
struct Volume {
  int resolution = 0;
  float size_m = 0;
  std::vector<Voxel, HugePageAllocator<Voxel>> voxels;  ///< huge pages: see huge_page_allocator.hpp
  /// Empty-space skipping cache of the fast schedule. fast::integrate keeps it up to date; any
  /// other writer leaves it stale and the next fast::raycast rescans the voxels (mutable: that
  /// raycast takes a const Volume and refreshes the cache after a change, so two threads must
  /// not fast-raycast one volume at once right after it changed).
  /// Writing voxels through the non-const at() marks it stale; code that writes `voxels` directly
  /// (or keeps a Voxel& across a fast raycast) must call invalidate_occupancy() afterwards.
  mutable BrickOccupancy occupancy;
  /// fast::integrate's cache of bricks its update cannot change; stale after any other write,
  /// exactly when `occupancy` is (at(), invalidate_occupancy(), reset()).
  mutable SaturatedBricks saturated;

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
    invalidate_occupancy();
    return voxels[index(x, y, z)];
  }
  const Voxel& at(int x, int y, int z) const { return voxels[index(x, y, z)]; }
  void reset() {
    std::fill(voxels.begin(), voxels.end(), Voxel{});
    occupancy.reset(resolution);
    saturated.valid = false;
  }
  /// Tells the fast kernels that voxels changed behind their back (see `occupancy`, `saturated`).
  void invalidate_occupancy() const {
    occupancy.masks_valid = false;
    saturated.valid = false;
  }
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
