#pragma once
// Synthesis top of half_sample (design: src/kernels/half_sample/half_sample_hw.hpp).
#include <ap_int.h>

#include "hw/hw_limits.hpp"

namespace hf {
namespace hw {

constexpr int kHalfSampleMaxRows = kHwMaxRows, kHalfSampleMaxCols = kHwMaxCols;
constexpr int kHalfSampleMaxWords = kHalfSampleMaxCols / 4;

/// in: in_rows x in_words words of 4 float depths (rows padded with zeros); out: in_rows / 2 rows
/// of in_words words of 2 float depths (the first in_cols / 2 of each row are the image).
void half_sample_top(const ap_uint<128>* in, ap_uint<64>* out, int in_rows, int in_words, float e_delta_m);

}  // namespace hw
}  // namespace hf
