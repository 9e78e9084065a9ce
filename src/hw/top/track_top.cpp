// Synthesis tops of track: read the current frame, associate it through the scratchpad, write
// the results (DATAFLOW); the model maps are read by the kernel stage's own row bursts.
#include "hw/top/track_top.hpp"

#include "hw/stream_image.hpp"

namespace hf::hw {

void track_top(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, TrackHwParams p, unsigned* lookups,
               unsigned* misses) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=307200
#pragma HLS INTERFACE m_axi port=ref offset=slave bundle=gmem1 depth=307200
#pragma HLS INTERFACE m_axi port=out offset=slave bundle=gmem2 depth=307200
#pragma HLS INTERFACE s_axilite port=p
#pragma HLS INTERFACE s_axilite port=lookups
#pragma HLS INTERFACE s_axilite port=misses
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<TrackInWord> pixels;
  hls::stream<TrackWord> results;
  read_image<kTrackMaxRows, kTrackMaxCols>(in, pixels, p.rows, p.cols);
  track_kernel<kTrackMaxRows, kTrackMaxCols, kTrackMaxRows, kTrackMaxCols, kTrackMaxDy>(pixels, results, ref, p,
                                                                                        *lookups, *misses);
  write_image<kTrackMaxRows, kTrackMaxCols>(results, out, p.rows, p.cols);
}

void track_top_wide(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, TrackHwParams p,
                    unsigned* lookups, unsigned* misses) {
  // clang-format off
#pragma HLS INTERFACE m_axi port=in offset=slave bundle=gmem0 depth=307200
#pragma HLS INTERFACE m_axi port=ref offset=slave bundle=gmem1 depth=307200
#pragma HLS INTERFACE m_axi port=out offset=slave bundle=gmem2 depth=307200
#pragma HLS INTERFACE s_axilite port=p
#pragma HLS INTERFACE s_axilite port=lookups
#pragma HLS INTERFACE s_axilite port=misses
#pragma HLS INTERFACE s_axilite port=return
#pragma HLS DATAFLOW
  // clang-format on
  hls::stream<TrackInWord> pixels;
  hls::stream<TrackWord> results;
  read_image<kTrackMaxRows, kTrackMaxCols>(in, pixels, p.rows, p.cols);
  track_kernel<kTrackMaxRows, kTrackMaxCols, kTrackMaxRows, kTrackMaxCols, kTrackWideMaxDy>(pixels, results, ref, p,
                                                                                            *lookups, *misses);
  write_image<kTrackMaxRows, kTrackMaxCols>(results, out, p.rows, p.cols);
}

}  // namespace hf::hw
