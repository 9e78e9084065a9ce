#pragma once
// FPGA resource ESTIMATES from the designs themselves (issue 10 item 2): BRAM18K from every
// array's depth, width and partitioning, DSP48 from every multiplier's operand widths, FF and LUT
// from a per-operator table. Nothing here is fitted to the thesis's figures; they are carried
// beside the estimates (table 4.2 per kernel, table 5.4 per architecture) so the difference shows.
// docs/fpga.md "Resource estimates" describes the method; the rules and the table's figures are
// below and in resources.cpp, each with its source or marked as an assumption.
//
// A design is described as data (resource_designs.cpp, resource_archs.cpp): its arrays (depth,
// width, banks) and its operators (kind, operand widths, count), each line naming the source
// file and variable it was read off. Sizes come from ResourceOptions, whose defaults are
// src/hw/hw_limits.hpp's synthesis maxima, so a 640x480 build shows the larger line buffers.
#include <cstdint>
#include <string>
#include <vector>

#include "fpga/model/part.hpp"

namespace hf {
namespace fpga {

/// The DSP slice: 7-series DSP48E1 multiplies 25 x 18 signed, UltraScale+ DSP48E2 27 x 18 signed
/// (UG479, UG579).
enum class DspFamily { dsp48e1, dsp48e2 };
const char* dsp_family_name(DspFamily f);

struct ResourceCount {
  int bram18k = 0, dsp = 0, ff = 0, lut = 0;
  ResourceCount& operator+=(const ResourceCount& o) {
    bram18k += o.bram18k;
    dsp += o.dsp;
    ff += o.ff;
    lut += o.lut;
    return *this;
  }
};
inline ResourceCount operator+(ResourceCount a, const ResourceCount& b) { return a += b; }
/// c counted n times.
ResourceCount operator*(const ResourceCount& c, int n);

/// One array or operator group of a design, e.g. "line buffer 2 x 320 x 16 bit, 2 banks".
struct ResourceLine {
  std::string what;
  ResourceCount count;
};

struct ResourceEstimate {
  std::string name;  ///< kernel ("track") or architecture ("coexistence", "block", "hls", "hybrid2", "hybrid4")
  ResourceCount total;
  std::vector<ResourceLine> lines;  ///< the breakdown, every line traceable to a design's array/operator
  /// The thesis's figures in percent of the xc7z020 (table 4.2 per kernel, table 5.4 per
  /// architecture); -1: none.
  double thesis_bram_pct = -1, thesis_dsp_pct = -1, thesis_ff_pct = -1, thesis_lut_pct = -1;
};

struct ResourceOptions {
  DspFamily dsp = DspFamily::dsp48e1;
  int bilateral_radius = 1;  ///< 1: 3x3, 2: 5x5
  // sizes default to src/hw/hw_limits.hpp's synthesis maxima (its #define defaults; the CMake
  // C-simulation build raises the compiled constants to 640x480 / 512^3, so they are not used here)
  int max_cols = 320, max_rows = 240, sensor_cols = 640, sensor_rows = 480, volume_res = 256, track_dy = 20;
  /// Data width of a PS-PL memory port (Part::port_bits): an AXI master of another width needs a
  /// width converter in its interconnect.
  int port_bits = 64;
};

// ---- primitives ------------------------------------------------------------------------------

/// BRAM18K blocks for an array of `depth` words of `width_bits`, split into `banks` memories of
/// ceil(depth / banks) words (cyclic or block ARRAY_PARTITION factor; a line buffer partitioned by
/// rows has one bank per row). Rules, per bank:
///  * at most 64 words or at most 1,024 bits: LUTRAM / registers, 0 BRAM (the threshold is an
///    assumption: a 64-deep bank fits RAM64M LUT memories, and 1,024 bits is the figure Vitis uses
///    for shift-register FIFOs, UG1399 config_storage -auto_srl_max_bits);
///  * otherwise the depth is rounded up to a power of two (Vivado HLS reports round every memory
///    so: thesis section 3.2.4, figure 3.20: a 512 KiB int16 array takes 256 BRAM18K, one byte
///    more takes 512), then the cheapest of the six 18Kb aspect ratios (512 x 36, 1K x 18,
///    2K x 9, 4K x 4, 8K x 2, 16K x 1; UG473, simple dual port: one read and one write port, so
///    36 bits is allowed) tiles depth x width: ceil(depth / D) * ceil(width / W) blocks.
int bram18k_for_array(int64_t depth, int width_bits, int banks = 1);

/// Whether a bank of `depth` x `width_bits` stays out of BRAM (the LUTRAM threshold above).
bool lutram_bank(int64_t depth, int width_bits);

/// DSP slices for an a_bits x b_bits signed multiplier (give an unsigned w-bit operand as w + 1).
/// Tiles: each operand is cut into chunks, the top one signed and as wide as the port (25 or 27
/// bits for A, 18 for B), the lower ones one bit narrower (unsigned); every pair of chunks is one
/// DSP (both operand orders tried, the cheaper taken). So 18x18 and 25x18 take 1, 27x18 takes 2
/// on a DSP48E1 and 1 on a DSP48E2, 32x32 takes 4, 48x48 6.
/// 0 DSP: b_bits <= 0 means a constant operand (shift-and-add logic); a multiplier whose narrower
/// operand has at most 4 bits, or whose both operands have at most 10 bits, is built from LUTs
/// (assumption: the point below which Vivado maps small multiplies to fabric).
int dsp_for_multiplier(int a_bits, int b_bits, DspFamily f);
/// The same multiplier when only the low keep_bits bits of the product are used (C's int * int):
/// tiles whose lowest product bit is >= keep_bits are left out (32x32 keeping 32 bits: 3).
int dsp_for_product(int a_bits, int b_bits, int keep_bits, DspFamily f);

// ---- designs as data -----------------------------------------------------------------------

enum class Storage {
  automatic,  ///< BRAM or LUTRAM by bram18k_for_array's rules
  lutram,     ///< BIND_STORAGE impl=lutram: RAM64M LUT memory, never BRAM
  registers,  ///< fully partitioned: one register per element
  fifo,       ///< an hls::stream / STREAM depth: shift registers up to 32 deep, else as automatic
};

/// An array of a design: `copies` identical arrays (a struct array disaggregated into its members,
/// UG1399 "Structs": arrays of structs become one array per member) of depth x width_bits, each
/// split into `banks`.
struct ArraySpec {
  std::string what;  ///< source file and variable, e.g. "clamped_stencil.hpp lines (LineBuffer::val)"
  int64_t depth;
  int width_bits;
  int banks = 1;
  int copies = 1;
  Storage storage = Storage::automatic;
};

enum class Op {
  add,      ///< adder / subtractor of a bits
  cmp,      ///< comparator of a bits
  mux,      ///< 2:1 multiplexer of a bits (an n:1 mux counts n - 1)
  reg,      ///< a-bit register (state, pipeline)
  mul,      ///< a x b multiplier, full product (b <= 0: constant)
  mul_low,  ///< a x b multiplier, only the low b2 bits used (OpSpec::keep)
  div,      ///< a-bit quotient by a b-bit divisor, pipelined at II=1
  sqrt,     ///< square root of an a-bit value to b result bits, pipelined
  fadd,     ///< single-precision add / subtract
  fmul,
  fdiv,
  fsqrt,
  fcmp,
  fexp,   ///< hls::exp of a float
  f2fix,  ///< float -> a-bit fixed point (ap_fixed's constructor)
  fix2f,  ///< a-bit fixed point / integer -> float (to_float, uitofp)
};
const char* op_name(Op op);

struct OpSpec {
  std::string what;  ///< source file and expression
  Op op;
  int a_bits = 0;
  int b_bits = 0;
  int count = 1;
  int keep = 0;  ///< mul_low: product bits used
};

/// A block whose cost is taken as a whole (an IP core's figure from its product guide, or an
/// assumption said so in `what`).
struct FixedCost {
  std::string what;
  ResourceCount count;
};

struct DesignSpec {
  std::string name;
  std::vector<ArraySpec> arrays;
  std::vector<OpSpec> ops;
  std::vector<FixedCost> fixed;
};

/// The cost of one array (all its copies and banks) and of one operator group (all `count`).
ResourceCount array_cost(const ArraySpec& a);
ResourceCount op_cost(const OpSpec& o, DspFamily f);
/// Every array, operator group and fixed block as a line, and their sum.
ResourceEstimate estimate_design(const DesignSpec& d, DspFamily f);

// ---- kernels and architectures ---------------------------------------------------------------

/// The nine hw kernels in pipeline order: mm2m_sample, bilateral_filter, half_sample,
/// depth2vertex, vertex2normal, track, reduce, integrate, raycast.
std::vector<std::string> resource_kernel_names();
/// A kernel's synthesis top (src/kernels/<kernel>/<kernel>_top.cpp: the kernel stage, its read
/// and write stages, m_axi and AXI-Lite adapters). bilateral_filter: o.bilateral_radius. Unknown
/// name: std::invalid_argument naming it.
ResourceEstimate estimate_kernel(const std::string& kernel, const ResourceOptions& o);
/// "coexistence" (the five per-kernel tops, each on its own HP port), "block" (the block design of
/// designs.cpp: IPs, AXI DMAs, broadcasters, switches, width converters), "hls" (arch_hls_top and
/// one AXI DMA), "hybrid2" / "hybrid4" (arch_hybrid{2,4}_top and 2 / 4 output DMAs). Unknown:
/// std::invalid_argument naming it.
ResourceEstimate estimate_architecture(const std::string& arch, const ResourceOptions& o);
std::vector<std::string> resource_architecture_names();

bool fits(const ResourceCount& c, const ResourceBudget& b);
/// dsp48e1 and 64-bit ports for zynq7020, dsp48e2 and 128-bit ports for zu9eg; sizes default.
ResourceOptions resource_options_for(const Part& p);

/// 100 * count / budget per resource (0 where the budget is 0).
double percent_of(int count, int budget);

/// Markdown: one row per kernel (bilateral_filter as 3x3 and 5x5) and per architecture:
/// name | BRAM18K | DSP | FF | LUT | % of part (BRAM/DSP/FF/LUT) | thesis % | difference in points,
/// with the part's budget and the method's caveats under it. Labelled as estimates.
std::string resource_table_markdown(const Part& p);

}  // namespace fpga
}  // namespace hf
