// Host driver of the hw half_sample: packs the depth map 4 floats to a 128-bit word (rows padded
// with zeros), runs the C-simulated top and unpacks the 2-float output words.
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/half_sample/half_sample_top.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_scratch.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/input_checks.hpp"

namespace hf::hw {

void half_sample(HwContext& ctx, Image<float>& out, const Image<float>& in, const HalfSampleParams& p) {
  check_max("half_sample", "width", in.width, kHalfSampleMaxCols);
  check_max("half_sample", "height", in.height, kHalfSampleMaxRows);
  check_image_shape("hw half_sample", "depth image", in);
  out.resize(in.width / 2, in.height / 2);
  if (out.empty()) return;

  const int words = half_sample_words(in.width);
  std::vector<ap_uint<128> >& ibuf = ctx.scratch().words_in;
  std::vector<ap_uint<64> >& obuf = ctx.scratch().half_words_out;
  ibuf.resize(static_cast<size_t>(in.height) * words);
  obuf.resize(static_cast<size_t>(out.height) * words);
  for (int y = 0; y < in.height; ++y)
    for (int w = 0; w < words; ++w) {
      ap_uint<128> word = 0;
      for (int k = 0; k < kHalfSampleInLanes; ++k) {
        const int x = w * kHalfSampleInLanes + k;
        set_float_lane(word, k, x < in.width ? in(x, y) : 0.0f);
      }
      ibuf[static_cast<size_t>(y) * words + w] = word;
    }

  StreamHygiene h("half_sample");
  half_sample_top(ibuf.data(), obuf.data(), in.height, words, p.e_delta_m);
  h.check();

  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      out(x, y) = get_float_lane(obuf[static_cast<size_t>(y) * words + x / kHalfSampleOutLanes], x % kHalfSampleOutLanes);
  ctx.counters.calls[static_cast<int>(Kernel::half_sample)]++;
}

}  // namespace hf::hw
