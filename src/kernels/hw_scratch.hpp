#pragma once
// The hw drivers' AXI buffers, one set per HwContext (include/hlsfusion/hw_context.hpp): host code,
// never included by a design. Each vector is the DRAM region a top reads or writes; kept across
// calls so that repeated sizes allocate nothing.
#include <vector>

#include <ap_int.h>

#include "hlsfusion/hw_context.hpp"
#include "hw/hw_types.hpp"
#include "kernels/track/track_hw.hpp"

namespace hf {
namespace hw {

struct HwScratch {
  std::vector<ap_uint<128> > words_in, words_out;  ///< mm2m_sample, half_sample (in), depth2vertex, vertex2normal
  std::vector<ap_uint<64> > half_words_out;        ///< half_sample's 2-float output words
  std::vector<float> depth;                        ///< integrate's depth frame (NaN -> 0)
  std::vector<TrackInWord> track_in, track_ref;    ///< track's current frame and model maps
  std::vector<TrackWord> track_out, reduce_in;     ///< track's results, reduce's input
};

}  // namespace hw
}  // namespace hf
