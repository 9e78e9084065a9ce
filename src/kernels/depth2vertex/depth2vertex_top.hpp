#pragma once
// Synthesis top of depth2vertex (design: src/kernels/depth2vertex/depth2vertex_hw.hpp).
#include <ap_int.h>

#include "hw/hw_limits.hpp"

namespace hf {
namespace hw {

constexpr int kDepth2VertexMaxRows = kHwMaxRows, kDepth2VertexMaxCols = kHwMaxCols;

/// in: rows x cols float depths; out: rows x cols points (3 floats + pad per 128-bit word).
/// fx, fy, cx, cy: the level's intrinsics (px).
void depth2vertex_top(const float* in, ap_uint<128>* out, int rows, int cols, float fx, float fy, float cx, float cy);

}  // namespace hw
}  // namespace hf
