// Synthesis tops of track: read the current frame, associate it through the scratchpad, write
// the results (DATAFLOW); the model maps are read by the kernel stage's own row bursts. The two
// tops differ only in the scratchpad's size.
#include "kernels/track/track_top.hpp"

#include "hw/stream_image.hpp"

namespace hf {
namespace hw {

namespace {

/// The three stages; inlined into each top, whose DATAFLOW region they become.
template <int MAX_DY>
void track_stages(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, const TrackHwParams& p,
                  unsigned* lookups, unsigned* misses) {
  // clang-format off
#pragma HLS INLINE
  // clang-format on
  hls::stream<TrackInWord> pixels("track_pixels");
  hls::stream<TrackWord> results("track_results");
  read_image<kTrackMaxRows, kTrackMaxCols>(in, pixels, p.rows, p.cols);
  track_kernel<kTrackMaxRows, kTrackMaxCols, kTrackMaxRows, kTrackMaxCols, MAX_DY>(pixels, results, ref, p, *lookups,
                                                                                   *misses);
  write_image<kTrackMaxRows, kTrackMaxCols>(results, out, p.rows, p.cols);
}

}  // namespace

// Both tops share one interface: AXI masters for the frame, the model and the results,
// AXI-lite for the parameters and the two counters.
// clang-format off
#define HF_TRACK_TOP_INTERFACE                                                      \
  _Pragma("HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=kHwDepthImage")   \
  _Pragma("HLS INTERFACE m_axi port=ref offset=slave bundle=gmem1 depth=kHwDepthImage")  \
  _Pragma("HLS INTERFACE m_axi port=out offset=slave bundle=gmem2 depth=kHwDepthImage")  \
  _Pragma("HLS INTERFACE s_axilite port=p")                                       \
  _Pragma("HLS INTERFACE s_axilite port=lookups")                                 \
  _Pragma("HLS INTERFACE s_axilite port=misses")                                  \
  _Pragma("HLS INTERFACE s_axilite port=return")                                  \
  _Pragma("HLS DATAFLOW")
// clang-format on

void track_top(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, TrackHwParams p, unsigned* lookups,
               unsigned* misses) {
  HF_TRACK_TOP_INTERFACE
  track_stages<kTrackMaxDy>(in, ref, out, p, lookups, misses);
}

void track_top_wide(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, TrackHwParams p,
                    unsigned* lookups, unsigned* misses) {
  HF_TRACK_TOP_INTERFACE
  track_stages<kTrackWideMaxDy>(in, ref, out, p, lookups, misses);
}

}  // namespace hw
}  // namespace hf
