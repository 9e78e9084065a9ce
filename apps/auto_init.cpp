#include "auto_init.hpp"

#include <algorithm>
#include <vector>

namespace hf::cli {

bool auto_init_fractions(const DepthFrame& frame, const Config& cfg, Eigen::Vector3f& fractions) {
  std::vector<float> xs, ys, zs;
  const Intrinsics& K = cfg.camera;
  for (int y = 0; y < frame.depth.height; y += 4) {
    for (int x = 0; x < frame.depth.width; x += 4) {
      const float d = frame.depth(x, y) / frame.units_per_metre;
      if (d <= 0) continue;
      xs.push_back((x - K.cx) / K.fx * d);
      ys.push_back((y - K.cy) / K.fy * d);
      zs.push_back(d);
    }
  }
  if (xs.size() < 16) return false;
  auto median = [](std::vector<float>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const Eigen::Vector3f centre_of_points(median(xs), median(ys), median(zs));
  // Camera at (volume centre - median point); identity rotation, so camera frame = volume axes.
  const Eigen::Vector3f cam = Eigen::Vector3f::Constant(0.5f * cfg.volume_size_m) - centre_of_points;
  fractions = (cam / cfg.volume_size_m).cwiseMax(0.02f).cwiseMin(0.98f);
  return true;
}

}  // namespace hf::cli
