// Host driver of the hw track: packs the current frame and the model maps into the buffers
// track_top reads over AXI (vertex and normal side by side), runs the C-simulated top and
// unpacks the results into TrackData.
#include <cstring>
#include <string>
#include <vector>

#include "kernels/track/track_top.hpp"
#include "kernels/camera_math.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_scratch.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/track/track_hw_options.hpp"

namespace hf::hw {

namespace {

static_assert(sizeof(TrackWord) == sizeof(TrackData), "TrackWord must mirror TrackData");
static_assert(kTrackInvalidNormal == kInvalidNormal, "the hw track's invalid normal must be kernels.hpp's");

void pack(std::vector<TrackInWord>& dst, const Image<Vec3f>& vertex, const Image<Vec3f>& normal) {
  dst.resize(vertex.size());
  for (size_t i = 0; i < vertex.size(); ++i) dst[i] = {vertex.data[i], normal.data[i]};
}

void check_sizes(const Image<Vec3f>& a, const Image<Vec3f>& b, const char* what) {
  if (a.width != b.width || a.height != b.height || a.size() != b.size() ||
      a.size() != static_cast<size_t>(a.width) * static_cast<size_t>(a.height))
    throw InputError(std::string("hw track: ") + what + " vertex map is " + std::to_string(a.width) + "x" +
                     std::to_string(a.height) + ", its normal map " + std::to_string(b.width) + "x" +
                     std::to_string(b.height));
}

}  // namespace

void track_with_window(HwContext& ctx, Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
                       const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose,
                       const Pose& ref_pose, const Intrinsics& ref_K, const TrackParams& p, int dy,
                       TrackMissStats* stats) {
  check_sizes(vertex, normal, "current");
  check_sizes(ref_vertex, ref_normal, "model");
  check_max("track", "width", vertex.width, kTrackMaxCols);
  check_max("track", "height", vertex.height, kTrackMaxRows);
  check_max("track", "model width", ref_vertex.width, kTrackMaxCols);
  check_max("track", "model height", ref_vertex.height, kTrackMaxRows);
  check_max("track", "window dy", dy, kTrackWideMaxDy);
  out.resize(vertex.width, vertex.height);
  TrackMissStats s;
  if (!vertex.empty() && !ref_vertex.empty()) {
    HwScratch& b = ctx.scratch();
    pack(b.track_in, vertex, normal);
    pack(b.track_ref, ref_vertex, ref_normal);
    b.track_out.resize(vertex.size());
    TrackHwParams hp{};
    hp.rows = vertex.height;
    hp.cols = vertex.width;
    hp.ref_rows = ref_vertex.height;
    hp.ref_cols = ref_vertex.width;
    hp.dy = dy;
    to_array(hp.pose, to_rigid(pose));
    to_array(hp.view, model_view(ref_pose, ref_K));
    hp.dist_threshold_m = p.dist_threshold_m;
    hp.normal_threshold = p.normal_threshold;
    unsigned lookups = 0, misses = 0;
    StreamHygiene h("track");
    if (dy <= kTrackMaxDy) track_top(b.track_in.data(), b.track_ref.data(), b.track_out.data(), hp, &lookups, &misses);
    else track_top_wide(b.track_in.data(), b.track_ref.data(), b.track_out.data(), hp, &lookups, &misses);
    h.check();
    std::memcpy(static_cast<void*>(out.data.data()), b.track_out.data(), b.track_out.size() * sizeof(TrackWord));
    s.lookups = lookups;
    s.misses = misses;
  } else {
    // No model image: every pixel with input projects outside it (ref's -2), the rest has none.
    for (size_t i = 0; i < vertex.size(); ++i) {
      out.data[i] = TrackData{};
      out.data[i].result = valid_normal(normal.data[i]) ? kTrackOutsideImage : kTrackNoInput;
    }
  }
  HwCounters& c = ctx.counters;
  c.track_lookups += s.lookups;
  c.track_scratchpad_misses += s.misses;
  ++c.calls[static_cast<int>(Kernel::track)];
  if (stats) *stats = s;
}

void track(HwContext& ctx, Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
           const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose, const Pose& ref_pose,
           const Intrinsics& ref_K, const TrackParams& p) {
  track_with_window(ctx, out, vertex, normal, ref_vertex, ref_normal, pose, ref_pose, ref_K, p, kTrackDefaultDy);
}

}  // namespace hf::hw
