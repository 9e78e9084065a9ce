// Host driver of the hw mm2m_sample: packs the sensor frame 8 pixels to a 128-bit word (rows
// padded with zero pixels), runs the C-simulated top and unpacks the 4-float output words.
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/mm2m_sample/mm2m_sample_top.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_scratch.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/mm2m_sample/mm2m_sample_hw.hpp"

namespace hf::hw {

namespace {

int ratio_log2_of(int ratio) {
  for (int l = 0; l <= 3; ++l)
    if (ratio == 1 << l) return l;
  throw InputError("hw mm2m_sample: ratio " + std::to_string(ratio) +
                              " is not one the design supports (1, 2, 4 or 8)");
}

}  // namespace

void mm2m_sample(HwContext& ctx, Image<float>& out, const Image<uint16_t>& in, const Mm2mParams& p) {
  const int ratio_log2 = ratio_log2_of(p.ratio);
  check_max("mm2m_sample", "input width", in.width, kMm2mMaxCols);
  check_max("mm2m_sample", "input height", in.height, kMm2mMaxRows);
  out.resize(in.width / p.ratio, in.height / p.ratio);
  if (out.empty()) return;

  const int in_words = mm2m_in_words(in.width), out_words = mm2m_out_words(in_words, ratio_log2);
  std::vector<ap_uint<128> >& ibuf = ctx.scratch().words_in;
  std::vector<ap_uint<128> >& obuf = ctx.scratch().words_out;
  ibuf.resize(static_cast<size_t>(in.height) * in_words);
  obuf.resize(static_cast<size_t>(out.height) * out_words);
  for (int y = 0; y < in.height; ++y) {
    const uint16_t* row = &in.data[static_cast<size_t>(y) * in.width];
    for (int w = 0; w < in_words; ++w) {
      // Two 64-bit halves of four pixels each: far cheaper in C-simulation than 8 lane writes.
      unsigned long long half[2] = {0, 0};
      for (int k = 0; k < kMm2mInLanes; ++k) {
        const int x = w * kMm2mInLanes + k;
        if (x < in.width) half[k / 4] |= static_cast<unsigned long long>(row[x]) << (16 * (k % 4));
      }
      ap_uint<128> word = half[1];
      word = (word << 64) | ap_uint<128>(half[0]);
      ibuf[static_cast<size_t>(y) * in_words + w] = word;
    }
  }

  StreamHygiene h("mm2m_sample");
  mm2m_sample_top(ibuf.data(), obuf.data(), in.height, in_words, ratio_log2, p.units_per_metre);
  h.check();

  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      out(x, y) = get_float_lane(obuf[static_cast<size_t>(y) * out_words + x / kMm2mOutLanes], x % kMm2mOutLanes);
  ctx.counters.calls[static_cast<int>(Kernel::mm2m_sample)]++;
}

}  // namespace hf::hw
