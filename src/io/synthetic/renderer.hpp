#pragma once
// Depth rendering of the synthetic room: per-pixel sphere tracing of the scene SDF, culled by
// each primitive's screen-space bounds, followed by the Kinect noise model (docs/synthetic.md).
#include <cstdint>

#include "hlsfusion/types.hpp"
#include "io/synthetic/synthetic.hpp"

namespace hf::io::synth {

/// Counters of one render (summed over pixels, so independent of threading).
struct RenderStats {
  size_t surface_hits = 0;      ///< rays that hit a surface within max range
  size_t budget_exhausted = 0;  ///< rays that ran out of sphere-tracing steps (left missing)
};

/// One depth image in units of 1/5000 m (round(z * 5000), z along the optical axis, 0 = no data)
/// seen from `camera_to_world` with `opts`' size, intrinsics and noise. A pure function of its
/// arguments: `noise_key` (the frame index for datasets) and opts.noise.seed pick the noise.
/// `brute_force` disables the culling (every primitive is tested by every ray): the oracle the
/// tests compare the culled renderer with.
Image<uint16_t> render_depth(const SyntheticScene& scene, const SyntheticOptions& opts, const Pose& camera_to_world,
                             uint64_t noise_key, RenderStats* stats = nullptr, bool brute_force = false);

/// Depth units per metre of render_depth (ICL-NUIM / TUM PNG convention).
constexpr float kSyntheticUnitsPerMetre = 5000.0f;

}  // namespace hf::io::synth
