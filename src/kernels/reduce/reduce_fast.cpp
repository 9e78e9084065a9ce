// PLACEHOLDER: forwards to ref until the fast schedule of reduce is written (issue 4).
#include "kernels/fast.hpp"
#include "kernels/ref.hpp"

namespace hf::fast {

void reduce(ReduceSums& out, const Image<TrackData>& track) { ref::reduce(out, track); }

}  // namespace hf::fast
