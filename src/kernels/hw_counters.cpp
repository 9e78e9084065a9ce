// The hw schedule's counters (hw.hpp): one process-wide record the drivers add to.
#include "kernels/hw.hpp"

namespace hf::hw {

namespace {
HwCounters g_counters;
}

HwCounters& counters() { return g_counters; }
void reset_counters() { g_counters = HwCounters{}; }

}  // namespace hf::hw
