// vertex2normal of the fast schedule: rows in parallel (OpenMP, static schedule). Interior pixels
// read their four neighbours straight from the rows above, below and beside; only the border
// (first and last row and column) clamps. Every pixel is vertex2normal_pixel on the same
// neighbours as ref, so the output equals ref bit for bit.
#include <algorithm>
#include <string>

#include "kernels/fast.hpp"
#include "kernels/vertex2normal/vertex2normal_math.hpp"
#include "kernels/input_checks.hpp"

namespace hf::fast {

void vertex2normal(Image<Vec3f>& out, const Image<Vec3f>& v) {
  check_image_shape("vertex2normal", "vertex map", v);
  out.resize(v.width, v.height);
  const int w = v.width, h = v.height;
  const Vec3f* src = v.data.data();
  Vec3f* dst = out.data.data();
#pragma omp parallel for schedule(static) if (static_cast<long long>(w) * h >= kPyramidMinParallelPixels)
  for (int y = 0; y < h; ++y) {
    const Vec3f* mid = src + static_cast<size_t>(y) * w;
    const Vec3f* up = src + static_cast<size_t>(std::max(y - 1, 0)) * w;
    const Vec3f* down = src + static_cast<size_t>(std::min(y + 1, h - 1)) * w;
    Vec3f* o = dst + static_cast<size_t>(y) * w;
    // Row clamping is in up/down; columns clamp only at x = 0 and x = w - 1.
    auto border_pixel = [&](int x) {
      o[x] = vertex2normal_pixel(mid[x], mid[std::max(x - 1, 0)], mid[std::min(x + 1, w - 1)], up[x], down[x],
                                 kInvalidNormal);
    };
    if (w > 0) border_pixel(0);
    for (int x = 1; x < w - 1; ++x)
      o[x] = vertex2normal_pixel(mid[x], mid[x - 1], mid[x + 1], up[x], down[x], kInvalidNormal);
    if (w > 1) border_pixel(w - 1);
  }
}

}  // namespace hf::fast
