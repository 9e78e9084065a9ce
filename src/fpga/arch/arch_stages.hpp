#pragma once
// The HLS-level dataflow architecture's four stages (thesis section 5.4.3, listing 5.1): one
// DATAFLOW region that runs one pyramid level per call, each stage multi-modal by `level` and each
// appending its output to an ever wider interleaved element, so nothing bypasses a stage:
//
//   64-bit words --stage 1--> 2 floats --stage 2--> {mm, bf} --stage 3--> {mm, bf, dv} --stage 4--> 256-bit
//   stage 1  level 0: mm2m_sample (Map) of the sensor frame; level >= 1: pass-through of the depth
//   stage 2  ONE shared window: level 0 bilateral_filter (D x D), level >= 1 half_sample (2 x 2)
//   stage 3  depth2vertex (Map)
//   stage 4  vertex2normal (3 x 3 clamped stencil whose line buffer carries {mm, bf, dv})
//
// The 256-bit element (arch_element.hpp), lane k = bits [32 k, 32 k + 31] (8 x 32 bits):
//   0 mm_out (level 0: mm2m's metres; 0 for level >= 1), 1 bf_out (level >= 1: hs_out),
//   2-4 dv_out (x, y, z), 5-7 vn_out (x, y, z).
//
// Every pixel function is the one the per-kernel designs call (mm2m_pixel, bilateral_pixel through
// BilateralWindowPE, half_sample_sum + half_sample_divide, depth2vertex_pixel in coord_t / ray_t /
// kinv_t, vertex2normal_pixel), fed the same values: the shared window holds the raw float depth
// and each processing element converts it to its kernel's type (depth_t, hs_depth_t) as the
// per-kernel line buffers do on entry. So every output equals the per-kernel hw schedule's bit for
// bit (tests/fpga/arch_test.cpp).
//
// C++14, synthesizable (tests/fpga/arch_hls_rules_test.cpp checks the HLS coding rules).
#include <ap_int.h>
#include <hls_math.h>
#include <hls_stream.h>

#include "fpga/arch/arch_element.hpp"
#include "hw/clamped_stencil.hpp"
#include "kernels/depth2vertex/depth2vertex_hw.hpp"
#include "hw/hw_types.hpp"
#include "hw/line_buffer.hpp"
#include "hw/window.hpp"
#include "hw/word_pack.hpp"
#include "kernels/bilateral_filter/bilateral_filter_hw.hpp"
#include "kernels/depth2vertex/depth2vertex_math.hpp"
#include "kernels/half_sample/half_sample_hw.hpp"
#include "kernels/mm2m_sample/mm2m_sample_math.hpp"
#include "kernels/vertex2normal/vertex2normal_hw.hpp"

namespace hf {
namespace fpga {

/// Compile-time maxima: the sensor frame (Kinect 640 x 480) and a level's depth map (level 0 at
/// ratio 1 is as large as the sensor frame).
constexpr int kArchMaxRows = 480;
constexpr int kArchMaxCols = 640;
/// 64-bit input words per row at most: level >= 1 carries 2 floats per word.
constexpr int kArchMaxInWords = kArchMaxCols / 2;
constexpr int kArchSensorLanes = 4;  ///< uint16 pixels per 64-bit input word (level 0)
constexpr int kArchDepthLanes = 2;   ///< float depths per 64-bit input word (level >= 1)

typedef ap_uint<64> arch_in_t;     ///< one input word (one DMA, 64-bit HP port)
typedef ArchElem arch_elem_t;     ///< the fat element (stage 4's output, arch_element.hpp)

/// Stage 2's output: level 0 {mm2m, bilateral}; level >= 1 {0, half_sample}.
struct ArchDepthPair {
  float mm;
  float bf;
};

/// Stage 3's output: stage 2's pair and the vertex. vertex2normal's line buffer holds these.
struct ArchPointElem {
  float mm;
  float bf;
  Vec3f dv;
};

// ---- one level's geometry (every stage works its own sizes out from the same scalars) -----------

/// Input words per row: level 0 4 uint16 per word, level >= 1 2 floats per word (rows padded).
inline int arch_in_words(int level, int in_cols) {
  return level == 0 ? (in_cols + kArchSensorLanes - 1) / kArchSensorLanes
                    : (in_cols + kArchDepthLanes - 1) / kArchDepthLanes;
}
/// Stage 1's output (= stage 2's input): level 0 the sampled size, level >= 1 the input's.
inline int arch_depth_rows(int level, int in_rows, int ratio_log2) {
  return level == 0 ? in_rows >> ratio_log2 : in_rows;
}
inline int arch_depth_cols(int level, int in_cols, int ratio_log2) {
  return level == 0 ? in_cols >> ratio_log2 : in_cols;
}
/// The level's output (stage 2 .. 4): level 0 the sampled size, level >= 1 half the input's.
inline int arch_out_rows(int level, int in_rows, int ratio_log2) {
  return level == 0 ? in_rows >> ratio_log2 : in_rows / 2;
}
inline int arch_out_cols(int level, int in_cols, int ratio_log2) {
  return level == 0 ? in_cols >> ratio_log2 : in_cols / 2;
}

// ---- stage 1: mm2m_sample (level 0) or pass-through (level >= 1), Map ----------------------------

/// Two consecutive pixels of a depth row (stage 1 -> stage 2, 64 bits): one input word per cycle
/// gives up to two kept pixels (level 0 at ratio 2: lanes 0 and 2; ratio 1: half a word; level
/// >= 1: the word's two floats), which a one-float stream could not take in one cycle. A row of
/// odd width ends in a half pair (b = 0).
struct ArchPixelPair {
  float a;
  float b;
};

/// Pairs per row of `cols` pixels.
inline int arch_pairs(int cols) { return (cols + 1) / 2; }

/// One input word per iteration (two at ratio 1, where a word holds four kept pixels). Level 0: of
/// each kept row (y % ratio == 0) the pixels x % ratio == 0 pass (mm2m_pixel), other rows are read
/// and dropped; level >= 1: both floats of every word pass. Row padding is dropped. Kept pixels
/// leave as pairs: every iteration at ratio 1, 2 and level >= 1, every 2nd / 4th word at ratio 4 / 8.
template <int MAX_ROWS, int MAX_WORDS>
void arch_stage1_mm2m(hls::stream<arch_in_t>& in, hls::stream<ArchPixelPair>& out, int level, int in_rows,
                      int in_cols, int ratio_log2, float units_per_metre) {
  const bool sensor = level == 0;
  const int lg = sensor ? ratio_log2 : 0;
  const int ratio = 1 << lg;
  const int words = arch_in_words(level, in_cols);
  const int lanes = sensor ? kArchSensorLanes : kArchDepthLanes;
  const int out_rows = arch_depth_rows(level, in_rows, ratio_log2);
  const int out_cols = arch_depth_cols(level, in_cols, ratio_log2);
  const bool two = !sensor || lg <= 1;  // two candidate pixels per iteration (else one)
s1_rows:
  for (int y = 0; y < in_rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS
    // clang-format on
    const bool keep = (y & (ratio - 1)) == 0 && (y >> lg) < out_rows;
    const int per_log2 = keep && sensor && lg == 0 ? 1 : 0;  // ratio 1: a word in two halves
    arch_in_t word = 0;
    float held = 0.0f;
  s1_words:
    for (int t = 0; t < (words << per_log2); ++t) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=2*MAX_WORDS
#pragma HLS PIPELINE II=1
      // clang-format on
      const int w = t >> per_log2;
      const int sub = t & per_log2;
      if (sub == 0) word = in.read();
      if (!keep) continue;
      // The iteration's candidate lanes: (2 sub, 2 sub + 1) at ratio 1, (0, 2) at ratio 2, (0, 1)
      // at level >= 1, (0) at ratio 4 and 8.
      const int lane0 = sensor && lg == 0 ? 2 * sub : 0;
      const int lane1 = sensor ? lane0 + (lg == 0 ? 1 : 2) : 1;
      const int x0 = w * lanes + lane0, x1 = w * lanes + lane1;
      const bool v0 = (x0 & (ratio - 1)) == 0 && (x0 >> lg) < out_cols;
      const bool v1 = two && (x1 >> lg) < out_cols;
      float p[2];
    s1_pes:
      for (int k = 0; k < 2; ++k) {
        // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=2 max=2
#pragma HLS UNROLL
        // clang-format on
        const int lane = k == 0 ? lane0 : lane1;
        if (sensor) {
          const ap_uint<16> raw = hw::get_lane<16>(word, lane);
          p[k] = mm2m_pixel<float>(static_cast<unsigned short>(raw.to_uint()), units_per_metre);
        } else {
          p[k] = hw::get_float_lane(word, lane & 1);
        }
      }
      if (!v0) continue;
      const int ox = x0 >> lg;  // even whenever there are two candidates
      ArchPixelPair pair;
      if ((ox & 1) == 1) {
        pair.a = held;
        pair.b = p[0];
        out.write(pair);
      } else if (v1 || ox == out_cols - 1) {
        pair.a = p[0];
        pair.b = v1 ? p[1] : 0.0f;
        out.write(pair);
      } else {
        held = p[0];
      }
    }
  }
}

// ---- stage 2: bilateral_filter (level 0) or half_sample (level >= 1) on ONE window, Stencil -----

/// The bilateral processing element on the shared float window: each depth converted to depth_t
/// as bilateral_filter_hw's line buffer does on entry, then bilateral_filter_hw's own
/// BilateralWindowPE (bilateral_pixel).
template <int D, class Range>
inline float arch_bilateral_pe(const hw::Window<float, D, D>& w, const hw::BilateralWindowPE<D, Range>& pe) {
  hw::Window<hw::depth_t, D, D> dw;
arch_bf_rows:
  for (int j = 0; j < D; ++j) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=D max=D
#pragma HLS UNROLL
    // clang-format on
  arch_bf_cols:
    for (int i = 0; i < D; ++i) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=D max=D
#pragma HLS UNROLL
      // clang-format on
      dw.setval(hw::BilateralToDepth()(w.getval(j, i)), j, i);
    }
  }
  return pe(dw);
}

/// The half_sample processing element on the window's bottom-right 2 x 2 (the block whose
/// bottom-right pixel just arrived): each depth converted to hs_depth_t as half_sample_hw does,
/// then half_sample_sum and half_sample_divide.
template <int D>
inline float arch_half_sample_pe(const hw::Window<float, D, D>& w, const hw::hs_depth_t& e_delta) {
  const hw::hs_depth_t block[2][2] = {{hw::hs_depth_t(w.getval(D - 2, D - 2)), hw::hs_depth_t(w.getval(D - 2, D - 1))},
                                      {hw::hs_depth_t(w.getval(D - 1, D - 2)), hw::hs_depth_t(w.getval(D - 1, D - 1))}};
  hw::hs_depth_t sum;
  int count;
  half_sample_sum(block, e_delta, sum, count);
  return hw::half_sample_divide(sum, count).to_float();
}

/// The shared D x D window over the depth map (line buffer of D - 1 rows of float, borders clamped
/// as hw/clamped_stencil.hpp does). Level 0: the loop runs R = D / 2 extra rows and columns and
/// writes {centre depth (mm2m's output, passed through), bilateral} once the window is centred on
/// a pixel. Level >= 1: no extra rows or columns; on odd rows and columns the bottom-right 2 x 2
/// is a half_sample block, written as {0, half_sample}.
template <int D, int MAX_ROWS, int MAX_COLS>
void arch_stage2_window(hls::stream<ArchPixelPair>& in, hls::stream<ArchDepthPair>& out, int level, int in_rows,
                        int in_cols, int ratio_log2, float gaussian_delta, float e_delta_m, float hs_e_delta_m) {
  const int R = D / 2;
  const bool bf = level == 0;
  const int rows = arch_depth_rows(level, in_rows, ratio_log2), cols = arch_depth_cols(level, in_cols, ratio_log2);
  const int out_rows = arch_out_rows(level, in_rows, ratio_log2), out_cols = arch_out_cols(level, in_cols, ratio_log2);
  const int extra = bf ? R : 0;
  hw::BilateralWindowPE<D, hw::BilateralPwlRange> bf_pe;
  hw::bilateral_pwl_pe_setup(bf_pe, gaussian_delta, e_delta_m);
  const hw::hs_depth_t hs_e_delta = hs_e_delta_m;
  hw::LineBuffer<float, D - 1, MAX_COLS> lines;
  hw::Window<float, D, D> win;
  ArchPixelPair pair = {0.0f, 0.0f};
s2_rows:
  for (int y = 0; y < rows + extra; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS+D/2
    // clang-format on
  s2_cols:
    for (int x = 0; x < cols + extra; ++x) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_COLS+D/2
#pragma HLS PIPELINE II=1
      // clang-format on
      if (x < cols) {
        if (y < rows && (x & 1) == 0) pair = in.read();  // a pair every other pixel
        // Below the image the bottom line-buffer row comes in again (clamped_stencil.hpp).
        const float p = y < rows ? ((x & 1) == 0 ? pair.a : pair.b) : lines.getval(D - 2, x);
        hw::clamped_window_push<D>(lines, win, p, x, y);
      } else {
        hw::clamped_window_repeat_right(win);
      }
      if (bf) {
        if (y >= R && x >= R) {
          ArchDepthPair e;
          e.mm = win.getval(R, R);
          e.bf = arch_bilateral_pe<D>(win, bf_pe);
          out.write(e);
        }
      } else if ((x & 1) == 1 && (y & 1) == 1 && (x >> 1) < out_cols && (y >> 1) < out_rows) {
        ArchDepthPair e;
        e.mm = 0.0f;
        e.bf = arch_half_sample_pe<D>(win, hs_e_delta);
        out.write(e);
      }
    }
  }
}

// ---- stage 3: depth2vertex, Map ------------------------------------------------------------------

/// fx, fy, cx, cy: the level's intrinsics (K.level(level)), as depth2vertex_hw takes them.
template <int MAX_ROWS, int MAX_COLS>
void arch_stage3_depth2vertex(hls::stream<ArchDepthPair>& in, hls::stream<ArchPointElem>& out, int level, int in_rows,
                              int in_cols, int ratio_log2, float fx, float fy, float cx, float cy) {
  const int rows = arch_out_rows(level, in_rows, ratio_log2), cols = arch_out_cols(level, in_cols, ratio_log2);
  const hw::Depth2VertexK k = hw::depth2vertex_k(fx, fy, cx, cy);
s3_rows:
  for (int y = 0; y < rows; ++y) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS
    // clang-format on
  s3_cols:
    for (int x = 0; x < cols; ++x) {
      // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_COLS
#pragma HLS PIPELINE II=1
      // clang-format on
      const ArchDepthPair e = in.read();
      ArchPointElem o;
      o.mm = e.mm;
      o.bf = e.bf;
      o.dv = hw::depth2vertex_point(hw::coord_t(e.bf), x, y, k);
      out.write(o);
    }
  }
}

// ---- stage 4: vertex2normal, Stencil -------------------------------------------------------------

/// The element enters the line buffer whole: the passed-through fields stay aligned with the
/// centre whose normal is computed.
struct ArchPointPass {
  ArchPointElem operator()(const ArchPointElem& e) const { return e; }
};

/// vertex2normal_pixel on the window's cross of vertices; the centre's fields are passed through.
struct ArchNormalPE {
  arch_elem_t operator()(const hw::Window<ArchPointElem, 3, 3>& w) const {
    const ArchPointElem& c = w.getval(1, 1);
    const Vec3f n = vertex2normal_pixel<float>(c.dv, w.getval(1, 0).dv, w.getval(1, 2).dv, w.getval(0, 1).dv,
                                               w.getval(2, 1).dv, hw::kHwInvalidNormal);
    arch_elem_t o;
    o.mm = c.mm;
    o.bf = c.bf;
    o.dv = c.dv;
    o.vn = n;
    return o;
  }
};

template <int MAX_ROWS, int MAX_COLS>
void arch_stage4_vertex2normal(hls::stream<ArchPointElem>& in, hls::stream<arch_elem_t>& out, int level, int in_rows,
                               int in_cols, int ratio_log2) {
  const int rows = arch_out_rows(level, in_rows, ratio_log2), cols = arch_out_cols(level, in_cols, ratio_log2);
  hw::clamped_stencil<3, MAX_ROWS, MAX_COLS, ArchPointElem, ArchPointElem, arch_elem_t>(in, out, rows, cols,
                                                                                     ArchPointPass(), ArchNormalPE());
}

/// LANES consecutive lanes of the element from lane `first`, as one (32 LANES)-bit word.
template <int LANES>
inline ap_uint<32 * LANES> arch_elem_word(const arch_elem_t& e, int first) {
  ap_uint<32 * LANES> w = 0;
arch_word_lanes:
  for (int k = 0; k < LANES; ++k) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=LANES max=LANES
#pragma HLS UNROLL
    // clang-format on
    hw::set_float_lane(w, k, arch_elem_lane(e, first + k));
  }
  return w;
}

// ---- the hybrid's output stage: the fat element split over PORTS streams -------------------------

/// Element lanes [k * 8 / P, (k + 1) * 8 / P) go to port k of P: 2 ports of 128 bits
/// ({mm, bf, dv.x, dv.y}, {dv.z, vn}) or 4 ports of 64 bits ({mm, bf}, {dv.x, dv.y},
/// {dv.z, vn.x}, {vn.y, vn.z}), one word per port per element.
template <int MAX_ROWS, int MAX_COLS>
void arch_split2(hls::stream<arch_elem_t>& in, hls::stream<ap_uint<128> >& out0, hls::stream<ap_uint<128> >& out1,
                 int level, int in_rows, int in_cols, int ratio_log2) {
  const int n = arch_out_rows(level, in_rows, ratio_log2) * arch_out_cols(level, in_cols, ratio_log2);
split2_elems:
  for (int i = 0; i < n; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS*MAX_COLS
#pragma HLS PIPELINE II=1
    // clang-format on
    const arch_elem_t e = in.read();
    out0.write(arch_elem_word<4>(e, 0));
    out1.write(arch_elem_word<4>(e, 4));
  }
}

template <int MAX_ROWS, int MAX_COLS>
void arch_split4(hls::stream<arch_elem_t>& in, hls::stream<ap_uint<64> >& out0, hls::stream<ap_uint<64> >& out1,
                 hls::stream<ap_uint<64> >& out2, hls::stream<ap_uint<64> >& out3, int level, int in_rows, int in_cols,
                 int ratio_log2) {
  const int n = arch_out_rows(level, in_rows, ratio_log2) * arch_out_cols(level, in_cols, ratio_log2);
split4_elems:
  for (int i = 0; i < n; ++i) {
    // clang-format off
#pragma HLS LOOP_TRIPCOUNT min=1 max=MAX_ROWS*MAX_COLS
#pragma HLS PIPELINE II=1
    // clang-format on
    const arch_elem_t e = in.read();
    out0.write(arch_elem_word<2>(e, 0));
    out1.write(arch_elem_word<2>(e, 2));
    out2.write(arch_elem_word<2>(e, 4));
    out3.write(arch_elem_word<2>(e, 6));
  }
}

// ---- the dataflow region ---------------------------------------------------------------------

/// s1's depth (pairs): at ratio 2 stage 1 writes a kept row's pairs at one per cycle and then reads
/// a dropped row, while stage 2 takes one pixel per cycle; a quarter row of slack (80 pairs at 640
/// columns) lets stage 1 run a dropped row while stage 2 finishes the kept one, so level 0 runs at
/// the input DMA's one word per cycle instead of 1.5 cycles per word.
constexpr int kArchS1Depth = kArchMaxCols / 4;

/// Listing 5.1: in -> stage 1 -> s1 -> stage 2 -> s2 -> stage 3 -> s3 -> stage 4 -> out.
/// Inlined into each top, whose DATAFLOW region it becomes.
template <int D>
void arch_dataflow(hls::stream<arch_in_t>& in, hls::stream<arch_elem_t>& out, int level, int in_rows, int in_cols,
                   int ratio_log2, float units_per_metre, float gaussian_delta, float e_delta_m, float hs_e_delta_m,
                   float fx, float fy, float cx, float cy) {
  // clang-format off
#pragma HLS INLINE
  // clang-format on
  hls::stream<ArchPixelPair> s1("arch_mm2m");
  hls::stream<ArchDepthPair> s2("arch_bf_hs");
  hls::stream<ArchPointElem> s3("arch_dv");
  // clang-format off
#pragma HLS STREAM variable=s1 depth=kArchS1Depth
  // clang-format on
  arch_stage1_mm2m<kArchMaxRows, kArchMaxInWords>(in, s1, level, in_rows, in_cols, ratio_log2, units_per_metre);
  arch_stage2_window<D, kArchMaxRows, kArchMaxCols>(s1, s2, level, in_rows, in_cols, ratio_log2, gaussian_delta,
                                                    e_delta_m, hs_e_delta_m);
  arch_stage3_depth2vertex<kArchMaxRows, kArchMaxCols>(s2, s3, level, in_rows, in_cols, ratio_log2, fx, fy, cx, cy);
  arch_stage4_vertex2normal<kArchMaxRows, kArchMaxCols>(s3, out, level, in_rows, in_cols, ratio_log2);
}

}  // namespace fpga
}  // namespace hf
