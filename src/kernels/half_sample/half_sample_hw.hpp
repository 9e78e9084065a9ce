#pragma once
// half_sample as a stream (thesis 4.1.3): 128-bit words of 4 float depths in, 64-bit words of 2
// float depths out, one input word per cycle (4 processing elements). Even rows go into a
// one-row line buffer; on odd rows each cycle forms a 2 x 4 window of the buffered and the
// incoming word, which is two 2x2 blocks, and evaluates ref's half_sample_sum on each in
// hs_depth_t fixed point. The division by the count (1 .. 4) is written by hand: shifts for
// 1, 2, 4 and a multiply by 1/3 for 3, instead of the 31-cycle divider HLS would build.
// Rows are padded to whole words (zeros); an odd last row is read and dropped, as ref drops it.
#include <ap_int.h>
#include <hls_stream.h>

#include "hw/hw_types.hpp"
#include "hw/line_buffer.hpp"
#include "hw/window.hpp"
#include "hw/word_pack.hpp"
#include "kernels/half_sample/half_sample_math.hpp"

namespace hf {
namespace hw {

constexpr int kHalfSampleInLanes = 4;   ///< float depths per input word
constexpr int kHalfSampleOutLanes = 2;  ///< float depths per output word

/// Input words per row of `cols` pixels; each makes one output word on odd rows.
inline int half_sample_words(int cols) { return (cols + kHalfSampleInLanes - 1) / kHalfSampleInLanes; }

/// One line-buffer entry: a word's four depths.
struct HalfSampleQuad {
  hs_depth_t v[kHalfSampleInLanes];
};

/// sum / count for count in 1 .. 4 without a divider.
inline hs_depth_t half_sample_divide(const hs_depth_t& sum, int count) {
  const hs_third_t third = 1.0 / 3.0;
  switch (count) {
    case 1: return sum;
    case 2: return sum >> 1;
    case 3: return hs_depth_t(sum * third);
    default: return sum >> 2;
  }
}

template <int MAX_ROWS, int MAX_WORDS>
void half_sample_hw(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<64> >& out, int in_rows, int in_words,
                    float e_delta_m) {
  const hs_depth_t e_delta = e_delta_m;
  const int out_rows = in_rows / 2;
  LineBuffer<HalfSampleQuad, 1, MAX_WORDS> line;
  Window<hs_depth_t, 2, kHalfSampleInLanes> win;
hs_rows:
  for (int y = 0; y < in_rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS
    // clang-format on
    const bool odd = (y & 1) == 1 && y / 2 < out_rows;
  hs_words:
    for (int w = 0; w < in_words; ++w) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_WORDS
#pragma HLS PIPELINE II=1
      // clang-format on
      const ap_uint<128> word = in.read();
      HalfSampleQuad q;
    hs_unpack:
      for (int k = 0; k < kHalfSampleInLanes; ++k) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=4 max=4
#pragma HLS UNROLL
        // clang-format on
        q.v[k] = get_float_lane(word, k);
      }
      if (!odd) {
        line.insert_bottom(q, w);
        continue;
      }
      const HalfSampleQuad above = line.getval(0, w);
    hs_window:
      for (int k = 0; k < kHalfSampleInLanes; ++k) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=4 max=4
#pragma HLS UNROLL
        // clang-format on
        win.setval(above.v[k], 0, k);
        win.setval(q.v[k], 1, k);
      }
      ap_uint<64> o = 0;
    hs_pes:
      for (int p = 0; p < kHalfSampleOutLanes; ++p) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=2 max=2
#pragma HLS UNROLL
        // clang-format on
        const hs_depth_t block[2][2] = {{win.getval(0, 2 * p), win.getval(0, 2 * p + 1)},
                                        {win.getval(1, 2 * p), win.getval(1, 2 * p + 1)}};
        hs_depth_t sum;
        int count;
        half_sample_sum(block, e_delta, sum, count);
        set_float_lane(o, p, half_sample_divide(sum, count).to_float());
      }
      out.write(o);
    }
  }
}

}  // namespace hw
}  // namespace hf
