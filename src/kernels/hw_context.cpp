// The hw schedule's caller-owned state (include/hlsfusion/hw_context.hpp).
#include "hlsfusion/hw_context.hpp"

#include "kernels/hw_scratch.hpp"

namespace hf {
namespace hw {

HwContext::HwContext() = default;
HwContext::~HwContext() = default;
HwContext::HwContext(HwContext&&) noexcept = default;
HwContext& HwContext::operator=(HwContext&&) noexcept = default;

HwScratch& HwContext::scratch() {
  if (!scratch_) scratch_ = std::make_unique<HwScratch>();
  return *scratch_;
}

HwContext& thread_context() {
  // One per thread, so that dispatch calls without a context on different threads never share
  // buffers or counts; a Pipeline passes its own instead.
  static thread_local HwContext ctx;
  return ctx;
}

}  // namespace hw
}  // namespace hf
