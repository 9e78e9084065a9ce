#pragma once
// Saturated bricks: where fast::integrate may skip a whole 8^3 brick and still equal ref.
//
// A voxel at the weight cap whose packed tsdf is a fixed point of integrate_voxel's update with
// f = 1 (free space) is left exactly as it is by every frame that puts it more than mu in front
// of its pixel's depth: w stays max_w, and (w tsdf + 1) / (w + 1) packs back to the same value
// (1, and a few values just below it that the truncating pack returns to). Long runs reach that
// state over most of the room's free space (every visible free voxel gains weight each frame),
// and then most of integrate's per-voxel work changes nothing. A brick is skipped when (a) every
// voxel in it is in that state (Volume::saturated, kept by fast::integrate) and (b) the frame
// sees, over the brick's whole pixel footprint, only holes or depths more than mu beyond its
// deepest voxel, bounds taken on the exact voxel centres widened by the float error of ref's
// positions: then each of its voxels is outside the image, on a hole, or gets f = 1.
#include <cstdint>
#include <vector>

#include "hlsfusion/types.hpp"

namespace hf::fast {

/// The packed tsdf values that integrate's update with f = 1 at weight max_weight maps to
/// themselves (computed with integrate_voxel and Voxel::pack, ref's own operations).
class FreeSpaceFixedPoints {
 public:
  explicit FreeSpaceFixedPoints(int max_weight);
  int max_weight() const { return max_weight_; }
  bool voxel_saturated(const Voxel& v) const {
    return v.weight == max_weight_ && fixed_[static_cast<uint16_t>(v.tsdf)] != 0;
  }

 private:
  int max_weight_;
  std::vector<uint8_t> fixed_;  // indexed by the tsdf's 16 bits
};

/// The calling thread's table for max_weight (rebuilt only when max_weight changes).
const FreeSpaceFixedPoints& free_space_fixed_points(int max_weight);

/// Whether every voxel of brick (bx, by, bz) is saturated, testing from voxel `witness` (0-511,
/// x fastest) on and round: a brick that failed there before usually fails there again, so a
/// test costs one voxel until the brick is nearly saturated. Leaves witness at the voxel that failed.
bool brick_saturated(const Volume& vol, int bx, int by, int bz, const FreeSpaceFixedPoints& fixed,
                     uint16_t& witness);

/// Recomputes every brick's flag from the voxels and marks vol.saturated valid for fixed's weight.
void rescan_saturated(Volume& vol, const FreeSpaceFixedPoints& fixed);

/// Per 8x8-pixel tile, the smallest depth that can update a voxel (0 and NaN pixels never do:
/// +inf where the tile has none).
class DepthTileMinima {
 public:
  static constexpr int kShift = 3;
  void build(const Image<float>& depth);
  /// The smallest over the tiles covering pixels [u0, u1] x [v0, v1] (inside the image).
  float min_over(int u0, int v0, int u1, int v1) const;

 private:
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<float> min_;
};

/// The frame's side of the test: the camera-frame centre of voxel (x, y, z) is exactly
/// P0 + x E[.][0] + y E[.][1] + z E[.][2], and ref's float position lies within delta of it in
/// each coordinate.
struct FreeSpaceTest {
  double P0[3], E[3][3], delta;
  double fx, fy, cu, cv;  // cu = cx + 1/2, cv = cy + 1/2 (integrate_pixel's offsets)
  int width, height;
  double mu;
  const DepthTileMinima* tiles;

  /// True when every voxel centre in [x0, x1] x [y0, y1] x [z0, z1] (inclusive) lies outside the
  /// image, on a hole, or more than mu (with rounding margin) in front of every depth its pixel
  /// can read: ref's update gives each of them f = 1 or leaves it alone.
  bool all_free(int x0, int x1, int y0, int y1, int z0, int z1) const;
};

}  // namespace hf::fast
