#include <algorithm>

#include "kernels/ref.hpp"
#include "kernels/vertex2normal/vertex2normal_math.hpp"

namespace hf::ref {

void vertex2normal(Image<Vec3f>& out, const Image<Vec3f>& v) {
  out.resize(v.width, v.height);
  for (int y = 0; y < v.height; ++y) {
    for (int x = 0; x < v.width; ++x) {
      // Neighbours are clamped at the border (SLAMBench).
      out(x, y) = vertex2normal_pixel(v(x, y), v(std::max(x - 1, 0), y), v(std::min(x + 1, v.width - 1), y),
                                      v(x, std::max(y - 1, 0)), v(x, std::min(y + 1, v.height - 1)), kInvalidNormal);
    }
  }
}

}  // namespace hf::ref
