#pragma once
// Synthesis top of track (design: src/kernels/track/track_hw.hpp).
#include "kernels/track/track_hw.hpp"

namespace hf::hw {

constexpr int kTrackMaxRows = 480, kTrackMaxCols = 640;  ///< current frame and model maps
constexpr int kTrackMaxDy = kTrackDefaultDy;             ///< track_top's scratchpad: 41 rows
constexpr int kTrackWideMaxDy = kTrackMaxRows;           ///< track_top_wide's: every model row

/// in: rows x cols current-frame pixels; ref: ref_rows x ref_cols model pixels; out: rows x cols
/// results. lookups / misses: projections inside the model image, and those outside the window.
void track_top(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, TrackHwParams p, unsigned* lookups,
               unsigned* misses);
/// The same design with a scratchpad of 2 * 480 + 1 rows (a window that can never miss at
/// dy >= ref_rows - 1): the reference point of the window-size accuracy sweep.
void track_top_wide(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, TrackHwParams p,
                    unsigned* lookups, unsigned* misses);

}  // namespace hf::hw
