#pragma once
// Synthesis top of integrate (design: src/kernels/integrate/integrate_hw.hpp).
#include "kernels/integrate/integrate_hw.hpp"

namespace hf::hw {

constexpr int kIntegrateMaxRows = 480, kIntegrateMaxCols = 640;  ///< depth image (the on-chip block)
constexpr int kIntegrateMaxResolution = 512;                     ///< voxels per volume side

/// depth: rows x cols metres; vol: n^3 voxels, read, updated and written in place over the
/// frustum box within the slab [p.z_begin, p.z_end); visited: the box's voxel count.
void integrate_top(const float* depth, VoxelWord* vol, IntegrateHwParams p, unsigned* visited);

}  // namespace hf::hw
