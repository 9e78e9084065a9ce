#pragma once
// TUM trajectory text files: "timestamp tx ty tz qx qy qz qw" per line, camera to world,
// '#' comments. The ICL-NUIM .freiburg files use the same layout with a frame index as timestamp.
#include <cstdio>
#include <string>

#include "hlsfusion/types.hpp"

namespace hf::io {

/// Throws InputError "FILE:LINE: ..." for malformed lines, non-finite values or a zero quaternion.
Trajectory read_tum_trajectory(const std::string& path);
void write_tum_trajectory(const std::string& path, const Trajectory& traj);

/// A TUM trajectory written while a run goes: one line per append(), flushed at once, so the
/// file is complete up to the last appended pose whenever the process ends (even by SIGKILL).
class TumTrajectoryWriter {
 public:
  explicit TumTrajectoryWriter(const std::string& path);  ///< truncates; InputError naming it
  ~TumTrajectoryWriter();
  TumTrajectoryWriter(const TumTrajectoryWriter&) = delete;
  TumTrajectoryWriter& operator=(const TumTrajectoryWriter&) = delete;
  void append(const TimedPose& p);

 private:
  void check();
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace hf::io
