#pragma once
// raycast's synthesis top (design: src/kernels/raycast/raycast_hw.hpp).
#include "kernels/raycast/raycast_hw.hpp"

namespace hf {
namespace hw {

/// Casts rows [args.row_begin, args.row_end) of a vertex / normal map (3 floats per pixel,
/// row-major, args.cols per row) from the volume (args.res^3 voxels, x fastest) with the empty-
/// brick bitmap (one bit per brick of 8^3 cells; raycast_empty_bricks() in raycast_hw.cpp).
/// *steps: march iterations other than refills; *fetches: bricks refilled from DRAM.
void raycast_top(const VoxelWord* volume, const unsigned* empty_bricks, float* vertex, float* normal,
                 RaycastArgs args, unsigned* steps, unsigned* fetches);

}  // namespace hw
}  // namespace hf
