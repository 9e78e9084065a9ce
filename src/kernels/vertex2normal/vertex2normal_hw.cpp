// Host driver of the hw vertex2normal: packs the vertex map into 128-bit point words, runs the
// C-simulated top and unpacks the normals.
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/vertex2normal/vertex2normal_top.hpp"
#include "kernels/hw.hpp"
#include "kernels/hw_scratch.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/vertex2normal/vertex2normal_hw.hpp"
#include "kernels/input_checks.hpp"

namespace hf::hw {

static_assert(kHwInvalidNormal == kInvalidNormal, "the hw vertex2normal's invalid normal must be kernels.hpp's");

void vertex2normal(HwContext& ctx, Image<Vec3f>& out, const Image<Vec3f>& vertex) {
  check_max("vertex2normal", "width", vertex.width, kVertex2NormalMaxCols);
  check_max("vertex2normal", "height", vertex.height, kVertex2NormalMaxRows);
  check_image_shape("hw vertex2normal", "vertex map", vertex, "points");
  out.resize(vertex.width, vertex.height);
  if (out.empty()) return;

  std::vector<ap_uint<128> >& ibuf = ctx.scratch().words_in;
  std::vector<ap_uint<128> >& obuf = ctx.scratch().words_out;
  ibuf.resize(vertex.size());
  obuf.resize(vertex.size());
  for (size_t i = 0; i < ibuf.size(); ++i) ibuf[i] = pack_point(vertex.data[i]);
  StreamHygiene h("vertex2normal");
  vertex2normal_top(ibuf.data(), obuf.data(), vertex.height, vertex.width);
  h.check();
  for (size_t i = 0; i < obuf.size(); ++i) out.data[i] = unpack_point(obuf[i]);
  ctx.counters.calls[static_cast<int>(Kernel::vertex2normal)]++;
}

}  // namespace hf::hw
