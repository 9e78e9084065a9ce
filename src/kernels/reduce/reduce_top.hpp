#pragma once
// Synthesis top of reduce (design: src/kernels/reduce/reduce_hw.hpp).
#include "kernels/reduce/reduce_hw.hpp"

namespace hf::hw {

constexpr int kReduceMaxPixels = 640 * 480;

/// in: n track results; sums: the 32 accumulators (reduce_math's order) as fixed-point words.
void reduce_top(const TrackWord* in, reduce_acc_t* sums, int n);

}  // namespace hf::hw
