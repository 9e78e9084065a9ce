#include "kernels/reduce/reduce_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

// Accumulates in double: the oracle must not lose the small terms of a 640x480 sum.
void reduce(ReduceSums& out, const Image<TrackData>& track) {
  double s[32] = {};
  for (const TrackData& t : track.data) reduce_accumulate(s, t.result, t.error, t.J);
  for (int i = 0; i < 32; ++i) out.v[i] = s[i];
}

}  // namespace hf::ref
