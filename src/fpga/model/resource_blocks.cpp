// The resource estimator's building blocks: generic HLS pieces (loops, FIFOs, AXI adapters, the
// clamped stencil) and the first five kernels' processing elements and cores, each read off its
// source (named in every line). ESTIMATES; the cost rules are in resources.cpp.
#include "fpga/model/resource_designs.hpp"

namespace hf {
namespace fpga {
namespace detail {

// ---- generic pieces ------------------------------------------------------------------------

void op(DesignSpec& d, const std::string& what, Op o, int a, int b, int count) {
  OpSpec s;
  s.what = what;
  s.op = o;
  s.a_bits = a;
  s.b_bits = b;
  s.count = count;
  d.ops.push_back(s);
}

void mul_low(DesignSpec& d, const std::string& what, int a, int b, int keep, int count) {
  OpSpec s;
  s.what = what;
  s.op = Op::mul_low;
  s.a_bits = a;
  s.b_bits = b;
  s.keep = keep;
  s.count = count;
  d.ops.push_back(s);
}

void array(DesignSpec& d, const std::string& what, int64_t depth, int width, int banks, int copies, Storage s) {
  d.arrays.push_back(ArraySpec{what, depth, width, banks, copies, s});
}

void fixed(DesignSpec& d, const std::string& what, const ResourceCount& c) { d.fixed.push_back({what, c}); }

void loop_nest(DesignSpec& d, const std::string& what, int levels) {
  op(d, what + " loop counters", Op::add, 32, 0, levels);
  op(d, what + " loop exit tests", Op::cmp, 32, 0, levels);
}

void fifo(DesignSpec& d, const std::string& what, int depth, int width) {
  array(d, what, depth, width, 1, 1, Storage::fifo);
}

// ASSUMED: an s_axilite adapter registers each 32-bit register and decodes its address
// (typical of Vitis HLS's control_s_axi blocks); not from a data sheet.
void axilite(DesignSpec& d, const std::string& what, int regs) {
  fixed(d, what + ": s_axilite, " + std::to_string(regs) + " registers (assumed 40 + 10 n LUT, 30 + 32 n FF)",
        ResourceCount{0, 0, 30 + 32 * regs, 40 + 10 * regs});
}

// ASSUMED: an m_axi adapter buffers num_outstanding x max_burst_length beats per direction
// (UG1399 m_axi: the adapter's buffers grow with num_read_outstanding x max_read_burst_length;
// defaults 16 x 16), plus its address / response logic, 300 + w LUT and 400 + 2 w FF per direction.
void m_axi(DesignSpec& d, const std::string& what, int bits, bool read, bool write, int outstanding, int burst) {
  const int dirs = (read ? 1 : 0) + (write ? 1 : 0);
  const std::string how = std::string(read ? "read" : "") + (read && write ? "/" : "") + (write ? "write" : "");
  if (read) array(d, what + " m_axi " + std::to_string(bits) + "-bit read buffer", outstanding * burst, bits);
  if (write) array(d, what + " m_axi " + std::to_string(bits) + "-bit write buffer", outstanding * burst, bits);
  fixed(d, what + " m_axi " + how + " control (assumed 300 + w LUT, 400 + 2 w FF per direction)",
        ResourceCount{0, 0, dirs * (400 + 2 * bits), dirs * (300 + bits)});
}

void axis(DesignSpec& d, const std::string& what, int bits) {
  op(d, what + " axis port register slice (two beats)", Op::reg, 2 * (bits + 1));
  op(d, what + " axis port register slice select", Op::mux, bits + 1);
}

void image_stage(DesignSpec& d, const std::string& what, int bits) {
  loop_nest(d, what + " (stream_image.hpp)", 2);
  op(d, what + " address y * cols + x (an induction variable)", Op::add, 32);
  op(d, what + " element register", Op::reg, bits);
}

void clamped_stencil(DesignSpec& d, const std::string& who, int n, int max_cols, int field_bits, int fields) {
  const int pix = field_bits * fields;
  array(d,
        who + " line buffer (clamped_stencil.hpp lines: LineBuffer<PixT, N-1, MAX_COLS>::val, one bank per row" +
            std::string(fields > 1 ? ", one array per struct member" : "") + ")",
        static_cast<int64_t>(n - 1) * max_cols, field_bits, n - 1, fields);
  array(d, who + " window (Window<PixT, N, N>::val, fully partitioned)", n * n, pix, 1, 1, Storage::registers);
  op(d, who + " window shift or fill (clamped_window_push: x == 0 ? fill : shift)", Op::mux, pix, 0, n * n);
  op(d, who + " top border (column[k] = y == 0 ? p : above[k])", Op::mux, pix, 0, n - 1);
  op(d, who + " bottom border (y < rows ? in : lines.getval(N-2, x))", Op::mux, pix);
  loop_nest(d, who + " stencil_rows / stencil_cols", 2);
  op(d, who + " border tests (x < cols, y < rows, y >= R, x >= R, x == 0, y == 0)", Op::cmp, 32, 0, 6);
}

// ---- processing elements -----------------------------------------------------------------------

void mm2m_pes(DesignSpec& d, const std::string& who, int pes, int lanes) {
  const std::string w = who + " mm2m_pixel PEs (mm2m_sample_math.hpp, " + std::to_string(pes) + " PEs)";
  op(d, w + ": get_lane<16>(word, lane), runtime lane (" + std::to_string(lanes) + ":1)", Op::mux, 16, 0,
     (lanes - 1) * pes);
  op(d, w + ": static_cast<float>(raw) (mm2m_pixel)", Op::fix2f, 16, 0, pes);
  op(d, w + ": raw / units_per_metre (mm2m_pixel)", Op::fdiv, 0, 0, pes);
}

void bilateral_pe(DesignSpec& d, const std::string& who, int dd) {
  const int taps = dd * dd;
  const std::string w = who + " bilateral_pixel<" + std::to_string(dd) + "> (bilateral_filter_pixel.hpp, " +
                        std::to_string(taps) + " taps, bf_calc_t = ap_fixed<32,12>)";
  op(d, w + ": pix > 0", Op::cmp, 32, 0, taps);
  op(d, w + ": pix - centre", Op::add, 33, 0, taps);
  op(d, w + ": BilateralPwlRange diff * diff", Op::mul, 32, 32, taps);
  op(d, w + ": diff^2 * inv_2sr2 (bf_inv_t, unsigned 24) -> bf_u_t", Op::mul, 64, 25, taps);
  op(d, w + ": pwl_exp_neg u < u1, u < u2", Op::cmp, 32, 0, 2 * taps);
  op(d, w + ": pwl_exp_neg slope1 * u", Op::mul, 32, 32, taps);
  op(d, w + ": pwl_exp_neg 1 - slope1 u (full-precision product)", Op::add, 64, 0, taps);
  op(d, w + ": pwl_exp_neg u2 - u", Op::add, 33, 0, taps);
  op(d, w + ": pwl_exp_neg slope2 * (u2 - u)", Op::mul, 32, 33, taps);
  op(d, w + ": pwl_exp_neg segment select (3:1)", Op::mux, 32, 0, 2 * taps);
  op(d, w + ": (gs(i) gs(j)) * range weight (the 64-bit gs product hoisted, see below)", Op::mul, 64, 32, taps);
  op(d, w + ": w * pix", Op::mul, 32, 32, taps);
  op(d, w + ": pix > 0 ? w : 0 (both sums)", Op::mux, 32, 0, 2 * taps);
  op(d, w + ": sum_w += w", Op::add, 33, 0, taps);
  op(d, w + ": sum_wd += w pix (64-bit product)", Op::add, 65, 0, taps);
  op(d, w + ": sum_wd / sum_w (ap_fixed quotient 32 + 20 + 1 bits)", Op::div, 53, 32);
  op(d, w + ": centre == 0 ? 0 : quotient", Op::cmp, 32);
  op(d, w + ": centre == 0 ? 0 : quotient", Op::mux, 32);
  op(d, w + ": .to_float()", Op::fix2f, 32);
  // gs[i] * gs[j] depends only on the call's weights: taken as hoisted out of the pixel loop by
  // loop-invariant code motion (an assumption), its D(D+1)/2 distinct products held in registers
  // and computed by one shared multiplier before the loop.
  op(d, w + ": gs(i) gs(j), loop-invariant, hoisted: one shared multiplier", Op::mul, 32, 32);
  op(d, w + ": gs(i) gs(j), loop-invariant, hoisted: the distinct products", Op::reg, 64, 0, dd * (dd + 1) / 2);
}

void bilateral_setup(DesignSpec& d, const std::string& who, int dd) {
  const std::string w = who + " bilateral_pe_weights (bilateral_filter_hw.hpp, once per call, unrolled)";
  op(d, w + ": hls::exp gs(i)", Op::fexp, 0, 0, dd);
  op(d, w + ": -(i - r)^2 * inv_2gd2", Op::fmul, 0, 0, dd);
  op(d, w + ": 2 gd gd, 2 e_delta e_delta", Op::fmul, 0, 0, 4);
  op(d, w + ": 1 / (2 gd^2), 1 / (2 e_delta^2)", Op::fdiv, 0, 0, 2);
  op(d, w + ": gs(i) -> bf_calc_t, inv_2sr2 -> bf_inv_t", Op::f2fix, 32, 0, dd + 1);
  op(d, w + ": gs[D], inv_2sr2 registers", Op::reg, 32 * dd + 24);
}

void half_sample_pes(DesignSpec& d, const std::string& who, int pes) {
  const std::string w = who + " half_sample_sum + half_sample_divide (half_sample_math.hpp / half_sample_hw.hpp, " +
                        std::to_string(pes) + " PEs, hs_depth_t = ap_fixed<24,8>)";
  op(d, w + ": win - centre", Op::add, 25, 0, 4 * pes);
  op(d, w + ": -d", Op::add, 25, 0, 4 * pes);
  op(d, w + ": d < limit, -d < limit", Op::cmp, 25, 0, 8 * pes);
  op(d, w + ": sum += win (within the limit)", Op::add, 24, 0, 4 * pes);
  op(d, w + ": sum += win (within the limit)", Op::mux, 24, 0, 4 * pes);
  op(d, w + ": ++count", Op::add, 3, 0, 4 * pes);
  op(d, w + ": sum * third (hs_third_t, unsigned 24)", Op::mul, 24, 25, pes);
  op(d, w + ": divide by count: sum, >> 1, * 1/3, >> 2 (4:1)", Op::mux, 24, 0, 3 * pes);
  op(d, w + ": .to_float()", Op::fix2f, 24, 0, pes);
}

void depth2vertex_pe(DesignSpec& d, const std::string& who) {
  const std::string w =
      who + " depth2vertex_point (depth2vertex_hw.hpp / depth2vertex_math.hpp, coord_t = ap_fixed<32,16>)";
  op(d, w + ": coord_t(depth) from float", Op::f2fix, 32);
  op(d, w + ": d > 0", Op::cmp, 32);
  op(d, w + ": x - cx, y - cy", Op::add, 33, 0, 2);
  op(d, w + ": (x - cx) * inv_fx (kinv_t, unsigned 32) -> ray_t", Op::mul, 33, 33, 2);
  op(d, w + ": d * rx, d * ry", Op::mul, 32, 32, 2);
  op(d, w + ": d > 0 ? v : 0", Op::mux, 32, 0, 3);
  op(d, w + ": v.x, v.y, v.z .to_float()", Op::fix2f, 32, 0, 3);
}

void vertex2normal_pe(DesignSpec& d, const std::string& who) {
  const std::string w = who + " vertex2normal_pixel<float> (vertex2normal_math.hpp)";
  op(d, w + ": z == 0 for centre, left, right, up, down", Op::fcmp, 0, 0, 5);
  op(d, w + ": down - up, right - left", Op::fadd, 0, 0, 6);
  op(d, w + ": cross products", Op::fmul, 0, 0, 6);
  op(d, w + ": cross differences", Op::fadd, 0, 0, 3);
  op(d, w + ": len2 = dot(n, n)", Op::fmul, 0, 0, 3);
  op(d, w + ": len2 = dot(n, n)", Op::fadd, 0, 0, 2);
  op(d, w + ": len2 > 0", Op::fcmp);
  op(d, w + ": sqrt(len2)", Op::fsqrt);
  op(d, w + ": 1 / sqrt(len2)", Op::fdiv);
  op(d, w + ": n * inv_len", Op::fmul, 0, 0, 3);
  op(d, w + ": invalid ? marker : n", Op::mux, 96, 0, 2);
}

// ---- the first five kernels' cores ------------------------------------------------------------

void mm2m_core(DesignSpec& d, int max_words) {
  const std::string w = "mm2m_sample_hw";
  op(d, w + ": word, acc (128-bit registers)", Op::reg, 256);
  mm2m_pes(d, w, 4, 8);
  op(d, w + ": set_float_lane(acc, base, q) at a runtime lane (4:1, two writes)", Op::mux, 32, 0, 6);
  op(d, w + ": (t * per_word) & 3, ((t + 1) * per_word) & 3 (2 bits used)", Op::mul, 2, 4, 2);
  loop_nest(d, w + " mm2m_rows / mm2m_words (up to " + std::to_string(2 * max_words) + " per row)", 2);
  op(d, w + ": keep, full, last-word, ratio-1 half tests", Op::cmp, 32, 0, 4);
}

void bilateral_core(DesignSpec& d, int dd, int max_cols) {
  const std::string w = "bilateral_filter_hw<" + std::to_string(dd) + ">";
  clamped_stencil(d, w, dd, max_cols, 16, 1);  // the window holds depth_t = ap_ufixed<16,6>
  op(d, w + ": BilateralToDepth float -> depth_t", Op::f2fix, 16);
  bilateral_setup(d, w, dd);
  bilateral_pe(d, w, dd);
}

void half_sample_core(DesignSpec& d, int max_words) {
  const std::string w = "half_sample_hw";
  array(d,
        w + " line (LineBuffer<HalfSampleQuad, 1, MAX_WORDS>: HalfSampleQuad::v[4] of hs_depth_t, one array per lane)",
        max_words, 24, 1, 4);
  array(d, w + " win (Window<hs_depth_t, 2, 4>)", 8, 24, 1, 1, Storage::registers);
  op(d, w + ": get_float_lane -> hs_depth_t (4 lanes)", Op::f2fix, 24, 0, 4);
  op(d, w + ": limit = 3 e_delta (a constant multiple, loop-invariant)", Op::mul, 24, 0);
  half_sample_pes(d, w, 2);
  loop_nest(d, w + " hs_rows / hs_words", 2);
  op(d, w + ": odd-row test", Op::cmp, 32);
}

void depth2vertex_core(DesignSpec& d) {
  const std::string w = "depth2vertex_hw";
  op(d, w + " depth2vertex_k: 1.0f / fx, 1.0f / fy (once per call)", Op::fdiv, 0, 0, 2);
  op(d, w + " depth2vertex_k: -> kinv_t, coord_t (once per call)", Op::f2fix, 32, 0, 4);
  op(d, w + " depth2vertex_k registers", Op::reg, 4 * 33);
  depth2vertex_pe(d, w);
  loop_nest(d, w + " d2v_rows / d2v_cols", 2);
}

void vertex2normal_core(DesignSpec& d, int max_cols) {
  const std::string w = "vertex2normal_hw";
  clamped_stencil(d, w, 3, max_cols, 32, 3);  // Vec3f: x, y, z as three arrays
  vertex2normal_pe(d, w);
}

}  // namespace detail
}  // namespace fpga
}  // namespace hf
