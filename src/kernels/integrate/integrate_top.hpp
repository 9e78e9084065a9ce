#pragma once
// Synthesis top of integrate (design: src/kernels/integrate/integrate_hw.hpp).
#include "hw/hw_limits.hpp"
#include "kernels/integrate/integrate_hw.hpp"

namespace hf {
namespace hw {

constexpr int kIntegrateMaxRows = kHwMaxRows, kIntegrateMaxCols = kHwMaxCols;  ///< depth image (the on-chip block)
constexpr int kIntegrateMaxResolution = kHwMaxVolumeRes;                     ///< voxels per volume side

/// depth: rows x cols metres; vol: n^3 voxels, read, updated and written in place over the
/// frustum box within the slab [p.z_begin, p.z_end); visited: the box's voxel count.
void integrate_top(const float* depth, VoxelWord* vol, IntegrateHwParams p, unsigned* visited);

}  // namespace hw
}  // namespace hf
