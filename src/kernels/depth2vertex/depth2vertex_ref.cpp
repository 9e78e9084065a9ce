#include "kernels/depth2vertex/depth2vertex_math.hpp"
#include "kernels/ref.hpp"

namespace hf::ref {

void depth2vertex(Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K) {
  out.resize(depth.width, depth.height);
  const float inv_fx = 1.0f / K.fx, inv_fy = 1.0f / K.fy;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x)
      out(x, y) = depth2vertex_pixel(depth(x, y), static_cast<float>(x), static_cast<float>(y), inv_fx, inv_fy, K.cx, K.cy);
}

}  // namespace hf::ref
