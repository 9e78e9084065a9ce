// Host driver of the hw reduce: copies the track image into the buffer reduce_top reads, runs the
// C-simulated top and converts its 32 fixed-point sums to doubles.
#include <cstring>
#include <string>
#include <vector>

#include "kernels/reduce/reduce_top.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_scratch.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/input_checks.hpp"

namespace hf::hw {

static_assert(sizeof(TrackWord) == sizeof(TrackData), "TrackWord must mirror TrackData");

void reduce(HwContext& ctx, ReduceSums& out, const Image<TrackData>& track) {
  check_image_shape("hw reduce", "track image", track, "elements");
  check_max("reduce", "pixels", static_cast<int>(track.size()), kReduceMaxPixels);
  std::vector<TrackWord>& in = ctx.scratch().reduce_in;
  in.resize(track.size());
  if (!in.empty()) std::memcpy(static_cast<void*>(in.data()), track.data.data(), in.size() * sizeof(TrackWord));
  reduce_acc_t sums[32];
  StreamHygiene h("reduce");
  reduce_top(in.data(), sums, static_cast<int>(in.size()));
  h.check();
  for (int k = 0; k < 32; ++k) out.v[k] = sums[k].to_double();
  ++ctx.counters.calls[static_cast<int>(Kernel::reduce)];
}

}  // namespace hf::hw
