#pragma once
// Internal to the resource estimator: the building blocks the per-kernel tables
// (resource_designs.cpp) and the architectures (resource_archs.cpp) are written with. Every block
// adds the arrays and operators of one piece of HLS code to a DesignSpec; the piece is named in
// each line's text (file and variable or expression).
#include <string>

#include "fpga/model/resources.hpp"

namespace hf {
namespace fpga {
namespace detail {

// ---- generic pieces ------------------------------------------------------------------------

void op(DesignSpec& d, const std::string& what, Op o, int a = 0, int b = 0, int count = 1);
/// An a x b multiply of which only the low `keep` bits are used (int arithmetic, addresses).
void mul_low(DesignSpec& d, const std::string& what, int a, int b, int keep, int count = 1);
void array(DesignSpec& d, const std::string& what, int64_t depth, int width, int banks = 1, int copies = 1,
           Storage s = Storage::automatic);
void fixed(DesignSpec& d, const std::string& what, const ResourceCount& c);
/// A loop nest of `levels` loops with runtime bounds: per level a 32-bit counter, its exit compare
/// and its register.
void loop_nest(DesignSpec& d, const std::string& what, int levels);
/// An hls::stream between DATAFLOW stages (default depth 2 unless a STREAM pragma says otherwise).
void fifo(DesignSpec& d, const std::string& what, int depth, int width);
/// An s_axilite adapter with `regs` 32-bit registers (scalars, pointers' offsets, ap_ctrl).
void axilite(DesignSpec& d, const std::string& what, int regs);
/// An m_axi bundle of `bits` data bits reading and / or writing (its DMA engine).
void m_axi(DesignSpec& d, const std::string& what, int bits, bool read, bool write, int outstanding = 16,
           int burst = 16);
/// An axis port (Vitis's register slice on each AXI-Stream port).
void axis(DesignSpec& d, const std::string& what, int bits);
/// read_image / write_image (src/hw/stream_image.hpp): a two-level loop nest and the address.
void image_stage(DesignSpec& d, const std::string& what, int bits);
/// A clamped N x N stencil (src/hw/clamped_stencil.hpp): the (N-1)-row line buffer partitioned by
/// rows, the N x N register window, the border clamping. An element of `fields` members of
/// `field_bits` each (a struct is stored disaggregated, one array per member).
void clamped_stencil(DesignSpec& d, const std::string& who, int n, int max_cols, int field_bits, int fields);

// ---- the kernels' processing elements, shared by tops, block IPs and the HLS-level stages ------

/// `pes` PEs each picking one of `lanes` uint16 lanes of the input word.
void mm2m_pes(DesignSpec& d, const std::string& who, int pes, int lanes);
void bilateral_pe(DesignSpec& d, const std::string& who, int diameter);
void bilateral_setup(DesignSpec& d, const std::string& who, int diameter);
void half_sample_pes(DesignSpec& d, const std::string& who, int pes);
void depth2vertex_pe(DesignSpec& d, const std::string& who);
void vertex2normal_pe(DesignSpec& d, const std::string& who);

// ---- kernel cores: the <kernel>_hw.hpp stage alone, sized by its compile-time maxima -----------

void mm2m_core(DesignSpec& d, int max_words);
void bilateral_core(DesignSpec& d, int diameter, int max_cols);
void half_sample_core(DesignSpec& d, int max_words);
void depth2vertex_core(DesignSpec& d);
void vertex2normal_core(DesignSpec& d, int max_cols);

/// A kernel's synthesis top as a DesignSpec (resource_designs.cpp); unknown name: invalid_argument.
DesignSpec kernel_top_spec(const std::string& kernel, const ResourceOptions& o);

}  // namespace detail
}  // namespace fpga
}  // namespace hf
