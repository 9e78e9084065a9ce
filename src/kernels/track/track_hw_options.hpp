#pragma once
// Options of the hw track beyond hw.hpp's signature: the scratchpad's window (the thesis's
// accuracy / BRAM trade-off) and the call's own miss statistics.
#include <cstdint>

#include "hlsfusion/hw_context.hpp"
#include "hlsfusion/kernels.hpp"

namespace hf {
namespace hw {

/// Model-map lookups of one call: projections inside the model image, and those whose row lay
/// outside the scratchpad window (given kTrackNoModel, -3).
struct TrackMissStats {
  uint64_t lookups = 0;
  uint64_t misses = 0;
};

/// hw::track with a scratchpad of 2 dy + 1 model rows centred on the current row (hw::track uses
/// dy = 20, the thesis's 41 rows). 0 <= dy <= 20 runs track_top; 20 < dy <= 480 runs
/// track_top_wide (dy >= model rows - 1 never misses). Adds to ctx.counters like hw::track; fills
/// *stats when given.
void track_with_window(HwContext& ctx, Image<TrackData>& out, const Image<Vec3f>& vertex, const Image<Vec3f>& normal,
                       const Image<Vec3f>& ref_vertex, const Image<Vec3f>& ref_normal, const Pose& pose,
                       const Pose& ref_pose, const Intrinsics& ref_K, const TrackParams& p, int dy,
                       TrackMissStats* stats = nullptr);

}  // namespace hw
}  // namespace hf
