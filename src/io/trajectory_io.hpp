#pragma once
// TUM trajectory text files: "timestamp tx ty tz qx qy qz qw" per line, camera to world,
// '#' comments. The ICL-NUIM .freiburg files use the same layout with a frame index as timestamp.
#include <string>

#include "hlsfusion/types.hpp"

namespace hf::io {

/// Throws InputError "FILE:LINE: ..." for malformed lines, non-finite values or a zero quaternion.
Trajectory read_tum_trajectory(const std::string& path);
void write_tum_trajectory(const std::string& path, const Trajectory& traj);

}  // namespace hf::io
