// Vitis testbench of mm2m_sample_top (csim_design / cosim_design): an analytic 640x480 sensor
// frame with holes, sampled at ratio 2, must equal raw / 1000 in float bit for bit.
#include <cstdio>
#include <cstring>
#include <vector>

#include "kernels/mm2m_sample/mm2m_sample_top.hpp"
#include "hw/word_pack.hpp"
#include "kernels/mm2m_sample/mm2m_sample_hw.hpp"

int main() {
  using namespace hf::hw;
  const int cols = 640, rows = 480, ratio_log2 = 1;
  const float units = 1000.0f;
  std::vector<unsigned short> raw(cols * rows);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      raw[y * cols + x] = (x * 7 + y * 13) % 97 == 0 ? 0 : static_cast<unsigned short>(400 + (x * 11 + y * 5) % 4100);
  const int in_words = mm2m_in_words(cols), out_words = mm2m_out_words(in_words, ratio_log2);
  std::vector<ap_uint<128> > in(rows * in_words), out((rows >> ratio_log2) * out_words);
  for (int y = 0; y < rows; ++y)
    for (int w = 0; w < in_words; ++w) {
      ap_uint<128> word = 0;
      for (int k = 0; k < 8; ++k) set_lane<16>(word, k, ap_uint<16>(raw[y * cols + 8 * w + k]));
      in[y * in_words + w] = word;
    }
  mm2m_sample_top(in.data(), out.data(), rows, in_words, ratio_log2, units);
  int bad = 0;
  for (int y = 0; y < rows / 2; ++y)
    for (int x = 0; x < cols / 2; ++x) {
      const float expect = static_cast<float>(raw[(2 * y) * cols + 2 * x]) / units;
      const float got = get_float_lane(out[y * out_words + x / 4], x % 4);
      if (std::memcmp(&expect, &got, sizeof got) != 0 && bad++ < 5)
        std::printf("mismatch at (%d, %d): %.9g, expected %.9g\n", x, y, got, expect);
    }
  std::printf("mm2m_sample_tb: %d of %d pixels differ\n", bad, cols * rows / 4);
  return bad == 0 ? 0 : 1;
}
