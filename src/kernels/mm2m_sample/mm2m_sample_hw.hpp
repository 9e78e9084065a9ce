#pragma once
// mm2m_sample as a stream (thesis 4.1.1): 128-bit words of 8 uint16 pixels in, 128-bit words of
// 4 floats out, one input word per cycle (8 processing elements), float arithmetic as ref
// (mm2m_pixel), so the output equals ref bit for bit.
//
// Every input word is read, whether or not it holds a kept pixel: a stream has no random access.
// Of each kept row (y % ratio == 0) the pixels x % ratio == 0 pass: 4 per word at ratio 2 (all go
// through 4 dividers at once), 2 at ratio 4, 1 at ratio 8, collected into 4-float output words;
// at ratio 1 a word's 8 pixels leave as two output words, half a word per cycle. Rows are padded
// to whole words: the input's last word with zeros, the output's with zeros (mm2m_out_words).
#include <ap_int.h>
#include <hls_stream.h>

#include "hw/word_pack.hpp"
#include "kernels/mm2m_sample/mm2m_sample_math.hpp"

namespace hf {
namespace hw {

constexpr int kMm2mInLanes = 8;   ///< uint16 pixels per input word
constexpr int kMm2mOutLanes = 4;  ///< float pixels per output word

/// Input words per row of `in_cols` pixels.
inline int mm2m_in_words(int in_cols) { return (in_cols + kMm2mInLanes - 1) / kMm2mInLanes; }
/// Output words per kept row: every input word contributes 8 / ratio lanes.
inline int mm2m_out_words(int in_words, int ratio_log2) {
  return (in_words * (kMm2mInLanes >> ratio_log2) + kMm2mOutLanes - 1) / kMm2mOutLanes;
}

/// MAX_ROWS / MAX_WORDS: the input's maximum rows and words per row. ratio = 1 << ratio_log2
/// (0 .. 3); out_rows = in_rows >> ratio_log2 rows of mm2m_out_words words are written.
template <int MAX_ROWS, int MAX_WORDS>
void mm2m_sample_hw(hls::stream<ap_uint<128> >& in, hls::stream<ap_uint<128> >& out, int in_rows, int in_words,
                    int ratio_log2, float units_per_metre) {
  const int ratio = 1 << ratio_log2;
  const int out_rows = in_rows >> ratio_log2;
  const int per_word = kMm2mInLanes >> ratio_log2;  // kept pixels per input word (8, 4, 2, 1)
  const int iters = ratio_log2 == 0 ? 2 * in_words : in_words;
mm2m_rows:
  for (int y = 0; y < in_rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS
    // clang-format on
    const bool keep = (y & (ratio - 1)) == 0 && (y >> ratio_log2) < out_rows;
    ap_uint<128> word = 0;
    ap_uint<128> acc = 0;
  mm2m_words:
    for (int t = 0; t < iters; ++t) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=2*MAX_WORDS
#pragma HLS PIPELINE II=1
      // clang-format on
      if (ratio_log2 != 0 || (t & 1) == 0) word = in.read();
      // The four pixels this cycle divides: half a word at ratio 1, else the even lanes.
      float q[kMm2mOutLanes];
    mm2m_pes:
      for (int k = 0; k < kMm2mOutLanes; ++k) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=4 max=4
#pragma HLS UNROLL
        // clang-format on
        const int lane = ratio_log2 == 0 ? 4 * (t & 1) + k : 2 * k;
        const ap_uint<16> raw = get_lane<16>(word, lane);
        q[k] = mm2m_pixel<float>(static_cast<uint16_t>(raw.to_uint()), units_per_metre);
      }
      if (!keep) continue;
      if (ratio_log2 <= 1) {
      mm2m_pack4:
        for (int k = 0; k < kMm2mOutLanes; ++k) {
          // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=4 max=4
#pragma HLS UNROLL
          // clang-format on
          set_float_lane(acc, k, q[k]);
        }
        out.write(acc);
        continue;
      }
      // ratio 4: q[0], q[2] (lanes 0, 4); ratio 8: q[0] (lane 0), placed after the earlier words'.
      const int base = (t * per_word) & (kMm2mOutLanes - 1);
      set_float_lane(acc, base, q[0]);
      if (per_word == 2) set_float_lane(acc, base + 1, q[2]);
      const bool full = (((t + 1) * per_word) & (kMm2mOutLanes - 1)) == 0;
      if (full || t == iters - 1) {
        out.write(acc);
        acc = 0;
      }
    }
  }
}

}  // namespace hw
}  // namespace hf
