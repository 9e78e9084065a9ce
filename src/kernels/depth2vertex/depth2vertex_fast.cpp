// depth2vertex of the fast schedule: rows in parallel (OpenMP, static schedule), each a plain loop
// over depth2vertex_pixel with the reciprocal focal lengths computed once per call, as ref does.
// Same floats in the same order, so the output equals ref bit for bit.
#include <cmath>
#include <string>

#include "kernels/depth2vertex/depth2vertex_math.hpp"
#include "kernels/fast.hpp"
#include "kernels/input_checks.hpp"

namespace hf::fast {

void depth2vertex(Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K) {
  check_image_shape("depth2vertex", "depth image", depth);
  if (!(K.fx != 0.0f) || !(K.fy != 0.0f) || !std::isfinite(K.fx) || !std::isfinite(K.fy) || !std::isfinite(K.cx) ||
      !std::isfinite(K.cy))
    throw InputError("depth2vertex: intrinsics must be finite with non-zero focal lengths (fx " +
                     std::to_string(K.fx) + ", fy " + std::to_string(K.fy) + ")");
  out.resize(depth.width, depth.height);
  const int w = depth.width, h = depth.height;
  const float inv_fx = 1.0f / K.fx, inv_fy = 1.0f / K.fy, cx = K.cx, cy = K.cy;
  const float* src = depth.data.data();
  Vec3f* dst = out.data.data();
#pragma omp parallel for schedule(static) if (static_cast<long long>(w) * h >= kPyramidMinParallelPixels)
  for (int y = 0; y < h; ++y) {
    const float* d = src + static_cast<size_t>(y) * w;
    Vec3f* o = dst + static_cast<size_t>(y) * w;
    const float fy = static_cast<float>(y);
    for (int x = 0; x < w; ++x) o[x] = depth2vertex_pixel(d[x], static_cast<float>(x), fy, inv_fx, inv_fy, cx, cy);
  }
}

}  // namespace hf::fast
