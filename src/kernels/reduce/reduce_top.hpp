#pragma once
// Synthesis top of reduce (design: src/kernels/reduce/reduce_hw.hpp).
#include "hw/hw_limits.hpp"
#include "kernels/reduce/reduce_hw.hpp"

namespace hf {
namespace hw {

constexpr int kReduceMaxPixels = kHwMaxPixels;

/// in: n track results; sums: the 32 accumulators (reduce_math's order) as fixed-point words.
void reduce_top(const TrackWord* in, reduce_acc_t* sums, int n);

}  // namespace hw
}  // namespace hf
