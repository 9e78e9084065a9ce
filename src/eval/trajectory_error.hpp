#pragma once
// Trajectory scoring as in the TUM RGB-D benchmark tools (evaluate_ate.py / evaluate_rpe.py).
#include <utility>
#include <vector>

#include "hlsfusion/types.hpp"

namespace hf::eval {

/// Pairs (estimate index, ground-truth index) by nearest timestamp, each used once, |dt| <= max_dt_s
/// (TUM associate.py's greedy matching by increasing |dt|), sorted by estimate index.
std::vector<std::pair<size_t, size_t>> associate(const Trajectory& estimate, const Trajectory& gt,
                                                 double max_dt_s = 0.02);

struct AteResult {
  size_t matched = 0;
  double rmse_m = 0, mean_m = 0, median_m = 0, max_m = 0;
  Eigen::Matrix4d alignment = Eigen::Matrix4d::Identity();  ///< maps estimate frame -> gt frame
};
/// Absolute trajectory error after the Horn/Umeyama rigid (no scale) alignment of the matched
/// positions. Throws InputError if fewer than 3 poses match.
AteResult ate(const Trajectory& estimate, const Trajectory& gt, double max_dt_s = 0.02);

struct RpeResult {
  size_t pairs = 0;
  double trans_rmse_m = 0;   ///< RMSE of relative translation error
  double rot_rmse_deg = 0;   ///< RMSE of relative rotation angle
};
/// Relative pose error over matched pose pairs `delta_frames` apart (1: per-frame drift).
RpeResult rpe(const Trajectory& estimate, const Trajectory& gt, size_t delta_frames = 1, double max_dt_s = 0.02);

}  // namespace hf::eval
