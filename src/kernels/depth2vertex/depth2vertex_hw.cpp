// Host driver of the hw depth2vertex: the float depth map is the buffer the top reads; the
// 128-bit point words it writes are unpacked into the vertex map.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/depth2vertex/depth2vertex_top.hpp"
#include "hw/word_pack.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_scratch.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/input_checks.hpp"

namespace hf::hw {

void depth2vertex(HwContext& ctx, Image<Vec3f>& out, const Image<float>& depth, const Intrinsics& K) {
  check_max("depth2vertex", "width", depth.width, kDepth2VertexMaxCols);
  check_max("depth2vertex", "height", depth.height, kDepth2VertexMaxRows);
  check_image_shape("hw depth2vertex", "depth image", depth);
  if (!(K.fx > 1.0f) || !(K.fy > 1.0f))
    throw InputError("hw depth2vertex: the design needs focal lengths above 1 px (fx " +
                                std::to_string(K.fx) + ", fy " + std::to_string(K.fy) + ")");
  // ray_t holds (x - cx) / fx within +-8 (hw_types.hpp).
  const float ray_x = std::max(std::fabs(K.cx), std::fabs(depth.width - 1 - K.cx)) / K.fx;
  const float ray_y = std::max(std::fabs(K.cy), std::fabs(depth.height - 1 - K.cy)) / K.fy;
  if (!(ray_x < 8.0f) || !(ray_y < 8.0f))
    throw InputError("hw depth2vertex: rays beyond +-8 (a field of view over 165 degrees) do not fit the "
                                "design's ray_t");
  out.resize(depth.width, depth.height);
  if (out.empty()) return;

  std::vector<ap_uint<128> >& obuf = ctx.scratch().words_out;
  obuf.resize(depth.size());
  StreamHygiene h("depth2vertex");
  depth2vertex_top(depth.data.data(), obuf.data(), depth.height, depth.width, K.fx, K.fy, K.cx, K.cy);
  h.check();
  for (size_t i = 0; i < obuf.size(); ++i) out.data[i] = unpack_point(obuf[i]);
  ctx.counters.calls[static_cast<int>(Kernel::depth2vertex)]++;
}

}  // namespace hf::hw
