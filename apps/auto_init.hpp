#pragma once
#include "hlsfusion/config.hpp"

namespace hf::cli {

/// `--init-pose auto`: camera start (fractions of the volume size) that puts the median of the
/// first frame's back-projected points at the volume centre, clamped inside the volume, so a new
/// user's scene lands in the volume whatever its depth range. Returns false when the frame has
/// no valid depth (the caller keeps the default).
bool auto_init_fractions(const DepthFrame& frame, const Config& cfg, Eigen::Vector3f& fractions);

}  // namespace hf::cli
