#pragma once
// One named fixed-point type per quantity the hw schedule computes with. Each says its range,
// its resolution and the error it was measured to cause (`hlsfusion kernels --accuracy`,
// docs/RESULTS.md). Starting points are the thesis's widths (SPEC.md "The HLS designs"):
// depth ap_ufixed<16,6>, geometry ap_fixed<32,16>.
//
// Sections belong to kernel families; widen a type only with the measurement that justifies it.
#include <ap_fixed.h>
#include <ap_int.h>

namespace hf::hw {

// ---- preprocessing: mm2m_sample, bilateral_filter, half_sample -------------------------------

// ---- geometry: depth2vertex, vertex2normal -------------------------------------------------

// ---- tracking: track, reduce ------------------------------------------------------------------

// ---- integrate ------------------------------------------------------------------------------------

// ---- raycast --------------------------------------------------------------------------------------

}  // namespace hf::hw
