#pragma once
// The HLS-level architecture's interleaved element (thesis listing 5.1's agg_t): what stage 4
// writes per output pixel and the one output DMA moves, 8 x 32 bits = one 256-bit AXI-Stream beat
// (a struct, like hw_types.hpp's TrackWord: Vitis packs it into TDATA in member order, lane k =
// bits [32 k, 32 k + 31]). C++14, synthesizable.
#include "hlsfusion/vec.hpp"

namespace hf {
namespace fpga {

struct ArchElem {
  float mm;  ///< lane 0: mm_out, mm2m_sample's metres (level 0; 0 for levels >= 1)
  float bf;  ///< lane 1: bf_out (level 0) / hs_out (levels >= 1)
  Vec3f dv;  ///< lanes 2-4: dv_out, depth2vertex's point
  Vec3f vn;  ///< lanes 5-7: vn_out, vertex2normal's normal
};

constexpr int kArchElemLanes = 8;
constexpr int kLaneMm = 0, kLaneBf = 1, kLaneDv = 2, kLaneVn = 5;

/// Lane k (0 .. 7) of the element.
inline float arch_elem_lane(const ArchElem& e, int k) {
  switch (k) {
    case 0: return e.mm;
    case 1: return e.bf;
    case 2: return e.dv.x;
    case 3: return e.dv.y;
    case 4: return e.dv.z;
    case 5: return e.vn.x;
    case 6: return e.vn.y;
    default: return e.vn.z;
  }
}

}  // namespace fpga
}  // namespace hf
