#pragma once
// Synthesis top of vertex2normal (design: src/kernels/vertex2normal/vertex2normal_hw.hpp).
#include <ap_int.h>

#include "hw/hw_limits.hpp"

namespace hf {
namespace hw {

constexpr int kVertex2NormalMaxRows = kHwMaxRows, kVertex2NormalMaxCols = kHwMaxCols;

/// in: rows x cols vertices, out: rows x cols normals (3 floats + pad per 128-bit word; an
/// invalid normal has x = -2).
void vertex2normal_top(const ap_uint<128>* in, ap_uint<128>* out, int rows, int cols);

}  // namespace hw
}  // namespace hf
