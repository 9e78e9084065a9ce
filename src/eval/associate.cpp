// Timestamp association of two trajectories (TUM RGB-D tools, associate.py).
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "eval/trajectory_error.hpp"

namespace hf::eval {
namespace {

void check_timestamps(const Trajectory& traj, const char* name) {
  for (size_t i = 0; i < traj.size(); ++i)
    if (!std::isfinite(traj[i].timestamp_s))
      throw InputError(std::string(name) + " trajectory: pose " + std::to_string(i) + " has a non-finite timestamp");
}

}  // namespace

/// associate.py: all pairs with |t_est - t_gt| <= max_dt, accepted greedily by increasing |dt|
/// while both sides are unused.
std::vector<std::pair<size_t, size_t>> associate(const Trajectory& estimate, const Trajectory& gt, double max_dt_s) {
  if (!(max_dt_s >= 0) || !std::isfinite(max_dt_s))
    throw InputError("associate: max_dt " + std::to_string(max_dt_s) + " s must be a finite value >= 0");
  check_timestamps(estimate, "estimate");
  check_timestamps(gt, "ground-truth");

  // Ground truth sorted by time, so each estimate's candidates are one contiguous window.
  std::vector<size_t> gt_order(gt.size());
  for (size_t j = 0; j < gt.size(); ++j) gt_order[j] = j;
  std::stable_sort(gt_order.begin(), gt_order.end(),
                   [&](size_t a, size_t b) { return gt[a].timestamp_s < gt[b].timestamp_s; });

  std::vector<std::tuple<double, size_t, size_t>> candidates;  // (|dt|, estimate, gt)
  for (size_t i = 0; i < estimate.size(); ++i) {
    const double t = estimate[i].timestamp_s;
    auto it = std::lower_bound(gt_order.begin(), gt_order.end(), t - max_dt_s,
                               [&](size_t j, double v) { return gt[j].timestamp_s < v; });
    for (; it != gt_order.end() && gt[*it].timestamp_s <= t + max_dt_s; ++it) {
      const double dt = std::abs(gt[*it].timestamp_s - t);
      if (dt <= max_dt_s) candidates.emplace_back(dt, i, *it);
    }
  }
  std::sort(candidates.begin(), candidates.end());

  std::vector<char> est_used(estimate.size(), 0), gt_used(gt.size(), 0);
  std::vector<std::pair<size_t, size_t>> matches;
  for (const auto& [dt, i, j] : candidates) {
    if (est_used[i] || gt_used[j]) continue;
    est_used[i] = gt_used[j] = 1;
    matches.emplace_back(i, j);
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

}  // namespace hf::eval
