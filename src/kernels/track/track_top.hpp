#pragma once
// Synthesis top of track (design: src/kernels/track/track_hw.hpp).
#include "hw/hw_limits.hpp"
#include "kernels/track/track_hw.hpp"

namespace hf {
namespace hw {

constexpr int kTrackMaxRows = kHwMaxRows, kTrackMaxCols = kHwMaxCols;  ///< current frame and model maps
constexpr int kTrackMaxDy = kTrackDefaultDy;  ///< track_top's scratchpad: 2 kHwTrackDy + 1 rows (41)
constexpr int kTrackWideMaxDy = kTrackMaxRows;           ///< track_top_wide's: every model row

/// in: rows x cols current-frame pixels; ref: ref_rows x ref_cols model pixels; out: rows x cols
/// results. lookups / misses: projections inside the model image, and those outside the window.
void track_top(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, TrackHwParams p, unsigned* lookups,
               unsigned* misses);
/// The same design with a scratchpad of 2 * kTrackMaxRows + 1 rows (a window that can never miss at
/// dy >= ref_rows - 1): the reference point of the window-size accuracy sweep.
void track_top_wide(const TrackInWord* in, const TrackInWord* ref, TrackWord* out, TrackHwParams p,
                    unsigned* lookups, unsigned* misses);

}  // namespace hw
}  // namespace hf
