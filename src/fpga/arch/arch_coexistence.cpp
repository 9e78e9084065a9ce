// Coexistence (thesis section 5.3, figures 5.4 and 5.6a): the five per-kernel accelerators side by
// side, each its own m_axi top with its own DMA / HP port, multi-modal per level through their
// runtime sizes. The PS plays figure 5.6a's schedule: it starts each accelerator on a level as
// soon as that level's input is in DRAM, and between two accelerators it re-lays the buffer when
// their word formats differ (with rows of whole words, as at 320 / 160 / 80 columns, that is a
// plain reinterpretation of the same bytes).
#include <stdexcept>
#include <vector>

#include "fpga/arch/arch_common.hpp"
#include "fpga/arch/designs.hpp"
#include "kernels/hw_driver_util.hpp"
#include "kernels/mm2m_sample/mm2m_sample_hw.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"
// The five per-kernel synthesis tops, in one place.
#include "kernels/bilateral_filter/bilateral_filter_top.hpp"
#include "kernels/depth2vertex/depth2vertex_top.hpp"
#include "kernels/half_sample/half_sample_top.hpp"
#include "kernels/mm2m_sample/mm2m_sample_top.hpp"
#include "kernels/vertex2normal/vertex2normal_top.hpp"

namespace hf::fpga::detail {

namespace {

/// The DRAM buffers the accelerators read and write, per level.
struct CoexDram {
  std::vector<ap_uint<128> > raw;        ///< sensor frame, 8 uint16 per word
  std::vector<ap_uint<128> > mm2m;       ///< mm2m_sample's output, 4 floats per word
  std::vector<ap_uint<128> > vertex[3];  ///< depth2vertex's output, one point per word
  std::vector<ap_uint<128> > normal[3];
};

void run_task(const CoexTask& t, CoexDram& dram, SevenOutputs& out, const Image<uint16_t>& raw,
              const PreprocessParams& p, const std::vector<LevelSize>& sizes) {
  const int l = t.level;
  const LevelSize& z = sizes[static_cast<size_t>(l)];
  switch (t.kernel) {
    case CoexKernel::mm2m_sample: {
      const int lg = ratio_log2(p.mm2m.ratio);
      const int in_words = hw::mm2m_in_words(raw.width), out_words = hw::mm2m_out_words(in_words, lg);
      dram.raw = pack_sensor<128>(raw);
      dram.mm2m.assign(static_cast<size_t>(z.out_rows) * out_words, 0);
      hw::mm2m_sample_top(dram.raw.data(), dram.mm2m.data(), raw.height, in_words, lg, p.mm2m.units_per_metre);
      unpack_depth<128>(out.mm2m, dram.mm2m, z.out_rows, z.out_cols, out_words);
      return;
    }
    case CoexKernel::bilateral_filter: {
      out.filtered.resize(z.out_cols, z.out_rows);
      auto top = p.bilateral.radius == 1 ? hw::bilateral_filter_3x3_pwl_top : hw::bilateral_filter_top;
      top(out.mm2m.data.data(), out.filtered.data.data(), z.out_rows, z.out_cols, p.bilateral.gaussian_delta,
          p.bilateral.e_delta_m);
      return;
    }
    case CoexKernel::half_sample: {
      const int words = hw::half_sample_words(z.in_cols);
      const std::vector<ap_uint<128> > in = pack_depth<128>(depth_of(out, l - 1));
      std::vector<ap_uint<64> > buf(static_cast<size_t>(z.out_rows) * words);
      hw::half_sample_top(in.data(), buf.data(), z.in_rows, words, p.half_sample.e_delta_m);
      unpack_depth<64>(out.half[l - 1], buf, z.out_rows, z.out_cols, words);
      return;
    }
    case CoexKernel::depth2vertex: {
      const Intrinsics K = p.K.level(l);
      dram.vertex[l].assign(static_cast<size_t>(z.out_rows) * z.out_cols, 0);
      hw::depth2vertex_top(depth_of(out, l).data.data(), dram.vertex[l].data(), z.out_rows, z.out_cols, K.fx, K.fy,
                           K.cx, K.cy);
      unpack_points(out.vertex[l], dram.vertex[l], z.out_rows, z.out_cols);
      return;
    }
    case CoexKernel::vertex2normal: {
      dram.normal[l].assign(static_cast<size_t>(z.out_rows) * z.out_cols, 0);
      hw::vertex2normal_top(dram.vertex[l].data(), dram.normal[l].data(), z.out_rows, z.out_cols);
      unpack_points(out.normal[l], dram.normal[l], z.out_rows, z.out_cols);
      return;
    }
  }
}

}  // namespace

void run_coexistence(SevenOutputs& out, const Image<uint16_t>& raw, const PreprocessParams& p) {
  const std::vector<LevelSize> sizes = level_sizes(raw, p);
  CoexDram dram;
  for (const CoexTask& t : coexistence_schedule()) {
    if (t.level >= p.levels) continue;
    // A level with no pixels (a frame smaller than the ratio, or a 1-pixel level above) has nothing
    // to start; its outputs stay empty, as the per-kernel drivers leave them.
    if (sizes[static_cast<size_t>(t.level)].empty()) continue;
    hw::StreamHygiene h(coex_kernel_name(t.kernel));
    run_task(t, dram, out, raw, p, sizes);
    h.check();
  }
}

}  // namespace hf::fpga::detail
