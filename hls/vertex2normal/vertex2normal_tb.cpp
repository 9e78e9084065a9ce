// Vitis testbench of vertex2normal_top (csim_design / cosim_design): the vertices of a curved
// surface with holes, normals by the top and by vertex2normal_pixel in float with clamped
// neighbours; the design is float throughout, so every normal must match bit for bit.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "kernels/vertex2normal/vertex2normal_top.hpp"
#include "hw/word_pack.hpp"
#include "kernels/vertex2normal/vertex2normal_hw.hpp"

/// std::clamp is C++17; Vitis compiles testbenches as C++14.
inline int clamp_i(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

int main() {
  using namespace hf::hw;
  const int cols = 320, rows = 240;
  std::vector<hf::Vec3f> v(cols * rows);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const float xm = 0.005f * (x - 160), ym = 0.005f * (y - 120);
      const float z = (x * 7 + y * 11) % 53 == 0 ? 0.0f : 2.0f + 0.3f * xm * xm - 0.2f * ym + 0.05f * std::sin(9 * xm);
      v[y * cols + x] = z == 0.0f ? hf::Vec3f{0, 0, 0} : hf::Vec3f{xm * z, ym * z, z};
    }
  std::vector<ap_uint<128> > in(cols * rows), out(cols * rows);
  for (int i = 0; i < cols * rows; ++i) in[i] = pack_point(v[i]);
  vertex2normal_top(in.data(), out.data(), rows, cols);

  int bad = 0, valid = 0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      auto at = [&](int xx, int yy) { return v[clamp_i(yy, 0, rows - 1) * cols + clamp_i(xx, 0, cols - 1)]; };
      const hf::Vec3f e =
          hf::vertex2normal_pixel(at(x, y), at(x - 1, y), at(x + 1, y), at(x, y - 1), at(x, y + 1), kHwInvalidNormal);
      const hf::Vec3f g = unpack_point(out[y * cols + x]);
      valid += e.x != kHwInvalidNormal;
      if (std::memcmp(&e, &g, sizeof e) != 0 && bad++ < 5)
        std::printf("mismatch at (%d, %d): (%g, %g, %g), expected (%g, %g, %g)\n", x, y, g.x, g.y, g.z, e.x, e.y, e.z);
    }
  std::printf("vertex2normal_tb: %d of %d normals differ (%d valid)\n", bad, cols * rows, valid);
  return bad == 0 && valid > cols * rows / 2 ? 0 : 1;
}
