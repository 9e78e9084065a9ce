// reduce of the fast schedule: rows in parallel (OpenMP, static schedule), each summing its pixels
// in double into its own slot; the rows are then added in row order. The sums are the same whatever
// the thread count, and differ from ref's single running double sum only by rounding (relative
// ~1e-15). Used when track and reduce run different schedules; otherwise track_reduce fuses them.
#include <vector>

#include "kernels/fast.hpp"
#include "kernels/reduce/reduce_math.hpp"

namespace hf::fast {

void reduce(ReduceSums& out, const Image<TrackData>& track) {
  const int w = track.width, h = track.height;
  if (track.size() != static_cast<size_t>(w) * static_cast<size_t>(h))
    throw InputError("reduce: track image is " + std::to_string(w) + "x" + std::to_string(h) + " but holds " +
                     std::to_string(track.size()) + " elements");
  // 32 partial sums per row, owned by the calling thread and grown only when a taller image comes.
  static thread_local std::vector<double> rows;
  if (rows.size() < 32 * static_cast<size_t>(h)) rows.resize(32 * static_cast<size_t>(h));
  double* part = rows.data();
#pragma omp parallel for schedule(static)
  for (int y = 0; y < h; ++y) {
    const TrackData* t = &track.data[static_cast<size_t>(y) * w];
    double s[32] = {};
    for (int x = 0; x < w; ++x) reduce_accumulate(s, t[x].result, t[x].error, t[x].J);
    for (int k = 0; k < 32; ++k) part[32 * static_cast<size_t>(y) + k] = s[k];
  }
  double s[32];
  reduce_combine(s, part, h);
  for (int k = 0; k < 32; ++k) out.v[k] = s[k];
}

}  // namespace hf::fast
