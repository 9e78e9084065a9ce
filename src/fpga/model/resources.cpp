// The resource estimator's primitives: BRAM tiling, DSP tiling, the per-operator FF/LUT table,
// and the estimate of a design described as data. ESTIMATES: see resources.hpp for the rules.
#include "fpga/model/resources.hpp"

#include <algorithm>
#include <stdexcept>

namespace hf {
namespace fpga {

namespace {

int ceil_div(int64_t a, int64_t b) { return static_cast<int>((a + b - 1) / b); }

int64_t next_pow2(int64_t v) {
  int64_t p = 1;
  while (p < v) p <<= 1;
  return p;
}

/// One multiplier operand cut into DSP-port chunks: the top chunk signed and `port` bits wide,
/// the lower ones unsigned, port - 1 bits. Returns each chunk's lowest bit.
std::vector<int> chunk_offsets(int bits, int port) {
  std::vector<int> off = {0};
  for (int covered = port; covered < bits; covered += port - 1) off.push_back(off.back() + port - 1);
  return off;
}

int tiles(int a_bits, int b_bits, int a_port, int b_port, int keep) {
  int n = 0;
  for (int oa : chunk_offsets(a_bits, a_port))
    for (int ob : chunk_offsets(b_bits, b_port))
      if (oa + ob < keep) ++n;
  return n;
}

bool lut_multiplier(int a_bits, int b_bits) { return std::min(a_bits, b_bits) <= 4 || std::max(a_bits, b_bits) <= 10; }

int a_port(DspFamily f) { return f == DspFamily::dsp48e1 ? 25 : 27; }
constexpr int kBPort = 18;

}  // namespace

const char* dsp_family_name(DspFamily f) { return f == DspFamily::dsp48e1 ? "DSP48E1" : "DSP48E2"; }

ResourceCount operator*(const ResourceCount& c, int n) {
  return ResourceCount{c.bram18k * n, c.dsp * n, c.ff * n, c.lut * n};
}

bool lutram_bank(int64_t depth, int width_bits) {
  return depth <= 64 || depth * static_cast<int64_t>(width_bits) <= 1024;
}

int bram18k_for_array(int64_t depth, int width_bits, int banks) {
  if (depth <= 0 || width_bits <= 0 || banks <= 0)
    throw std::invalid_argument("bram18k_for_array: depth, width and banks must be positive");
  const int64_t bank_depth = (depth + banks - 1) / banks;
  if (lutram_bank(bank_depth, width_bits)) return 0;
  const int64_t d = next_pow2(bank_depth);
  static const int kAspect[6][2] = {{512, 36}, {1024, 18}, {2048, 9}, {4096, 4}, {8192, 2}, {16384, 1}};
  int best = -1;
  for (const auto& a : kAspect) {
    const int n = ceil_div(d, a[0]) * ceil_div(width_bits, a[1]);
    if (best < 0 || n < best) best = n;
  }
  return best * banks;
}

int dsp_for_product(int a_bits, int b_bits, int keep_bits, DspFamily f) {
  if (b_bits <= 0 || a_bits <= 0) return 0;  // a constant operand: shift-and-add logic
  if (lut_multiplier(a_bits, b_bits)) return 0;
  const int ap = a_port(f);
  return std::min(tiles(a_bits, b_bits, ap, kBPort, keep_bits), tiles(b_bits, a_bits, ap, kBPort, keep_bits));
}

int dsp_for_multiplier(int a_bits, int b_bits, DspFamily f) {
  return dsp_for_product(a_bits, b_bits, a_bits + b_bits, f);
}

const char* op_name(Op op) {
  switch (op) {
    case Op::add: return "add";
    case Op::cmp: return "cmp";
    case Op::mux: return "mux";
    case Op::reg: return "reg";
    case Op::mul: return "mul";
    case Op::mul_low: return "mul(low)";
    case Op::div: return "div";
    case Op::sqrt: return "sqrt";
    case Op::fadd: return "fadd";
    case Op::fmul: return "fmul";
    case Op::fdiv: return "fdiv";
    case Op::fsqrt: return "fsqrt";
    case Op::fcmp: return "fcmp";
    case Op::fexp: return "fexp";
    case Op::f2fix: return "float->fixed";
    case Op::fix2f: return "fixed->float";
  }
  return "?";
}

// The per-operator table (docs/fpga.md "Resource estimates"). LUT6 fabric as on both families.
//   add / sub, a bits   : a LUT (one per bit on the carry chain), a FF (registered result)
//   cmp, a bits         : ceil(a / 2) LUT, 1 FF
//   mux 2:1, a bits     : ceil(a / 2) LUT (two bits per LUT6_2), 0 FF
//   reg, a bits         : a FF
//   mul on DSPs         : dsp_for_multiplier tiles; a + b FF (product register); a + b LUT to add the
//                         partial products when there is more than one tile, else 0
//   mul in LUTs (small) : ceil(a b / 2) LUT, a + b FF;  by a constant: 2 a LUT (two shift-adds), a FF
//   div, q / b bits     : radix-2 array pipelined at II=1, one stage per quotient bit: a (b+1)-bit
//                         add/sub and select per stage, q (b + 2) LUT; the partial remainder and the
//                         dividend / quotient bits registered per stage, q (b + q) FF
//   sqrt, a in, r out   : one stage per result bit, r (r + 3) LUT, r (r + a) FF
//   float operators     : Vivado HLS's single-precision cores as its reports give them on 7-series
//                         (fadd full_dsp, fmul max_dsp); ASSUMED figures, not from a data sheet:
//                         fadd 2 DSP / 205 FF / 390 LUT, fmul 3 / 143 / 321, fdiv 0 / 761 / 994,
//                         fsqrt 0 / 700 / 800, fcmp 0 / 66 / 239, hls::exp(float) 8 / 600 / 1,200
//   float -> fixed a    : a barrel shifter and rounding, 3 a + 30 LUT, a + 8 FF (ASSUMED)
//   fixed -> float a    : leading-zero count and shift, 3.5 a + 30 LUT, a + 32 FF (ASSUMED)
ResourceCount op_cost(const OpSpec& o, DspFamily f) {
  const int a = o.a_bits, b = o.b_bits;
  ResourceCount c;
  switch (o.op) {
    case Op::add: c.lut = a, c.ff = a; break;
    case Op::cmp: c.lut = ceil_div(a, 2), c.ff = 1; break;
    case Op::mux: c.lut = ceil_div(a, 2); break;
    case Op::reg: c.ff = a; break;
    case Op::mul:
    case Op::mul_low: {
      const int keep = o.op == Op::mul_low ? o.keep : a + b;
      const int out = std::min(keep, a + std::max(b, 0));
      if (b <= 0) {
        c.lut = 2 * a, c.ff = a;
      } else if (lut_multiplier(a, b)) {
        c.lut = ceil_div(static_cast<int64_t>(a) * b, 2), c.ff = out;
      } else {
        c.dsp = dsp_for_product(a, b, keep, f);
        c.ff = out;
        c.lut = c.dsp > 1 ? out : 0;
      }
      break;
    }
    case Op::div: c.lut = a * (b + 2), c.ff = a * (b + a); break;
    case Op::sqrt: c.lut = b * (b + 3), c.ff = b * (b + a); break;
    case Op::fadd: c = {0, 2, 205, 390}; break;
    case Op::fmul: c = {0, 3, 143, 321}; break;
    case Op::fdiv: c = {0, 0, 761, 994}; break;
    case Op::fsqrt: c = {0, 0, 700, 800}; break;
    case Op::fcmp: c = {0, 0, 66, 239}; break;
    case Op::fexp: c = {0, 8, 600, 1200}; break;
    case Op::f2fix: c.lut = 3 * a + 30, c.ff = a + 8; break;
    case Op::fix2f: c.lut = (7 * a) / 2 + 30, c.ff = a + 32; break;
  }
  return c * o.count;
}

ResourceCount array_cost(const ArraySpec& a) {
  ResourceCount c;
  const int64_t bank_depth = (a.depth + a.banks - 1) / a.banks;
  const int64_t bits = bank_depth * a.width_bits;
  switch (a.storage) {
    case Storage::registers: c.ff = static_cast<int>(bits); break;
    case Storage::fifo:
      if (bank_depth <= 32) {  // SRL32 shift registers, one LUT per bit per 32 words, an output register
        c.lut = a.width_bits * ceil_div(bank_depth, 32) + 8;
        c.ff = a.width_bits + 8;
        break;
      }
      [[fallthrough]];
    case Storage::automatic:
      c.bram18k = bram18k_for_array(a.depth, a.width_bits, a.banks) / a.banks;
      if (c.bram18k == 0 && bank_depth > 1) {
        // LUTRAM: RAM64M (7-series: 4 LUTs hold 3 bits of 64 words, one write and one read port)
        c.lut = ceil_div(a.width_bits, 3) * 4 * ceil_div(bank_depth, 64);
      } else if (c.bram18k == 0) {
        c.ff = static_cast<int>(bits);
      }
      break;
    case Storage::lutram: c.lut = ceil_div(a.width_bits, 3) * 4 * ceil_div(bank_depth, 64); break;
  }
  return c * (a.banks * a.copies);
}

namespace {

std::string array_text(const ArraySpec& a) {
  std::string s = a.what + ": ";
  if (a.copies > 1) s += std::to_string(a.copies) + " x ";
  s += std::to_string(a.depth) + " x " + std::to_string(a.width_bits) + " bit";
  if (a.banks > 1) s += ", " + std::to_string(a.banks) + " banks";
  switch (a.storage) {
    case Storage::registers: s += ", registers"; break;
    case Storage::lutram: s += ", LUTRAM"; break;
    case Storage::fifo: s += ", FIFO"; break;
    case Storage::automatic: break;
  }
  return s;
}

std::string op_text(const OpSpec& o) {
  std::string s = o.what + ": " + std::to_string(o.count) + " x " + op_name(o.op);
  switch (o.op) {
    case Op::mul:
    case Op::mul_low:
      s += " " + std::to_string(o.a_bits) + "x" + (o.b_bits > 0 ? std::to_string(o.b_bits) : std::string("const"));
      if (o.op == Op::mul_low) s += " (low " + std::to_string(o.keep) + ")";
      break;
    case Op::div:
    case Op::sqrt: s += " " + std::to_string(o.a_bits) + "/" + std::to_string(o.b_bits); break;
    case Op::fadd:
    case Op::fmul:
    case Op::fdiv:
    case Op::fsqrt:
    case Op::fcmp:
    case Op::fexp: break;
    default: s += " " + std::to_string(o.a_bits); break;
  }
  return s;
}

}  // namespace

ResourceEstimate estimate_design(const DesignSpec& d, DspFamily f) {
  ResourceEstimate e;
  e.name = d.name;
  auto add = [&](std::string what, const ResourceCount& c) {
    e.total += c;
    e.lines.push_back({std::move(what), c});
  };
  for (const ArraySpec& a : d.arrays) add(array_text(a), array_cost(a));
  for (const OpSpec& o : d.ops) add(op_text(o), op_cost(o, f));
  for (const FixedCost& x : d.fixed) add(x.what, x.count);
  return e;
}

bool fits(const ResourceCount& c, const ResourceBudget& b) {
  return c.bram18k <= b.bram18k && c.dsp <= b.dsp && c.ff <= b.ff && c.lut <= b.lut;
}

double percent_of(int count, int budget) { return budget > 0 ? 100.0 * count / budget : 0.0; }

ResourceOptions resource_options_for(const Part& p) {
  ResourceOptions o;
  if (p.name == "zynq7020") {
    o.dsp = DspFamily::dsp48e1;  // xc7z020: DSP48E1 (DS190)
  } else if (p.name == "zu9eg") {
    o.dsp = DspFamily::dsp48e2;  // xczu9eg: DSP48E2 (DS891)
  } else {
    throw std::invalid_argument("resource_options_for: no DSP family known for part '" + p.name + "'");
  }
  o.port_bits = p.port_bits;
  return o;
}

}  // namespace fpga
}  // namespace hf
