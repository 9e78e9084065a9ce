// reduce of the fast schedule: rows in parallel (OpenMP), each row's inliers summed in four lanes
// of doubles by pixel position (reduce_rows.hpp) into the row's own slot; the rows are then added
// in row order, so fast::reduce of fast::track's image gives fast::track_reduce's sums bit for bit. The sums are the same whatever the thread count, and differ from ref's single running
// double sum only by rounding (measured <= 1e-13 of the sum of |terms|). Used when track and
// reduce run different schedules; with both fast, track_reduce fuses them.
#include <string>

#include "kernels/fast.hpp"
#include "kernels/reduce/reduce_math.hpp"
#include "kernels/reduce/reduce_rows.hpp"
#include "kernels/input_checks.hpp"

namespace hf::fast {

void reduce(ReduceSums& out, const Image<TrackData>& track) {
  const int w = track.width, h = track.height;
  check_image_shape("reduce", "track image", track, "elements");
  double* rows = fast_detail::thread_row_sums(h);
#pragma omp parallel for schedule(dynamic, 8)
  for (int y = 0; y < h; ++y) {
    const TrackData* t = &track.data[static_cast<size_t>(y) * w];
    fast_detail::RowSums r;
    for (int x = 0; x < w; ++x) {
      if (t[x].result >= 1) r.add_inlier(x, t[x].error, t[x].J);
      else r.add_failure(t[x].result);
    }
    r.finish(&rows[32 * static_cast<size_t>(y)]);
  }
  double s[32];
  reduce_combine(s, rows, h);
  for (int k = 0; k < 32; ++k) out.v[k] = s[k];
}

}  // namespace hf::fast
