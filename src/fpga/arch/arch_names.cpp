// Names of the chapter-5 architectures, as the CLI spells them.
#include <stdexcept>

#include "fpga/arch/architectures.hpp"

namespace hf::fpga {

const char* arch_name(Arch a) {
  switch (a) {
    case Arch::coexistence: return "coexistence";
    case Arch::block: return "block";
    case Arch::hls: return "hls";
    case Arch::hybrid: return "hybrid";
  }
  return "?";
}

Arch parse_arch(const std::string& name) {
  for (int i = 0; i < kArchCount; ++i)
    if (name == arch_name(static_cast<Arch>(i))) return static_cast<Arch>(i);
  throw std::invalid_argument("unknown architecture '" + name + "' (coexistence, block, hls, hybrid)");
}

}  // namespace hf::fpga
