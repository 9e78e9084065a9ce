#pragma once
// mm2m_sample's synthesis top: the sensor frame (uint16, 8 per 128-bit word) in from DRAM, the
// sampled metres (float, 4 per 128-bit word) out (mm2m_sample_hw.hpp).
#include <ap_int.h>

#include "hw/hw_limits.hpp"

namespace hf {
namespace hw {

constexpr int kMm2mMaxRows = kHwMaxSensorRows;  ///< sensor frame maximum
constexpr int kMm2mMaxCols = kHwMaxSensorCols;
constexpr int kMm2mMaxInWords = kMm2mMaxCols / 8;
constexpr int kMm2mMaxOutWords = 2 * kMm2mMaxInWords;  ///< ratio 1: two float words per input word

/// in: in_rows x in_words words (row-padded with zero pixels); out: (in_rows >> ratio_log2) rows
/// of mm2m_out_words(in_words, ratio_log2) words. ratio = 1 << ratio_log2.
void mm2m_sample_top(const ap_uint<128>* in, ap_uint<128>* out, int in_rows, int in_words, int ratio_log2,
                     float units_per_metre);

}  // namespace hw
}  // namespace hf
