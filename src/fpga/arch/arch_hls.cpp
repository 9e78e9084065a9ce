// HLS-level dataflow (thesis section 5.4.3, listing 5.1) and the hybrid: the PS's side. Per level
// it streams the input through one DMA (level 0 the sensor frame, 4 uint16 per 64-bit word;
// levels >= 1 the level above's depth, 2 floats per word, which it first de-interleaves from that
// level's output buffer), starts the top, and collects the fat elements: one 256-bit stream (hls)
// or their lanes over 2 x 128-bit or 4 x 64-bit streams (hybrid), which it de-interleaves into the
// seven outputs.
#include <stdexcept>
#include <string>
#include <vector>

#include <hls_stream.h>

#include "fpga/arch/arch_common.hpp"
#include "fpga/arch/arch_hls_top.hpp"
#include "fpga/arch/arch_hybrid_top.hpp"
#include "fpga/arch/arch_stages.hpp"
#include "kernels/hw_driver_util.hpp"

namespace hf::fpga::detail {

namespace {

/// Lane k of the element as the PS finds it: element i's words on the P ports.
struct FatBuffers {
  int ports = 1;
  std::vector<ArchElem> one;     ///< hls: the whole element
  std::vector<ap_uint<128> > two[2];  ///< hybrid, 2 ports: lanes 0-3, 4-7
  std::vector<ap_uint<64> > four[4];  ///< hybrid, 4 ports: lanes 2k, 2k + 1
  float lane(size_t i, int k) const {
    if (ports == 1) return arch_elem_lane(one[i], k);
    if (ports == 2) return hw::get_float_lane(two[k / 4][i], k % 4);
    return hw::get_float_lane(four[k / 2][i], k % 2);
  }
};

template <class T>
void drain(hls::stream<T>& s, std::vector<T>& buf, size_t n) {
  buf.resize(n);
  for (size_t i = 0; i < n; ++i) buf[i] = s.read();  // the DMA's programmed length
}

}  // namespace

void run_hls(SevenOutputs& out, const Image<uint16_t>& raw, const PreprocessParams& p, int ports) {
  const std::vector<LevelSize> sizes = level_sizes(raw, p);
  const int lg = ratio_log2(p.mm2m.ratio);
  const bool r1 = p.bilateral.radius == 1;
  for (int l = 0; l < p.levels; ++l) {
    const LevelSize& z = sizes[static_cast<size_t>(l)];
    if (z.empty()) break;
    const Intrinsics K = p.K.level(l);
    const size_t n = static_cast<size_t>(z.out_rows) * z.out_cols;
    const std::vector<ap_uint<64> > in = l == 0 ? pack_sensor<64>(raw) : pack_depth<64>(depth_of(out, l - 1));
    FatBuffers fat;
    fat.ports = ports;
    hw::StreamHygiene h(ports == 1 ? "hls-level architecture" : "hybrid architecture");
    {
      hls::stream<ap_uint<64> > s_in("arch_dma_mm2s");
      for (const ap_uint<64>& w : in) s_in.write(w);
      const float a[] = {p.mm2m.units_per_metre, p.bilateral.gaussian_delta, p.bilateral.e_delta_m,
                         p.half_sample.e_delta_m};
      if (ports == 1) {
        hls::stream<ArchElem> s_out("arch_dma_s2mm");
        (r1 ? arch_hls_top : arch_hls_5x5_top)(s_in, s_out, l, z.in_rows, z.in_cols, lg, a[0], a[1], a[2], a[3], K.fx,
                                               K.fy, K.cx, K.cy);
        drain(s_out, fat.one, n);
      } else if (ports == 2) {
        hls::stream<ap_uint<128> > s0("arch_dma0_s2mm"), s1("arch_dma1_s2mm");
        (r1 ? arch_hybrid2_top : arch_hybrid2_5x5_top)(s_in, s0, s1, l, z.in_rows, z.in_cols, lg, a[0], a[1], a[2],
                                                       a[3], K.fx, K.fy, K.cx, K.cy);
        drain(s0, fat.two[0], n);
        drain(s1, fat.two[1], n);
      } else if (ports == 4) {
        hls::stream<ap_uint<64> > s0("arch_dma0_s2mm"), s1("arch_dma1_s2mm"), s2("arch_dma2_s2mm"),
            s3("arch_dma3_s2mm");
        (r1 ? arch_hybrid4_top : arch_hybrid4_5x5_top)(s_in, s0, s1, s2, s3, l, z.in_rows, z.in_cols, lg, a[0], a[1],
                                                       a[2], a[3], K.fx, K.fy, K.cx, K.cy);
        drain(s0, fat.four[0], n);
        drain(s1, fat.four[1], n);
        drain(s2, fat.four[2], n);
        drain(s3, fat.four[3], n);
      } else {
        throw std::invalid_argument("fpga architectures: PreprocessParams::hybrid_ports " + std::to_string(ports) +
                                    " (2 or 4)");
      }
    }
    h.check();
    // De-interleave (the PS's work, thesis 5.4.3).
    if (l == 0) out.mm2m.resize(z.out_cols, z.out_rows);
    Image<float>& depth = depth_of(out, l);
    depth.resize(z.out_cols, z.out_rows);
    out.vertex[l].resize(z.out_cols, z.out_rows);
    out.normal[l].resize(z.out_cols, z.out_rows);
    for (size_t i = 0; i < n; ++i) {
      if (l == 0) out.mm2m.data[i] = fat.lane(i, kLaneMm);
      depth.data[i] = fat.lane(i, kLaneBf);
      out.vertex[l].data[i] = Vec3f{fat.lane(i, kLaneDv), fat.lane(i, kLaneDv + 1), fat.lane(i, kLaneDv + 2)};
      out.normal[l].data[i] = Vec3f{fat.lane(i, kLaneVn), fat.lane(i, kLaneVn + 1), fat.lane(i, kLaneVn + 2)};
    }
  }
}

}  // namespace hf::fpga::detail
