#pragma once
// One frame of the whole KinectFusion loop as PS calls on the timed SoC (private to
// src/fpga/model): the first five (a chapter-5 architecture or per-kernel accelerators), the ICP
// chain, check_pose, integrate, raycast; a kernel on the CPU is a PS task.
#include <string>
#include <vector>

#include "fpga/model/arch_plans.hpp"
#include "fpga/model/full_system.hpp"

namespace hf {
namespace fpga {

struct FramePlan {
  ArchPlan plan;
  std::vector<std::string> kernel;  ///< per call: the kernel it runs ("first five (block)" for a chained call)
};

/// The calls of frame `f` with the options' sizes and placement.
FramePlan full_frame_plan(const FullOptions& o, const FrameWorkload& f, const Part& part);

}  // namespace fpga
}  // namespace hf
